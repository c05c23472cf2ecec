#include "validation/finite_size.hpp"

#include <cmath>
#include <stdexcept>

#include <gsl/gsl_cdf.h>

namespace haff::validation {

double velocity_degrees_of_freedom(int d, long long N) {
  if (N < 2) throw std::invalid_argument("the microcanonical gas needs N >= 2");
  return static_cast<double>(d) * static_cast<double>(N - 1);
}

double microcanonical_a2(int d, long long N) {
  const double n = velocity_degrees_of_freedom(d, N);
  return -2.0 / (n + 2.0);
}

double microcanonical_component_cdf(double x, int d, long long N) {
  if (N <= 0) return gsl_cdf_ugaussian_P(x);
  const double n = velocity_degrees_of_freedom(d, N);
  const double s = x * x / n;
  const double half = s >= 1.0 ? 0.5 : 0.5 * gsl_cdf_beta_P(s, 0.5, 0.5 * (n - 1.0));
  return x >= 0 ? 0.5 + half : 0.5 - half;
}

}  // namespace haff::validation
