#include "md/io/export_xyz.hpp"

#include <cerrno>
#include <fstream>

#include <fmt/format.h>

#include "md/io/atomic_file.hpp"
#include "md/io/frame_observables.hpp"
#include "md/io/h5.hpp"
#include "md/io/system_error.hpp"

namespace haff::md::io {

void write_xyz(const SnapshotFile& s, std::ostream& out) {
  const auto d = static_cast<std::size_t>(s.d);
  std::string line;
  const auto observables = frame_observables(s);
  for (std::size_t f = 0; f < s.frames(); ++f) {
    const auto L = s.edges_of(f);
    const double Lz = d == 3 ? L[2] : s.sigma;
    out << s.N << '\n';
    out << fmt::format(
        "Lattice=\"{:.17g} 0 0 0 {:.17g} 0 0 0 {:.17g}\" "
        "Properties=species:S:1:pos:R:3:velo:R:3:momenta:R:3:masses:R:1:radius:R:1 "
        "pbc=\"T T {}\" Time={:.17g} tau={:.17g} step={} realisation={}",
        L[0], L[1], Lz, d == 3 ? 'T' : 'F', s.time[f], s.tau[f], s.step[f], s.realisation);
    // The frame's own observables (tau and collisions are there already, as tau and step); a
    // vector quoted, which ASE reads as an array in atoms.info.
    for (const auto& o : observables) {
      if (o.name == "tau" || o.name == "collisions") continue;
      std::size_t n = 1;
      for (auto k : o.value_shape) n *= k;
      std::string text;
      for (std::size_t k = 0; k < n; ++k) text += fmt::format("{}{:.17g}", k ? " " : "", o.values[f * n + k]);
      out << ' ' << o.name << '=' << (n > 1 ? '"' + text + '"' : text);
    }
    out << '\n';
    const auto x = s.position_of(f), v = s.velocity_of(f);
    const double radius = 0.5 * s.sigma, m = s.mass;
    for (std::size_t i = 0; i < s.N; ++i) {
      const double* xi = &x[i * d];
      const double* vi = &v[i * d];
      const double vz = d == 3 ? vi[2] : 0.0;
      line = fmt::format("X {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}\n",
                         wrap(xi[0], L[0]), wrap(xi[1], L[1]), d == 3 ? wrap(xi[2], L[2]) : 0.0, vi[0], vi[1], vz,
                         m * vi[0], m * vi[1], m * vz, m, radius);
      out << line;
    }
  }
}

void export_xyz(const SnapshotFile& s, const std::filesystem::path& path, bool force) {
  AtomicOutput output(path, force ? AtomicOutput::IfExists::replace : AtomicOutput::IfExists::refuse);
  {
    errno = 0;
    std::ofstream out(output.temporary());
    if (!out)
      throw Error(fmt::format("cannot create {}: {}", output.temporary().string(),
                              system_error_text(errno != 0 ? errno : EIO)));
    errno = 0;
    write_xyz(s, out);
    out.flush();
    // The stream keeps no reason: errno of its failed write is the best there is.
    if (!out)
      throw Error(fmt::format("writing {} failed: {}", output.destination().string(),
                              system_error_text(errno != 0 ? errno : EIO)));
  }
  output.commit();
}

}  // namespace haff::md::io
