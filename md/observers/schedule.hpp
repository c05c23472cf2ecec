#pragma once
// A sorted list of sample points on one clock, consumed in order: the building block of most
// observers' next_tau()/next_time().

#include <algorithm>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <vector>

#include "md/common/observer.hpp"

namespace haff::md {

class SampleSchedule {
 public:
  SampleSchedule() = default;
  SampleSchedule(Clock clock, std::vector<double> points) : clock_(clock), points_(std::move(points)) {
    std::sort(points_.begin(), points_.end());
    points_.erase(std::unique(points_.begin(), points_.end()), points_.end());
  }
  // n + 1 points first, first + step, ..., first + n step.
  static SampleSchedule linear(Clock clock, double first, double step, std::size_t n) {
    if (!(step > 0.0)) throw std::invalid_argument("sample step must be positive");
    std::vector<double> p(n + 1);
    for (std::size_t k = 0; k <= n; ++k) p[k] = first + step * static_cast<double>(k);
    return SampleSchedule(clock, std::move(p));
  }

  [[nodiscard]] Clock clock() const { return clock_; }
  [[nodiscard]] double next() const { return next_ < points_.size() ? points_[next_] : infinity; }
  [[nodiscard]] double next_on(Clock c) const { return c == clock_ ? next() : infinity; }
  void advance() { ++next_; }
  [[nodiscard]] bool done() const { return next_ >= points_.size(); }
  [[nodiscard]] const std::vector<double>& points() const { return points_; }

 private:
  static constexpr double infinity = std::numeric_limits<double>::infinity();
  Clock clock_ = Clock::tau;
  std::vector<double> points_;
  std::size_t next_ = 0;
};

}  // namespace haff::md
