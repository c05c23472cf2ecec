#pragma once
// The collision frequency per particle, omega = d tau / d t = 2 dC / (N dt), measured over the
// interval since the previous sample point of the same grid (for the first sample: since the
// start of production, t = 0 and C = 0). It is an interval average, not an instantaneous
// estimate: on a grid that is fine compared with the time over which T changes it approaches
// the instantaneous frequency, which kinetic theory gives as omega = 4 sqrt(pi) n sigma^2 chi
// sqrt(T/m) in 3D [Enskog; e.g. Brilliantov & Poeschel, Kinetic Theory of Granular Gases, OUP
// 2004, ch. 6]. A sample with no time elapsed since the previous one (the point tau = 0) is NaN.
// The total rate of the system is N omega / 2.

#include <cstdint>
#include <string>
#include <vector>

#include "md/observers/one_time_recorder.hpp"

namespace haff::md {

template <int D>
class CollisionRateRecorder final : public OneTimeRecorder<D> {
 public:
  CollisionRateRecorder(Clock clock, std::vector<double> points) : OneTimeRecorder<D>(clock, std::move(points), 1) {}

 protected:
  void measure(const View<D>& view, double* out) override {
    const double dt = view.time() - previous_time_;
    const std::uint64_t dc = view.counters().collisions - previous_collisions_;
    out[0] = dt > 0.0 ? 2.0 * static_cast<double>(dc) / (static_cast<double>(view.size()) * dt) : not_sampled;
    previous_time_ = view.time();
    previous_collisions_ = view.counters().collisions;
  }
  void save_extra(StateArrays& s, const std::string& prefix) const override {
    s.put_scalar(prefix + "/previous_time", previous_time_);
    s.put_scalar(prefix + "/previous_collisions", previous_collisions_);
  }
  void load_extra(const StateArrays& s, const std::string& prefix) override {
    previous_time_ = s.scalar<double>(prefix + "/previous_time");
    previous_collisions_ = s.scalar<std::uint64_t>(prefix + "/previous_collisions");
  }

 private:
  double previous_time_ = 0.0;
  std::uint64_t previous_collisions_ = 0;
};

}  // namespace haff::md
