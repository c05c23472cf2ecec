#pragma once
// The two-time mean-square displacement from each waiting time w,
//   MSD(w, w + lag) = (1/N) sum_i |dx_i - dX|^2,   dx_i = x_i(w + lag) - x_i(w),
// with unwrapped positions (periodic images counted) and dX the mean displacement, i.e. in the
// centre-of-mass frame (dX is zero up to round-off unless a thermostat moves the centre of mass).
// In the elastic gas MSD grows as 2 d D_self lag at long lags [Einstein relation; e.g. Hansen and
// McDonald, Theory of Simple Liquids, 3rd ed., sec. 7.2]. The positions at w are stored once, by
// particle identity. One series [waiting][lags].

#include <cstddef>
#include <vector>

#include "md/observers/two_time_recorder.hpp"

namespace haff::md {

template <int D>
class MeanSquareDisplacementRecorder final : public TwoTimeRecorder<D> {
 public:
  MeanSquareDisplacementRecorder(Clock clock, std::vector<double> waiting, std::vector<double> lags)
      : TwoTimeRecorder<D>(clock, std::move(waiting), std::move(lags), 1) {}

 protected:
  std::vector<double> capture(const View<D>& view) override {
    std::vector<double> x(view.size() * D);
    for (std::size_t i = 0; i < view.size(); ++i) {
      const Vec<D> p = view.unwrapped_position(i);
      for (int k = 0; k < D; ++k) x[D * view.id(i) + k] = p[k];
    }
    return x;
  }
  void evaluate(const View<D>& view, const std::vector<double>& captured, double* out) override {
    const std::size_t n = view.size();
    Vec<D> mean{};
    double s = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const Vec<D> p = view.unwrapped_position(i);
      const double* w = captured.data() + D * view.id(i);
      for (int k = 0; k < D; ++k) {
        const double dx = p[k] - w[k];
        mean[k] += dx;
        s += dx * dx;
      }
    }
    const double N = static_cast<double>(n);
    double m2 = 0.0;
    for (int k = 0; k < D; ++k) m2 += (mean[k] / N) * (mean[k] / N);
    out[0] = s / N - m2;
  }
};

}  // namespace haff::md
