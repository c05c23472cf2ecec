#pragma once
// Estimators of measured values and their standard errors.
//
// The rule throughout: a realisation is the independent unit. A curve measured in one
// realisation (T(tau), C(tau_w, tau)) is correlated along its points, so its points are never
// treated as independent. Instead each realisation is reduced to one number (a time average, a
// fitted slope), and the estimate is the mean of those numbers over realisations with the
// standard error of that mean, whose null distribution is Student's t with R - 1 degrees of
// freedom. A single long run of a steady state uses blocking (Flyvbjerg & Petersen, J. Chem.
// Phys. 91, 461 (1989)) instead. Statistics that are not a mean of per-realisation numbers (a
// ratio of ensemble means, the log of an ensemble-mean excess) use the delete-one jackknife
// over realisations (Efron & Stein, Ann. Stat. 9, 586 (1981)).

#include <array>
#include <cstddef>
#include <functional>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "validation/check.hpp"

namespace haff::validation {

struct Estimate {
  double value = std::numeric_limits<double>::quiet_NaN();
  double stderr_ = std::numeric_limits<double>::quiet_NaN();
  Distribution distribution = Distribution::student_t;
  double dof = std::numeric_limits<double>::quiet_NaN();
  std::size_t samples = 0;  // realisations, or blocks
  std::string method;       // e.g. "mean over 16 realisations"
};

// Mean of independent per-realisation values (NaN entries are missing and skipped) with the
// standard error s/sqrt(R), t-distributed with R - 1 degrees of freedom. Fewer than 2 values: the
// stderr is NaN (a check built on it fails rather than pretending to be exact).
Estimate mean_over_realisations(std::span<const double> values);

// Blocking analysis of one equally spaced, stationary series (md/stats/blocking.hpp): the mean
// and its error at the plateau; dof = blocks - 1 at the chosen level.
Estimate blocking_mean(std::span<const double> series, std::size_t min_blocks = 16);

// Delete-one jackknife: `statistic(keep)` evaluates the statistic on the realisations whose
// `keep` flag is set. Returns the full-sample value and sqrt((R-1)/R sum (theta_i - mean)^2),
// t-distributed with R - 1 degrees of freedom.
Estimate jackknife(std::size_t realisations, const std::function<double(const std::vector<bool>& keep)>& statistic);

// Weighted least squares of y = a + b x over the points with finite x, y and w > 0.
struct LineFit {
  double intercept = std::numeric_limits<double>::quiet_NaN();
  double slope = std::numeric_limits<double>::quiet_NaN();
  std::size_t points = 0;
};
LineFit fit_line(std::span<const double> x, std::span<const double> y, std::span<const double> w);

// Weighted least squares of y = b1 x + b2 x^2 (through the origin: for ln Cbar, which is 0 at
// lag 0 by definition). Returns {b1, b2}; NaN with fewer than 2 usable points.
std::array<double, 2> fit_quadratic_through_origin(std::span<const double> x, std::span<const double> y,
                                                   std::span<const double> w);

// Indices i with lo <= grid[i] <= hi (a small relative slack absorbs round-off of grid points).
std::vector<std::size_t> window_indices(std::span<const double> grid, double lo, double hi);

}  // namespace haff::validation
