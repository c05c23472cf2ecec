#include "md/io/frame_observables.hpp"

#include <fmt/format.h>

#include "md/common/box.hpp"
#include "md/common/counters.hpp"
#include "md/common/view.hpp"
#include "md/io/h5.hpp"
#include "md/observers/registry.hpp"

namespace haff::md::io {

namespace {

// Frame f of `s` as the view a recorder samples: velocities and positions in identity order, all
// at the frame's time, the collision count of the frame.
template <int D>
std::vector<double> measure(const ObservableEntry& entry, const SnapshotFile& s, std::size_t f) {
  static_assert(sizeof(Vec<D>) == D * sizeof(double));
  ParticleArrays<D> arrays;
  arrays.v = reinterpret_cast<const std::byte*>(s.velocity_of(f).data());
  arrays.v_stride = sizeof(Vec<D>);
  arrays.x = reinterpret_cast<const std::byte*>(s.position_of(f).data());
  arrays.x_stride = sizeof(Vec<D>);
  Box<D> box;
  const auto edges = s.edges_of(f);
  for (int k = 0; k < D; ++k) box.edge[static_cast<std::size_t>(k)] = edges[static_cast<std::size_t>(k)];
  Counters counters;
  counters.collisions = static_cast<std::uint64_t>(s.step[f]);
  const View<D> view(arrays, s.N, box, s.sigma, s.mass, s.time[f], counters);
  RecorderSetup setup;
  setup.clock = Clock::tau;
  setup.points = {view.tau()};
  setup.options.box_edges.assign(edges.begin(), edges.end());
  setup.options.sigma = s.sigma;
  auto recorder = entry.make<D>(setup);
  recorder->sample(view, Clock::tau);
  return recorder->records().at(0).values;
}

}  // namespace

const std::vector<std::string>& frame_observable_names() {
  static const std::vector<std::string> names{
      "tau", "collisions", "temperature", "kinetic_energy", "velocity_moments", "sonine_coefficients"};
  return names;
}

std::vector<FrameObservable> frame_observables(const SnapshotFile& s) {
  std::vector<FrameObservable> out;
  for (const auto& name : frame_observable_names()) {
    const auto& entry = find_observable(name);
    const auto spec = entry.series(RecorderOptions{}).at(0);
    FrameObservable o{name, spec.value_shape, {}, spec.description, spec.units, spec.components};
    for (std::size_t f = 0; f < s.frames(); ++f) {
      const auto v = s.d == 2 ? measure<2>(entry, s, f) : measure<3>(entry, s, f);
      o.values.insert(o.values.end(), v.begin(), v.end());
    }
    std::size_t per_frame = 1;
    for (auto n : o.value_shape) per_frame *= n;
    if (o.values.size() != per_frame * s.frames())
      throw Error(fmt::format("{}: the recorder of {} gave {} values for {} frames", s.path.string(), name,
                              o.values.size(), s.frames()));
    out.push_back(std::move(o));
  }
  return out;
}

}  // namespace haff::md::io
