#include "validation/tolerance.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <gsl/gsl_cdf.h>

namespace haff::validation {

bool is_statistical(const Check& c) {
  return !c.skipped && c.expect_agreement && c.stderr_ > 0.0;
}

double k_for(Distribution distribution, double dof, double alpha) {
  if (!(alpha > 0.0 && alpha < 1.0)) throw std::invalid_argument("false-alarm probability must be in (0, 1)");
  switch (distribution) {
    case Distribution::normal:
      return gsl_cdf_ugaussian_Qinv(alpha / 2.0);
    case Distribution::student_t:
      if (!(dof >= 1.0)) throw std::invalid_argument("a Student t check needs dof >= 1, got " + std::to_string(dof));
      if (std::isinf(dof)) return gsl_cdf_ugaussian_Qinv(alpha / 2.0);
      return gsl_cdf_tdist_Qinv(alpha / 2.0, dof);
    case Distribution::chi_squared: {
      if (!(dof >= 1.0 && std::isfinite(dof)))
        throw std::invalid_argument("a chi-squared check needs a finite dof >= 1, got " + std::to_string(dof));
      const double q = gsl_cdf_chisq_Qinv(alpha, dof);
      return (q / dof - 1.0) / std::sqrt(2.0 / dof);
    }
  }
  throw std::logic_error("unknown distribution");
}

ToleranceAssignment assign_tolerances(std::vector<Check>& checks, double suite_false_alarm) {
  if (!(suite_false_alarm > 0.0 && suite_false_alarm < 1.0))
    throw std::invalid_argument("the suite's false-alarm rate must be in (0, 1), got " +
                                std::to_string(suite_false_alarm));
  ToleranceAssignment a;
  a.suite_false_alarm = suite_false_alarm;
  for (const auto& c : checks) a.statistical_checks += is_statistical(c) ? 1 : 0;
  a.per_check_false_alarm = a.statistical_checks ? suite_false_alarm / static_cast<double>(a.statistical_checks) : 0.0;
  for (auto& c : checks) {
    if (is_statistical(c)) {
      c.false_alarm = a.per_check_false_alarm;
      c.k_sigma = k_for(c.distribution, c.dof, a.per_check_false_alarm);
    } else {
      c.false_alarm = 0.0;
      c.k_sigma = 0.0;
    }
  }
  return a;
}

}  // namespace haff::validation
