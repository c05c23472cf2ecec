#pragma once
// Small observers for the DSMC tests: per-sample velocity moments and the velocity
// autocorrelation from a waiting time. They use only the View<D> interface every observer sees,
// so they run unchanged on the engine (and will give way to the shared observers of md/observers/).

#include <cstdint>
#include <limits>
#include <vector>

#include "md/observers/observer.hpp"
#include "md/observers/schedule.hpp"
#include "md/view.hpp"

namespace haff::md::dsmc::testing {

// Moments of the velocities in the centre-of-mass frame at each sample point.
struct MomentSample {
  double tau, time, T, a2;
  std::uint64_t collisions;
};

template <int D>
MomentSample moments_of(const View<D>& v) {
  const std::size_t n = v.size();
  Vec<D> mean{};
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < D; ++k) mean[k] += v.velocity(i)[k];
  for (int k = 0; k < D; ++k) mean[k] /= static_cast<double>(n);
  double m2 = 0.0, m4 = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    double c2 = 0.0;
    for (int k = 0; k < D; ++k) {
      const double c = v.velocity(i)[k] - mean[k];
      c2 += c * c;
    }
    m2 += c2;
    m4 += c2 * c2;
  }
  m2 /= static_cast<double>(n);
  m4 /= static_cast<double>(n);
  // a2 = d/(d+2) <v^4>/<v^2>^2 - 1 (the fourth cumulant; 0 for a Maxwellian).
  const double a2 = static_cast<double>(D) / (D + 2.0) * m4 / (m2 * m2) - 1.0;
  return {v.tau(), v.time(), v.mass() * m2 / D, a2, v.counters().collisions};
}

template <int D>
class MomentObserver final : public Observer<D> {
 public:
  explicit MomentObserver(SampleSchedule schedule) : schedule_(std::move(schedule)) {}
  [[nodiscard]] double next_tau() const override { return schedule_.next_on(Clock::tau); }
  [[nodiscard]] double next_time() const override { return schedule_.next_on(Clock::time); }
  void sample(const View<D>& view, Clock) override {
    samples_.push_back(moments_of(view));
    schedule_.advance();
  }
  [[nodiscard]] const std::vector<MomentSample>& samples() const { return samples_; }

 private:
  SampleSchedule schedule_;
  std::vector<MomentSample> samples_;
};

// C(tau_w, tau) = (1/N) sum_i v_i(tau_w) . v_i(tau) in the tau clock, for one waiting time and a
// list of lags; particles followed by their identity.
struct CorrelationSample {
  double lag;                // tau - tau_w, exact (from the collision counts)
  std::uint64_t collisions;  // since tau_w
  double value;
};

template <int D>
class AutocorrelationObserver final : public Observer<D> {
 public:
  AutocorrelationObserver(double tau_w, const std::vector<double>& lags) {
    std::vector<double> points{tau_w};
    for (double l : lags) points.push_back(tau_w + l);
    schedule_ = SampleSchedule(Clock::tau, points);
  }
  [[nodiscard]] double next_tau() const override { return schedule_.next_on(Clock::tau); }
  void sample(const View<D>& view, Clock) override {
    const std::vector<double> v = view.velocities_by_id();
    if (reference_.empty()) {
      reference_ = v;
      collisions_w_ = view.counters().collisions;
      tau_w_ = view.tau();
    }
    double s = 0.0;
    for (std::size_t k = 0; k < v.size(); ++k) s += reference_[k] * v[k];
    samples_.push_back(
        {view.tau() - tau_w_, view.counters().collisions - collisions_w_, s / static_cast<double>(view.size())});
    schedule_.advance();
  }
  [[nodiscard]] const std::vector<CorrelationSample>& samples() const { return samples_; }

 private:
  SampleSchedule schedule_;
  std::vector<double> reference_;
  std::uint64_t collisions_w_ = 0;
  double tau_w_ = 0.0;
  std::vector<CorrelationSample> samples_;
};

}  // namespace haff::md::dsmc::testing
