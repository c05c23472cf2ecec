#pragma once
// The two-time transverse current correlation of the smallest |k| shells,
//   F_perp(k; w, w + lag) = <j_perp_k(w) . j_perp_-k(w + lag)> / ((d - 1) N),
// j_perp_k = j_k - (khat.j_k) khat the transverse part of the momentum density (centre-of-mass
// frame, md/observers/fourier_sums.hpp), <.> the average over the vectors of a shell (the real
// part: the +-k pair is counted once). F_perp(k; w, w) is S_perp(k) at w. In hydrodynamics it
// decays as exp(-nu k^2 lag) in the heated steady state, nu the kinematic viscosity: the
// velocity-field counterpart of the velocity autocorrelation C(w, w + lag).
//
// Two series, each [waiting][lags][shells]: F_perp, and F_perp / F_perp(w, w) per realisation.
// The capture at w is j_perp_k of the followed vectors (2 d doubles each) and F_perp(w, w).

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

#include "md/observers/centre_of_mass.hpp"
#include "md/observers/fourier_sums.hpp"
#include "md/observers/two_time_recorder.hpp"
#include "md/observers/wave_shells.hpp"

namespace haff::md {

template <int D>
class TransverseCorrelationRecorder final : public TwoTimeRecorder<D> {
 public:
  TransverseCorrelationRecorder(Clock clock, std::vector<double> waiting, std::vector<double> lags, WaveShells shells,
                                std::size_t followed)
      : TwoTimeRecorder<D>(clock, std::move(waiting), std::move(lags), 2 * std::min(followed, shells.exact_shells())),
        shells_(std::move(shells)),
        followed_(std::min(followed, shells_.exact_shells())) {}

  [[nodiscard]] std::vector<SeriesRecord> records() const override {
    const auto both = TwoTimeRecorder<D>::records().front().values;
    const std::size_t pairs = both.size() / (2 * followed_);
    std::vector<SeriesRecord> out(2, SeriesRecord{std::vector<double>(pairs * followed_), {}});
    for (std::size_t p = 0; p < pairs; ++p)
      for (std::size_t s = 0; s < followed_; ++s) {
        out[0].values[p * followed_ + s] = both[(2 * p) * followed_ + s];
        out[1].values[p * followed_ + s] = both[(2 * p + 1) * followed_ + s];
      }
    return out;
  }

 protected:
  std::vector<double> capture(const View<D>& view) override {
    std::vector<double> c = transverse_currents(view);
    const std::vector<double> equal = correlate(view, c, c);
    c.insert(c.end(), equal.begin(), equal.end());
    return c;
  }
  void evaluate(const View<D>& view, const std::vector<double>& captured, double* out) override {
    const std::vector<double> now = transverse_currents(view);
    const std::vector<double> f = correlate(view, captured, now);
    const double* equal = captured.data() + now.size();
    for (std::size_t s = 0; s < followed_; ++s) {
      out[s] = f[s];
      out[followed_ + s] = f[s] / equal[s];
    }
  }

 private:
  [[nodiscard]] std::size_t vectors() const { return shells_.first[followed_]; }
  // j_perp of each followed vector: d (re, im) pairs.
  std::vector<double> transverse_currents(const View<D>& view) const {
    const FourierSums sums = fourier_sums(view, shells_, mean_velocity(view), vectors());
    std::vector<double> out(vectors() * 2 * D);
    for (std::size_t m = 0; m < vectors(); ++m) {
      const double* j = sums.at(m) + 2;
      const Vec<D> khat = wave_direction<D>(shells_, m, view.box().edge);
      double lr = 0.0, li = 0.0;
      for (int a = 0; a < D; ++a) {
        lr += khat[a] * j[2 * a];
        li += khat[a] * j[2 * a + 1];
      }
      for (int a = 0; a < D; ++a) {
        out[m * 2 * D + 2 * a] = j[2 * a] - lr * khat[a];
        out[m * 2 * D + 2 * a + 1] = j[2 * a + 1] - li * khat[a];
      }
    }
    return out;
  }
  // Re <a_k . conj(b_k)> / ((d - 1) N) per followed shell.
  std::vector<double> correlate(const View<D>& view, const std::vector<double>& a, const std::vector<double>& b) const {
    std::vector<double> f(followed_, 0.0);
    for (std::size_t s = 0; s < followed_; ++s) {
      for (std::size_t m = shells_.first[s]; m < shells_.first[s + 1]; ++m)
        for (int c = 0; c < 2 * D; ++c) f[s] += a[m * 2 * D + c] * b[m * 2 * D + c];
      f[s] /= (D - 1) * static_cast<double>(view.size()) * shells_.count[s];
    }
    return f;
  }

  WaveShells shells_;
  std::size_t followed_;
};

}  // namespace haff::md
