#pragma once
// The granular temperature T = m <|v - V|^2> / d in the centre-of-mass frame (V the mean
// velocity), the quantity of Haff's law [P. K. Haff, J. Fluid Mech. 134, 401 (1983)]; of a mixture,
// sum_i m_i |v_i - u|^2 / (d N) = sum_s x_s T_s with u the mass-averaged velocity.

#include <vector>

#include "md/observers/centre_of_mass.hpp"
#include "md/observers/one_time_recorder.hpp"

namespace haff::md {

template <int D>
class TemperatureRecorder final : public OneTimeRecorder<D> {
 public:
  TemperatureRecorder(Clock clock, std::vector<double> points) : OneTimeRecorder<D>(clock, std::move(points), 1) {}

 protected:
  void measure(const View<D>& view, double* out) override {
    const Vec<D> V = mean_velocity(view);
    double s = 0.0;
    if (view.has_species()) {
      // A mixture: sum_i m_i |v_i - u|^2 / (d N) = sum_s x_s T_s (md/observers/species_temperature.hpp).
      for (std::size_t i = 0; i < view.size(); ++i) s += view.mass(i) * norm2<D>(relative_velocity(view, i, V));
      out[0] = s / (D * static_cast<double>(view.size()));
      return;
    }
    for (std::size_t i = 0; i < view.size(); ++i) s += norm2<D>(relative_velocity(view, i, V));
    out[0] = view.mass() * s / (D * static_cast<double>(view.size()));
  }
};

}  // namespace haff::md
