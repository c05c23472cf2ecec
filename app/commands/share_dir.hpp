#pragma once
// Where `haff` finds the files it ships besides itself: example configurations, validation
// scenarios and the plotting scripts, in BIN/../share/haff next to the running binary. An
// installed prefix has them there (cmake/HaffInstall.cmake); the build tree has the same layout,
// build/share/haff, whose entries link to the source folders (cmake/HaffShare.cmake). No path of
// the machine that built haff is compiled in, so a prefix works wherever it is moved.
//
//   configs/                 data/configs/*.toml, the example configurations
//   scenarios/               validation/scenarios/*.toml
//   scripts/snapshot.py      paper/scripts/snapshot.py (haff plot snapshot)
//   scripts/plot_report.py   validation/plots/plot_report.py (haff validate's figures)

#include <filesystem>
#include <string>

namespace haff::app {

// BIN/../share/haff for the running executable (/proc/self/exe, symbolic links resolved), made
// absolute and normal; whether it exists is for the caller to check (share_path says).
std::filesystem::path share_dir();
// share_dir() / relative, as a string for option defaults.
std::string share_path(const std::string& relative);

}  // namespace haff::app
