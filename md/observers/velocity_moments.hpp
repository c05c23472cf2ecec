#pragma once
// Moments of the velocity distribution in the centre-of-mass frame, c_i = v_i - V:
//   [0] <c^2> = (1/N) sum |c_i|^2,   [1] <c^4> = (1/N) sum |c_i|^4,
//   [2] a2 = d/(d+2) <c^4>/<c^2>^2 - 1,
// the kurtosis (second Sonine) coefficient, zero for a Maxwellian [T. P. C. van Noije and
// M. H. Ernst, Granular Matter 1, 57 (1998), Eq. (7)].

#include <vector>

#include "md/observers/centre_of_mass.hpp"
#include "md/observers/one_time_recorder.hpp"

namespace haff::md {

template <int D>
class VelocityMomentsRecorder final : public OneTimeRecorder<D> {
 public:
  static constexpr std::size_t values = 3;
  VelocityMomentsRecorder(Clock clock, std::vector<double> points)
      : OneTimeRecorder<D>(clock, std::move(points), values) {}

 protected:
  void measure(const View<D>& view, double* out) override {
    const Vec<D> V = mean_velocity(view);
    double s2 = 0.0, s4 = 0.0;
    for (std::size_t i = 0; i < view.size(); ++i) {
      const double c2 = norm2<D>(relative_velocity(view, i, V));
      s2 += c2;
      s4 += c2 * c2;
    }
    const double n = static_cast<double>(view.size());
    const double m2 = s2 / n, m4 = s4 / n;
    out[0] = m2;
    out[1] = m4;
    out[2] = static_cast<double>(D) / (D + 2.0) * m4 / (m2 * m2) - 1.0;
  }
};

}  // namespace haff::md
