#pragma once
// Base of the one-time recorders: a quantity A sampled at fixed points of one clock (tau or t),
// with a fixed number of values per sample. The records are [points][values] and, per sample, the
// reading of the other clock (t on the tau grid, tau on the t grid); points a realisation never
// reaches stay NaN.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "md/observers/recorder.hpp"

namespace haff::md {

template <int D>
class OneTimeRecorder : public Recorder<D> {
 public:
  OneTimeRecorder(Clock clock, std::vector<double> points, std::size_t values_per_sample)
      : clock_(clock),
        points_(std::move(points)),
        size_(values_per_sample),
        values_(points_.size() * values_per_sample, not_sampled),
        other_(points_.size(), not_sampled) {
    require_increasing(points_, "one-time recorder");
  }

  [[nodiscard]] double next_tau() const final { return clock_ == Clock::tau ? next_point() : infinity; }
  [[nodiscard]] double next_time() const final { return clock_ == Clock::time ? next_point() : infinity; }

  void sample(const View<D>& view, Clock) final {
    other_[next_] = clock_ == Clock::tau ? view.time() : view.tau();
    measure(view, values_.data() + next_ * size_);
    ++next_;
  }

  [[nodiscard]] std::vector<SeriesRecord> records() const override { return {SeriesRecord{values_, other_}}; }

  void save(StateArrays& s, const std::string& prefix) const final {
    s.put_scalar(prefix + "/next", static_cast<std::uint64_t>(next_));
    s.put(prefix + "/values", values_);
    s.put(prefix + "/other_clock", other_);
    save_extra(s, prefix);
  }
  void load(const StateArrays& s, const std::string& prefix) final {
    next_ = static_cast<std::size_t>(s.scalar<std::uint64_t>(prefix + "/next"));
    values_ = s.get<double>(prefix + "/values", values_.size());
    other_ = s.get<double>(prefix + "/other_clock", other_.size());
    load_extra(s, prefix);
  }

  [[nodiscard]] Clock clock() const { return clock_; }
  [[nodiscard]] const std::vector<double>& points() const { return points_; }
  // Values of sample k (values_per_sample of them).
  [[nodiscard]] const double* at(std::size_t k) const { return values_.data() + k * size_; }
  [[nodiscard]] std::size_t samples_taken() const { return next_; }

 protected:
  // Writes the values of one sample to out[0 .. values_per_sample).
  virtual void measure(const View<D>& view, double* out) = 0;
  // State beyond the stored samples (e.g. the previous sample of an interval estimate).
  virtual void save_extra(StateArrays&, const std::string&) const {}
  virtual void load_extra(const StateArrays&, const std::string&) {}

 private:
  static constexpr double infinity = std::numeric_limits<double>::infinity();
  [[nodiscard]] double next_point() const { return next_ < points_.size() ? points_[next_] : infinity; }

  Clock clock_;
  std::vector<double> points_;
  std::size_t size_;
  std::vector<double> values_;
  std::vector<double> other_;
  std::size_t next_ = 0;
};

}  // namespace haff::md
