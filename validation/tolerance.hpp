#pragma once
// The statistical part of every tolerance, chosen for the whole suite at once.
//
// A run of the harness evaluates M pass/fail checks with a statistical error. If each used a
// fixed k (say 3), the chance of at least one false alarm would grow with M (0.27% per check is
// 24% over 100 checks). Instead the suite fixes the family-wise false-alarm rate alpha_suite and
// gives every check the per-check rate alpha_suite / M; by Bonferroni's inequality the
// probability that any of the M checks fails while every prediction is exact is at most
// alpha_suite, whatever the correlations between checks. k is then the quantile of each check's
// null distribution at that rate:
//   normal       k = z_{1 - alpha/2M}                    (two-sided)
//   student_t    k = t_{dof, 1 - alpha/2M}               (two-sided; few realisations widen it)
//   chi_squared  k = (chi2_{dof, 1 - alpha/M}/dof - 1)/sqrt(2/dof)   (one-sided: too large a
//                chi^2 is the alarm; a chi^2/dof below 1 - k sqrt(2/dof) is rarer still)
// Checks measured exactly (stderr 0) and deviations take no share of alpha_suite.
// Quantiles: GSL (gsl_cdf_ugaussian_Qinv, gsl_cdf_tdist_Qinv, gsl_cdf_chisq_Qinv).

#include <cstddef>
#include <vector>

#include "validation/check.hpp"

namespace haff::validation {

// The family-wise false-alarm rate of a suite when nobody chooses another one.
inline constexpr double default_suite_false_alarm = 0.01;

// Does the check take a share of the suite's false-alarm rate? (evaluated, expects agreement,
// has a positive standard error)
bool is_statistical(const Check& c);

// k for one check at per-check false-alarm probability `alpha` (0 < alpha < 1).
double k_for(Distribution distribution, double dof, double alpha);

struct ToleranceAssignment {
  double suite_false_alarm = default_suite_false_alarm;
  std::size_t statistical_checks = 0;  // M
  double per_check_false_alarm = 0.0;  // alpha_suite / M (0 when M = 0)
};

// Sets k_sigma and false_alarm of every check (statistical ones from alpha_suite / M, the others
// k = 0), and returns M and the rates.
ToleranceAssignment assign_tolerances(std::vector<Check>& checks, double suite_false_alarm = default_suite_false_alarm);

}  // namespace haff::validation
