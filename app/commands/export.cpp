// `haff export FILE --format xyz|gsd|h5md [-o OUT]`: the particle snapshots of a result file in
// the formats other tools read: extended XYZ (OVITO, ASE), GSD (HOOMD-blue, OVITO, MDAnalysis) and
// H5MD for MDAnalysis, each with the observables of every frame.
#include <iostream>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "app/commands/commands.hpp"
#include "app/commands/run_signals.hpp"
#include "md/io/export_gsd.hpp"
#include "md/io/export_h5md.hpp"
#include "md/io/export_xyz.hpp"
#include "md/io/h5.hpp"
#include "md/io/snapshot_file.hpp"

namespace haff::app {

void register_export(CLI::App& app) {
  struct Options {
    std::string input, format, output;
    bool force = false;
  };
  auto opts = std::make_shared<Options>();
  auto* cmd =
      app.add_subcommand("export", "Write the particle snapshots of a result file as extended XYZ, GSD or H5MD");
  cmd->add_option("file", opts->input, "Result file of `haff run` with snapshots (output.snapshots)")->required();
  cmd->add_option("--format", opts->format,
                  "xyz (extended XYZ: OVITO, ASE), gsd (HOOMD-blue, OVITO, MDAnalysis) or h5md (MDAnalysis, with "
                  "each frame's observables in ts.data)")
      ->required();
  cmd->add_option("-o,--output", opts->output, "Output file (default: FILE with the extension .xyz, .gsd or .h5md)");
  cmd->add_flag("--force", opts->force, "Replace an existing output file");
  cmd->callback([opts] {
    remove_temporaries_on_signal();
    // Bad input is refused before any file is read.
    if (opts->format != "xyz" && opts->format != "gsd" && opts->format != "h5md") {
      std::cerr << fmt::format("haff export: --format \"{}\" is not one of xyz, gsd, h5md\n", opts->format);
      throw CLI::RuntimeError(1);
    }
    std::filesystem::path output = opts->output;
    if (output.empty()) output = std::filesystem::path(opts->input).replace_extension(opts->format);
    try {
      const auto snapshots = md::io::read_snapshots(opts->input);
      if (opts->format == "xyz")
        md::io::export_xyz(snapshots, output, opts->force);
      else if (opts->format == "gsd")
        md::io::export_gsd(snapshots, output, opts->force);
      else
        md::io::export_h5md(snapshots, output, opts->force);
      std::cerr << fmt::format("haff export: wrote {}: {} snapshots of {} particles (realisation {})\n",
                               output.string(), snapshots.frames(), snapshots.N, snapshots.realisation);
    } catch (const md::io::Error& e) {
      std::cerr << "haff export: " << e.what() << '\n';
      throw CLI::RuntimeError(1);
    }
  });
}

}  // namespace haff::app
