#pragma once
// Combining the output files of a job array (each run with `--realisations a:b`) into one file
// that is identical, dataset for dataset, to the output of a single run over all realisations:
// the per-realisation records are merged and reduced again in realisation order.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace haff::md::io {

struct MergeReport {
  std::filesystem::path output;
  std::int64_t first = 0;  // realisations first .. first + realisations - 1
  std::int64_t realisations = 0;
  std::vector<std::string> warnings;  // e.g. inputs written by different commits
};

// Checks that the inputs' configurations agree apart from the realisation range and the output
// settings (ensemble.*, output.*, checkpoint.*), that their realisation ranges neither overlap nor
// leave gaps, and that they measured the same series; then writes `output` (atomically; an
// existing file only with `force`). Throws io::Error naming the files and the problem.
// `while_writing`, a test hook, is called once the output's temporary file holds the results.
MergeReport merge_files(const std::vector<std::filesystem::path>& inputs, const std::filesystem::path& output,
                        bool force, const std::string& command_line, const std::function<void()>& while_writing = {});

}  // namespace haff::md::io
