#pragma once
// The registry of observables: every measurement `haff run` can make, by the name the
// configuration uses (sampling.observables, sampling.two_time), with the series it writes, their
// value shapes, units and descriptions, and a factory for its recorder in 2D and 3D. The schema
// (md/config/schema.cpp) takes its allowed names from here, the run driver (md/run/) builds the
// recorders and the result layout from here, and docs/output.md lists it.
//
// Adding an observable: write its recorder (a OneTimeRecorder<D> or TwoTimeRecorder<D>, one
// file in md/observers/) and add one entry to build_registry() in registry.cpp, with what it needs
// of the run (ObservableNeeds: spins, positions, the structure options). No engine code, no schema
// or validation code and no output code changes.

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "md/observers/recorder.hpp"
#include "md/observers/velocity_histogram.hpp"
#include "md/observers/wave_shells.hpp"

namespace haff::md {

enum class ObservableKind {
  one_time,   // sampled on the tau grid and the t grid; named in sampling.observables
  two_time,   // from each waiting time sampling.tau_w on the lag grid; named in sampling.two_time
  histogram,  // at sampling.histogram.tau, shaped by [sampling.histogram]
};

// One output series of an observable.
struct SeriesSpec {
  std::string name;                      // below /observables (one-time, histogram) or /dynamics/all
  std::vector<std::size_t> value_shape;  // of one sample: {} scalar, {3}, {bins}
  std::string description;
  std::string units;       // in the run's units: length (sigma's), mass (m's), time
  std::string components;  // for vector values: what each component is; empty for scalars
  std::vector<std::pair<std::string, std::vector<double>>> constants;  // e.g. bin_edges
};

// What recorders take from the run's configuration beyond their sample points (the run driver
// fills it from the configuration, md/run/plan.hpp: observers know no configuration keys).
struct RecorderOptions {
  HistogramShape histogram;
  std::vector<double> box_edges;  // the box (system.d of them); the velocity-field recorders' lattice
  double sigma = 1.0;
  double shear_rate = 0.0;  // system.shear_rate of Lees-Edwards boundaries; 0: periodic
  StructureOptions structure;
  // The species of a mixture, in the order of system.species (one unnamed species: {""}).
  std::vector<std::string> species{""};
};

// What a factory needs: the options and where to sample.
struct RecorderSetup {
  RecorderOptions options;
  Clock clock = Clock::tau;
  std::vector<double> points;         // one-time and histogram
  std::vector<double> waiting, lags;  // two-time
};

template <int D>
using RecorderFactory = std::unique_ptr<Recorder<D>> (*)(const RecorderSetup&);

// A recorder's factory in both dimensions, made from one captureless generic lambda
// `[](auto dimension, const RecorderSetup& s) { return make_unique<R<decltype(dimension)::value>>(...); }`.
struct RecorderFactories {
  RecorderFactory<2> make2 = nullptr;
  RecorderFactory<3> make3 = nullptr;
};
template <class Make>
[[nodiscard]] RecorderFactories in_both_dimensions(Make) {
  return {[](const RecorderSetup& s) -> std::unique_ptr<Recorder<2>> {
            return Make{}(std::integral_constant<int, 2>{}, s);
          },
          [](const RecorderSetup& s) -> std::unique_ptr<Recorder<3>> {
            return Make{}(std::integral_constant<int, 3>{}, s);
          }};
}

// What an observable needs of the run beyond the particles' velocities. The configuration refuses
// a run that lacks it (md/config/validate.cpp), and the keys of [sampling.structure] have an effect
// only when an observable that needs them is sampled (md/config/schema.cpp).
struct ObservableNeeds {
  bool spins = false;      // angular velocities: a rule whose particles spin (md/rules/rule.hpp, has_spins)
  bool positions = false;  // positions (DSMC has them only with dsmc.track_positions)
  bool structure = false;  // the wave vectors and mesh of [sampling.structure] (RecorderOptions::structure)
  bool shear = false;      // a sheared run (system.boundary = "lees-edwards"; RecorderOptions::shear_rate)
};

struct ObservableEntry {
  std::string name;
  ObservableKind kind = ObservableKind::one_time;
  std::string summary;
  ObservableNeeds needs;
  // The series a recorder of this observable fills, in the order of its records().
  std::function<std::vector<SeriesSpec>(const RecorderOptions&)> series;
  RecorderFactories factory;

  template <int D>
  [[nodiscard]] std::unique_ptr<Recorder<D>> make(const RecorderSetup& setup) const {
    if constexpr (D == 2)
      return factory.make2(setup);
    else
      return factory.make3(setup);
  }
};

// Every observable, in documentation order.
const std::vector<ObservableEntry>& observable_registry();
// The entry named `name`; throws std::invalid_argument listing the known names.
const ObservableEntry& find_observable(std::string_view name);
std::vector<std::string> observable_names(ObservableKind kind);

// The generated table of docs/output.md (`haff run --observable-reference`), starting with the
// marker line observable_reference_marker().
std::string observable_reference_markdown();
const char* observable_reference_marker();

}  // namespace haff::md
