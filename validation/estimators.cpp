#include "validation/estimators.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "md/stats/blocking.hpp"
#include "md/stats/summary.hpp"

namespace haff::validation {

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
bool usable(double x, double y, double w) {
  return std::isfinite(x) && std::isfinite(y) && std::isfinite(w) && w > 0;
}
}  // namespace

Estimate mean_over_realisations(std::span<const double> values) {
  const md::stats::Summary s = md::stats::summarise(values);
  Estimate e;
  e.value = s.mean;
  e.stderr_ = s.error;
  e.samples = static_cast<std::size_t>(s.count);
  e.distribution = Distribution::student_t;
  e.dof = s.count >= 2 ? static_cast<double>(s.count - 1) : nan;
  e.method = fmt::format("mean +- standard error over {} realisations", s.count);
  return e;
}

Estimate blocking_mean(std::span<const double> series, std::size_t min_blocks) {
  const md::stats::BlockingResult b = md::stats::blocking_analysis(series, min_blocks);
  Estimate e;
  e.value = b.mean;
  e.stderr_ = b.error();
  const auto blocks = b.levels.at(b.plateau).blocks;
  e.samples = blocks;
  e.distribution = Distribution::student_t;
  e.dof = static_cast<double>(blocks - 1);
  e.method = fmt::format("time average of one run, blocking error at {} blocks of {} samples{}", blocks,
                         b.levels.at(b.plateau).block_size, b.converged ? "" : " (no plateau: a lower bound)");
  return e;
}

Estimate jackknife(std::size_t realisations, const std::function<double(const std::vector<bool>& keep)>& statistic) {
  Estimate e;
  e.samples = realisations;
  e.distribution = Distribution::student_t;
  e.method = fmt::format("delete-one jackknife over {} realisations", realisations);
  std::vector<bool> keep(realisations, true);
  e.value = statistic(keep);
  if (realisations < 2) return e;
  std::vector<double> partial(realisations);
  double mean = 0.0;
  for (std::size_t i = 0; i < realisations; ++i) {
    keep[i] = false;
    partial[i] = statistic(keep);
    keep[i] = true;
    mean += partial[i];
  }
  mean /= static_cast<double>(realisations);
  double ss = 0.0;
  for (double p : partial) ss += (p - mean) * (p - mean);
  const double R = static_cast<double>(realisations);
  e.stderr_ = std::sqrt((R - 1.0) / R * ss);
  e.dof = R - 1.0;
  return e;
}

LineFit fit_line(std::span<const double> x, std::span<const double> y, std::span<const double> w) {
  if (x.size() != y.size() || x.size() != w.size()) throw std::invalid_argument("fit_line: sizes differ");
  // Centred sums (about the weighted mean of x) keep the normal equations well conditioned.
  double sw = 0, sx = 0, sy = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (usable(x[i], y[i], w[i])) {
      sw += w[i];
      sx += w[i] * x[i];
      sy += w[i] * y[i];
      ++n;
    }
  LineFit f;
  f.points = n;
  if (n < 2) return f;
  const double mx = sx / sw, my = sy / sw;
  double sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (usable(x[i], y[i], w[i])) {
      sxx += w[i] * (x[i] - mx) * (x[i] - mx);
      sxy += w[i] * (x[i] - mx) * (y[i] - my);
    }
  if (!(sxx > 0)) return f;
  f.slope = sxy / sxx;
  f.intercept = my - f.slope * mx;
  return f;
}

std::array<double, 2> fit_quadratic_through_origin(std::span<const double> x, std::span<const double> y,
                                                   std::span<const double> w) {
  if (x.size() != y.size() || x.size() != w.size()) throw std::invalid_argument("fit_quadratic: sizes differ");
  double s2 = 0, s3 = 0, s4 = 0, t1 = 0, t2 = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (usable(x[i], y[i], w[i]) && x[i] != 0.0) {
      const double xi = x[i], wi = w[i];
      s2 += wi * xi * xi;
      s3 += wi * xi * xi * xi;
      s4 += wi * xi * xi * xi * xi;
      t1 += wi * xi * y[i];
      t2 += wi * xi * xi * y[i];
      ++n;
    }
  if (n < 2) return {nan, nan};
  const double det = s2 * s4 - s3 * s3;
  if (!(std::abs(det) > 1e-300)) return {nan, nan};
  return {(t1 * s4 - t2 * s3) / det, (s2 * t2 - s3 * t1) / det};
}

std::vector<std::size_t> window_indices(std::span<const double> grid, double lo, double hi) {
  std::vector<std::size_t> out;
  const double slack = 1e-9 * std::max({1.0, std::abs(lo), std::abs(hi)});
  for (std::size_t i = 0; i < grid.size(); ++i)
    if (grid[i] >= lo - slack && grid[i] <= hi + slack) out.push_back(i);
  return out;
}

}  // namespace haff::validation
