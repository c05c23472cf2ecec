#include "app/commands/subcommand_check.hpp"

#include <algorithm>
#include <cctype>

#include <fmt/format.h>

namespace haff::app {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const bool same =
          std::tolower(static_cast<unsigned char>(a[i - 1])) == std::tolower(static_cast<unsigned char>(b[j - 1]));
      const std::size_t next = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
      diagonal = row[j];
      row[j] = next;
    }
  }
  return row[b.size()];
}

std::string nearest_name(const std::string& word, const std::vector<std::string>& names) {
  std::string best;
  std::size_t best_distance = 0;
  for (const auto& name : names) {
    const std::size_t d = edit_distance(word, name);
    if (best.empty() || d < best_distance) {
      best = name;
      best_distance = d;
    }
  }
  return best;
}

std::optional<std::string> unknown_subcommand(const CLI::App& app, int argc, const char* const* argv) {
  const CLI::App* command = &app;
  std::string path = command->get_name();
  for (int k = 1; k < argc; ++k) {
    const auto subcommands = command->get_subcommands([](const CLI::App*) { return true; });
    const std::string word = argv[k];
    if (subcommands.empty() || word.empty() || word[0] == '-') return std::nullopt;
    const CLI::App* next = nullptr;
    std::vector<std::string> names;
    for (const CLI::App* sub : subcommands) {
      names.push_back(sub->get_name());
      if (sub->check_name(word)) next = sub;
    }
    if (next == nullptr) {
      std::string list;
      for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
      return fmt::format("{}: unknown subcommand \"{}\"; did you mean \"{}\"? The subcommands are {} ({} --help)", path,
                         word, nearest_name(word, names), list, path);
    }
    command = next;
    path += " " + command->get_name();
  }
  return std::nullopt;
}

}  // namespace haff::app
