#pragma once
// A misspelt subcommand, found before CLI11 parses: CLI11 would only say that a subcommand is
// required (`haff theory stedy`), or take the word for a positional argument. The check walks
// the leading words of the command line down the subcommand tree, and names the first word that
// is not a subcommand of a command that needs one, with the nearest name (edit distance).

#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace haff::app {

// Levenshtein distance (insertions, deletions, substitutions), ASCII case folded.
std::size_t edit_distance(const std::string& a, const std::string& b);
// The name of `names` nearest to `word` (the first of equally near ones); empty if none.
std::string nearest_name(const std::string& word, const std::vector<std::string>& names);

// The message for a misspelt subcommand of argv (e.g. `haff theory: unknown subcommand "stedy";
// did you mean "steady"? The subcommands are ...`), or nothing when every leading word is known.
std::optional<std::string> unknown_subcommand(const CLI::App& app, int argc, const char* const* argv);

}  // namespace haff::app
