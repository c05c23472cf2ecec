#pragma once
// The three clocks of a run, read at each sample: the production time t, tau = 2 C / N (collisions
// per particle) and the collision count C, all counted from the start of production. On the tau
// grid `time` is the interesting one (t(tau)); on the t grid `tau` and `collisions` are.

#include <vector>

#include "md/observers/one_time_recorder.hpp"

namespace haff::md {

template <int D>
class TimeRecorder final : public OneTimeRecorder<D> {
 public:
  TimeRecorder(Clock clock, std::vector<double> points) : OneTimeRecorder<D>(clock, std::move(points), 1) {}

 protected:
  void measure(const View<D>& view, double* out) override { out[0] = view.time(); }
};

template <int D>
class TauRecorder final : public OneTimeRecorder<D> {
 public:
  TauRecorder(Clock clock, std::vector<double> points) : OneTimeRecorder<D>(clock, std::move(points), 1) {}

 protected:
  void measure(const View<D>& view, double* out) override { out[0] = view.tau(); }
};

template <int D>
class CollisionCountRecorder final : public OneTimeRecorder<D> {
 public:
  CollisionCountRecorder(Clock clock, std::vector<double> points) : OneTimeRecorder<D>(clock, std::move(points), 1) {}

 protected:
  // Exact as a double up to 2^53 collisions.
  void measure(const View<D>& view, double* out) override { out[0] = static_cast<double>(view.counters().collisions); }
};

}  // namespace haff::md
