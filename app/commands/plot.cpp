// `haff plot snapshot FILE [-o STEM] [--frame K] [--slab W]`: a picture of the gas, drawn by
// paper/scripts/snapshot.py with Debian's Python (matplotlib): a slab of the particles coloured
// by speed, and the same slab's coarse-grained density and velocity field, as STEM.png and
// STEM.pdf. The script is the one installed with haff (share/haff/scripts, app/commands/share_dir.hpp).
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "app/commands/commands.hpp"
#include "app/commands/share_dir.hpp"
#include "md/io/file_guard.hpp"
#include "md/io/h5.hpp"

namespace haff::app {

namespace {

// Runs argv[0] with argv (no shell) and returns its exit status (127 if it could not start).
int run_program(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) return 127;
  if (pid == 0) {
    execv(args[0], args.data());
    _exit(127);
  }
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return 127;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// Throws io::Error unless `path` is a regular file, an HDF5 result file with particle snapshots
// (/particles/all), of which `frame` (negative: from the end) is one. Reads no particle data.
void check_snapshot_input(const std::filesystem::path& path, int frame) {
  const auto file = md::io::h5::File::open(path);
  const auto root = file.root();
  if (!root.exists("parameters/config_toml"))
    throw md::io::Error(fmt::format("{} is not a haff result file (no /parameters/config_toml)", path.string()));
  if (!root.is_dataset("particles/all/position/value"))
    throw md::io::Error(fmt::format(
        "{} holds no particle snapshots (the run had output.snapshots = []); set output.snapshots and run again",
        path.string()));
  const auto shape = root.open_dataset("particles/all/position/value").shape();
  const auto frames = static_cast<long long>(shape.empty() ? 0 : shape.front());
  if (frames == 0 || frame >= frames || frame < -frames)
    throw md::io::Error(
        fmt::format("{}: --frame {} is out of range: the file holds {} snapshot{} (0 to {}, or -1 "
                    "for the last)",
                    path.string(), frame, frames, frames == 1 ? "" : "s", frames - 1));
}

}  // namespace

void register_plot(CLI::App& app) {
  struct Options {
    std::string input, output, python = "/usr/bin/python3", script = share_path("scripts/snapshot.py");
    int frame = -1;
    double slab = 0.0;
  };
  auto opts = std::make_shared<Options>();
  auto* plot = app.add_subcommand("plot", "Pictures of a result file (matplotlib)");
  plot->require_subcommand(1);
  auto* cmd = plot->add_subcommand(
      "snapshot", "A slab of a snapshot's particles coloured by speed, with its density and velocity field");
  cmd->add_option("file", opts->input, "Result file of `haff run` with snapshots (output.snapshots)")->required();
  cmd->add_option("-o,--output", opts->output, "Output stem: writes STEM.png and STEM.pdf (default FILE_snapshot)");
  cmd->add_option("--frame", opts->frame, "Snapshot index (default -1: the last)");
  cmd->add_option("--slab", opts->slab, "Slab thickness in sigma (default: L_z/8)")->check(CLI::PositiveNumber);
  cmd->add_option("--python", opts->python, "Python with matplotlib, numpy and h5py")->capture_default_str();
  cmd->add_option("--script", opts->script, "The drawing script")->capture_default_str();
  cmd->callback([opts] {
    for (const auto& [what, path] : {std::pair<std::string, std::string>{"file", opts->input},
                                     {"--python", opts->python},
                                     {"--script", opts->script}})
      if (!std::filesystem::exists(path)) {
        std::cerr << fmt::format("haff plot snapshot: {} {}: no such file\n", what, path);
        throw CLI::RuntimeError(1);
      }
    // What the drawing script would stumble on is said here, as the other commands say it.
    try {
      check_snapshot_input(opts->input, opts->frame);
      std::filesystem::path stem = opts->output;
      if (stem.empty()) {
        stem = opts->input;
        stem = stem.parent_path() / (stem.stem().string() + "_snapshot");
      }
      for (const char* extension : {".png", ".pdf"}) md::io::check_file_path(stem.string() + extension, "-o/--output");
    } catch (const md::io::Error& e) {
      std::cerr << "haff plot snapshot: " << e.what() << '\n';
      throw CLI::RuntimeError(1);
    }
    std::vector<std::string> argv{opts->python, opts->script, opts->input, "--frame", std::to_string(opts->frame)};
    if (!opts->output.empty()) argv.insert(argv.end(), {"-o", opts->output});
    if (opts->slab > 0.0) argv.insert(argv.end(), {"--slab", fmt::format("{}", opts->slab)});
    const int status = run_program(argv);
    if (status != 0) {
      std::cerr << fmt::format("haff plot snapshot: {} exited with status {}\n", opts->script, status);
      throw CLI::RuntimeError(1);
    }
  });
}

}  // namespace haff::app
