#pragma once
// The total kinetic energy E = sum_i m |v_i|^2 / 2 in the lab frame. Unlike the temperature it
// includes the centre-of-mass motion, so E - d N T / 2 = |P|^2 / (2 N m) checks that the total
// momentum P stays zero.

#include <vector>

#include "md/observers/one_time_recorder.hpp"

namespace haff::md {

template <int D>
class KineticEnergyRecorder final : public OneTimeRecorder<D> {
 public:
  KineticEnergyRecorder(Clock clock, std::vector<double> points) : OneTimeRecorder<D>(clock, std::move(points), 1) {}

 protected:
  void measure(const View<D>& view, double* out) override { out[0] = view.kinetic_energy(); }
};

}  // namespace haff::md
