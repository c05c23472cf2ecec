#include "md/io/snapshot_file.hpp"

#include <fmt/format.h>

#include "md/config/load.hpp"
#include "md/config/serialise.hpp"
#include "md/io/h5.hpp"

namespace haff::md::io {

SnapshotFile read_snapshots(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) throw Error(fmt::format("{}: no such file", path.string()));
  const auto file = h5::File::open(path);
  const auto root = file.root();
  if (!root.is_group("h5md") || !root.is_dataset("parameters/config_toml"))
    throw Error(fmt::format("{} is not a haff result file (no /h5md or /parameters/config_toml)", path.string()));
  if (!root.is_group("particles/all"))
    throw Error(
        fmt::format("{} holds no particle snapshots (/particles/all): the run had output.snapshots = [], set it to the "
                    "tau values to record, e.g. --set 'output.snapshots=[0.0, 50.0]'",
                    path.string()));
  SnapshotFile s;
  s.path = path;
  try {
    s.config_toml = root.open_dataset("parameters/config_toml").read_string();
    const auto c = config::from_toml(s.config_toml, path.string());
    s.sigma = c.system.sigma;
    s.mass = c.system.mass;
  } catch (const config::ConfigError& e) {
    throw Error(fmt::format("the configuration stored in {} does not load: {}", path.string(), e.what()));
  }
  if (root.is_group("h5md/author") && root.open_group("h5md/author").has_attribute("name"))
    s.author = root.open_group("h5md/author").string_attribute("name");
  const auto all = root.open_group("particles/all");
  s.realisation = all.attribute<std::int64_t>("realisation");
  s.d = static_cast<int>(all.open_group("box").attribute<std::int64_t>("dimension"));
  const auto pos = all.open_dataset("position/value");
  const auto shape = pos.shape();
  if (shape.size() != 3 || shape[2] != static_cast<hsize_t>(s.d))
    throw Error(fmt::format("{}: particles/all/position/value is not [frames][N][{}]", path.string(), s.d));
  s.N = static_cast<std::size_t>(shape[1]);
  s.step = all.open_dataset("position/step").read<std::int64_t>();
  s.time = all.open_dataset("position/time").read<double>();
  s.tau = all.open_dataset("position/tau").read<double>();
  s.edges = all.open_dataset("box/edges/value").read<double>();
  s.position = pos.read<double>();
  s.velocity = all.open_dataset("velocity/value").read<double>();
  const std::size_t F = s.step.size(), n = F * s.N * static_cast<std::size_t>(s.d);
  if (F == 0) throw Error(fmt::format("{}: particles/all has no frames", path.string()));
  if (s.time.size() != F || s.tau.size() != F || s.edges.size() != F * static_cast<std::size_t>(s.d) ||
      s.position.size() != n || s.velocity.size() != n)
    throw Error(fmt::format("{}: the datasets of particles/all do not agree on {} frames of {} particles",
                            path.string(), F, s.N));
  return s;
}

}  // namespace haff::md::io
