#include "md/io/export_h5md.hpp"

#include <fmt/format.h>

#include "haff/version.hpp"
#include "md/io/atomic_file.hpp"
#include "md/io/frame_observables.hpp"
#include "md/io/h5.hpp"

namespace haff::md::io {

namespace {

constexpr const char* particle_group = "particles/trajectory";

void write_particles(const h5::Group& root, const SnapshotFile& s) {
  const auto F = static_cast<hsize_t>(s.frames());
  const auto N = static_cast<hsize_t>(s.N);
  const auto group = root.create_group(particle_group);
  group.set_attribute("realisation", s.realisation);
  const auto box = group.create_group("box");
  box.set_attribute("dimension", std::int64_t{3});
  box.set_attribute("boundary", std::vector<std::string>(3, "periodic"));
  const auto position = group.create_group("position");
  position.write("step", s.step);
  position.write("time", s.time);
  position.write<double>("value", s.position, {F, N, 3});
  group.create_group("velocity").write<double>("value", s.velocity, {F, N, 3});
  for (const char* name : {"step", "time"}) {
    group.hard_link(std::string("position/") + name, std::string("velocity/") + name);
    group.hard_link(std::string("position/") + name, std::string("box/edges/") + name);
  }
  std::vector<double> matrices(s.frames() * 9, 0.0);
  for (std::size_t f = 0; f < s.frames(); ++f)
    for (std::size_t a = 0; a < 3; ++a) matrices[f * 9 + a * 3 + a] = s.edges_of(f)[a];
  group.write<double>("box/edges/value", matrices, {F, 3, 3});
}

void write_observables(const h5::Group& root, const SnapshotFile& s) {
  const auto particles = root.open_group(particle_group);
  for (const auto& o : frame_observables(s)) {
    const auto g = root.create_group("observables/" + o.name);
    // step and time are those of the frames: hard links to the particle group's.
    g.hard_link(std::string("/") + particle_group + "/position/step", "step");
    g.hard_link(std::string("/") + particle_group + "/position/time", "time");
    std::vector<hsize_t> shape{static_cast<hsize_t>(s.frames())};
    shape.insert(shape.end(), o.value_shape.begin(), o.value_shape.end());
    g.write<double>("value", o.values, shape);
    g.set_attribute("description", std::string_view(o.description));
    g.set_attribute("units", std::string_view(o.units));
    if (!o.components.empty()) g.set_attribute("components", std::string_view(o.components));
  }
}

}  // namespace

void export_h5md(const SnapshotFile& s, const std::filesystem::path& path, bool force) {
  if (s.d != 3)
    throw Error(fmt::format("{} is a 2D run: MDAnalysis reads 3D boxes only; --format gsd or xyz write 2D snapshots",
                            s.path.string()));
  AtomicOutput output(path, force ? AtomicOutput::IfExists::replace : AtomicOutput::IfExists::refuse);
  {
    auto file = h5::File::create(output.temporary());
    const auto root = file.root();
    const auto h5md = root.create_group("h5md");
    h5md.set_attribute("version", std::span<const std::int64_t>(std::vector<std::int64_t>{1, 1}));
    h5md.create_group("author").set_attribute("name", std::string_view(s.author));
    const auto creator = h5md.create_group("creator");
    creator.set_attribute("name", "haff export");
    creator.set_attribute("version", haff::version);
    write_particles(root, s);
    write_observables(root, s);
    const auto parameters = root.create_group("parameters");
    parameters.write_string("config_toml", s.config_toml);
    parameters.set_attribute("source", std::string_view(s.path.string()));
    parameters.set_attribute("realisation", s.realisation);
    file.close();
  }
  output.commit();
}

}  // namespace haff::md::io
