#pragma once
// Statistics shared by the statistical tests: the mean with its standard error, and the
// Kolmogorov-Smirnov test of velocity components against a Gaussian.

#include <gsl/gsl_cdf.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "md/common/view.hpp"

namespace haff::md::testing {

struct Stats {
  double mean, se;
};

// Sample mean and its standard error sqrt(s^2 / n), s^2 the unbiased sample variance.
inline Stats mean_and_se(const std::vector<double>& x) {
  double m = 0;
  for (double v : x) m += v;
  m /= static_cast<double>(x.size());
  double s2 = 0;
  for (double v : x) s2 += (v - m) * (v - m);
  return {m, std::sqrt(s2 / static_cast<double>(x.size() - 1) / static_cast<double>(x.size()))};
}

// Kolmogorov-Smirnov p-value for statistic d over m samples [Stephens, J. R. Stat. Soc. B 32, 115
// (1970), finite-m correction].
inline double ks_p_value(double d, std::size_t m) {
  const double sm = std::sqrt(static_cast<double>(m));
  const double lambda = (sm + 0.12 + 0.11 / sm) * d;
  double q = 0;
  for (int k = 1; k <= 100; ++k) q += 2.0 * (k % 2 ? 1.0 : -1.0) * std::exp(-2.0 * k * k * lambda * lambda);
  return std::clamp(q, 0.0, 1.0);
}

// The p-value of all velocity components of a view against a centred Gaussian of variance T.
template <int D>
double ks_gaussian(const View<D>& v, double T) {
  std::vector<double> c;
  for (std::size_t i = 0; i < v.size(); ++i)
    for (int k = 0; k < D; ++k) c.push_back(v.velocity(i)[k]);
  std::sort(c.begin(), c.end());
  double d = 0;
  const double m = static_cast<double>(c.size());
  for (std::size_t k = 0; k < c.size(); ++k) {
    const double F = gsl_cdf_gaussian_P(c[k], std::sqrt(T));
    d = std::max({d, std::abs(F - static_cast<double>(k) / m), std::abs(F - static_cast<double>(k + 1) / m)});
  }
  return ks_p_value(d, c.size());
}

}  // namespace haff::md::testing
