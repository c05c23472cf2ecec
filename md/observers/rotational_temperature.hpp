#pragma once
// The rotational temperature of rough particles, T_rot = I <|omega|^2> / d_rot (d_rot = 3 in 3D,
// 1 in 2D; I = q m sigma^2 / 4), beside the translational T of granular_temperature.hpp
// [Huthmann & Zippelius, Phys. Rev. E 56, R6275 (1997)]. The mean spin is not subtracted: unlike
// the momentum, the total spin is not conserved by collisions.

#include <vector>

#include "md/observers/one_time_recorder.hpp"

namespace haff::md {

template <int D>
class RotationalTemperatureRecorder final : public OneTimeRecorder<D> {
 public:
  RotationalTemperatureRecorder(Clock clock, std::vector<double> points)
      : OneTimeRecorder<D>(clock, std::move(points), 1) {}

 protected:
  // NaN for smooth particles (the configuration refuses the observable without the rough rule).
  void measure(const View<D>& view, double* out) override { out[0] = view.rotational_temperature(); }
};

}  // namespace haff::md
