#pragma once
// The particle snapshots of a result file read back (/particles/all, docs/output.md), for the
// exporters to other tools' formats (md/io/export_xyz.hpp, md/io/export_gsd.hpp).

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace haff::md::io {

struct SnapshotFile {
  std::filesystem::path path;
  int d = 3;
  std::size_t N = 0;
  double sigma = 1.0, mass = 1.0;  // system.sigma and system.mass of the run
  std::int64_t realisation = 0;    // whose snapshots these are
  std::string config_toml;         // the run's configuration (/parameters/config_toml)
  std::string author;              // /h5md/author/name
  std::vector<std::int64_t> step;  // [F]
  std::vector<double> time, tau;   // [F]
  std::vector<double> edges;       // [F][d]
  std::vector<double> position;    // [F][N][d]
  std::vector<double> velocity;    // [F][N][d]

  [[nodiscard]] std::size_t frames() const { return step.size(); }
  [[nodiscard]] std::span<const double> position_of(std::size_t f) const { return row(position, f); }
  [[nodiscard]] std::span<const double> velocity_of(std::size_t f) const { return row(velocity, f); }
  [[nodiscard]] std::span<const double> edges_of(std::size_t f) const {
    return std::span<const double>(edges).subspan(f * static_cast<std::size_t>(d), static_cast<std::size_t>(d));
  }

 private:
  [[nodiscard]] std::span<const double> row(const std::vector<double>& v, std::size_t f) const {
    const std::size_t n = N * static_cast<std::size_t>(d);
    return std::span<const double>(v).subspan(f * n, n);
  }
};

// Throws io::Error naming the file when it is not a haff result file or holds no snapshots
// (output.snapshots was empty), and saying which dataset is inconsistent.
SnapshotFile read_snapshots(const std::filesystem::path& path);

// x wrapped into [0, L).
inline double wrap(double x, double L) {
  const double y = x - L * std::floor(x / L);
  return y < L ? y : 0.0;  // x just below a multiple of L can round up to L
}

}  // namespace haff::md::io
