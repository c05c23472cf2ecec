#pragma once
// The first two Sonine coefficients of the velocity distribution, from the moments of the
// centre-of-mass-frame velocities c_i = v_i - V. With x = c^2 / <c^2> scaled so that a Maxwellian
// has <x^2> = d(d+2)/d^2 and <x^3> = d(d+2)(d+4)/d^3, the Sonine expansion gives
//   <c^4>/<c^4>_M = 1 + a2,   <c^6>/<c^6>_M = 1 + 3 a2 - a3,
// so [0] a2 = d/(d+2) <c^4>/<c^2>^2 - 1 and [1] a3 = 1 + 3 a2 - d^2/((d+2)(d+4)) <c^6>/<c^2>^3
// [N. V. Brilliantov and T. Poeschel, EPL 74, 424 (2006)]. a3 is of the same order as a2 in the
// homogeneous cooling state, which is why it is measured (docs/dsmc.md).

#include <cstddef>
#include <vector>

#include "md/observers/centre_of_mass.hpp"
#include "md/observers/one_time_recorder.hpp"

namespace haff::md {

template <int D>
class SonineCoefficientsRecorder final : public OneTimeRecorder<D> {
 public:
  static constexpr std::size_t values = 2;
  SonineCoefficientsRecorder(Clock clock, std::vector<double> points)
      : OneTimeRecorder<D>(clock, std::move(points), values) {}

 protected:
  void measure(const View<D>& view, double* out) override {
    const Vec<D> V = mean_velocity(view);
    double s2 = 0.0, s4 = 0.0, s6 = 0.0;
    for (std::size_t i = 0; i < view.size(); ++i) {
      const double c2 = norm2<D>(relative_velocity(view, i, V));
      s2 += c2;
      s4 += c2 * c2;
      s6 += c2 * c2 * c2;
    }
    const double n = static_cast<double>(view.size());
    const double m2 = s2 / n, m4 = s4 / n, m6 = s6 / n;
    const double d = D;
    const double a2 = d / (d + 2.0) * m4 / (m2 * m2) - 1.0;
    out[0] = a2;
    out[1] = 1.0 + 3.0 * a2 - d * d / ((d + 2.0) * (d + 4.0)) * m6 / (m2 * m2 * m2);
  }
};

}  // namespace haff::md
