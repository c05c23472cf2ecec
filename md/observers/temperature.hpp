#pragma once
// Records the granular temperature T = m <|v - V|^2> / d (centre-of-mass frame), the time, tau,
// the collision count and the collisional virial at each sample point.

#include <cstdint>
#include <vector>

#include "md/common/observer.hpp"
#include "md/observers/schedule.hpp"

namespace haff::md {

struct TemperatureSample {
  double tau, time, temperature, kinetic_energy, virial, energy_loss;
  std::uint64_t collisions;
};

template <int D>
class TemperatureObserver final : public Observer<D> {
 public:
  explicit TemperatureObserver(SampleSchedule schedule) : schedule_(std::move(schedule)) {}

  [[nodiscard]] double next_tau() const override { return schedule_.next_on(Clock::tau); }
  [[nodiscard]] double next_time() const override { return schedule_.next_on(Clock::time); }
  void sample(const View<D>& view, Clock) override {
    samples_.push_back(TemperatureSample{view.tau(), view.time(), view.temperature(), view.kinetic_energy(),
                                         view.counters().virial, view.counters().energy_loss,
                                         view.counters().collisions});
    schedule_.advance();
  }
  [[nodiscard]] const std::vector<TemperatureSample>& samples() const { return samples_; }

 private:
  SampleSchedule schedule_;
  std::vector<TemperatureSample> samples_;
};

}  // namespace haff::md
