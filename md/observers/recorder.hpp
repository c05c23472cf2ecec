#pragma once
// Recorders: observers whose measurements end up in the result file. Each fills one or more
// output series with one record per realisation (md/io/results.hpp) and can save and restore its
// accumulators, so that a run resumed from a checkpoint produces the same records bit for bit.
//
// The engine only sees the Observer<D> interface; the run driver (md/run/) creates recorders
// through the registry (md/observers/registry.hpp), attaches them at the start of production,
// and collects records() at the end.

#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "md/common/observer.hpp"
#include "md/common/state_arrays.hpp"

namespace haff::md {

// One realisation's record of one series.
struct SeriesRecord {
  std::vector<double> values;       // in the layout of the series' table (NaN: not reached)
  std::vector<double> other_clock;  // one-time series: t at each tau sample, or tau at each t sample
  bool operator==(const SeriesRecord&) const = default;
};

template <int D>
class Recorder : public Observer<D> {
 public:
  // One record per series the recorder declared in the registry, in that order.
  [[nodiscard]] virtual std::vector<SeriesRecord> records() const = 0;
  // Called once by the run driver when production starts (t = 0, tau = 0), before any sample or
  // collision is reported; recorders that integrate over time take their initial state here.
  virtual void start(const View<D>&) {}
  // Everything that differs from a freshly constructed recorder, under names starting with
  // `prefix` + "/"; load() expects a recorder constructed with the same setup.
  virtual void save(StateArrays& state, const std::string& prefix) const = 0;
  virtual void load(const StateArrays& state, const std::string& prefix) = 0;
};

inline constexpr double not_sampled = std::numeric_limits<double>::quiet_NaN();

// Throws unless `points` is strictly increasing (sample schedules must be).
inline void require_increasing(const std::vector<double>& points, const char* what) {
  for (std::size_t k = 1; k < points.size(); ++k)
    if (!(points[k] > points[k - 1]))
      throw std::invalid_argument(std::string(what) + ": sample points must be strictly increasing");
}

}  // namespace haff::md
