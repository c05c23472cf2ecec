// The suite-wide tolerance rule: k from the null distribution at alpha/M, and the family-wise
// false-alarm rate it implies, checked by simulation.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "validation/estimators.hpp"
#include "validation/tolerance.hpp"

namespace haff::validation {
namespace {

TEST(Tolerance, QuantilesOfTheNullDistributions) {
  EXPECT_NEAR(k_for(Distribution::normal, INFINITY, 0.05), 1.959964, 1e-6);
  EXPECT_NEAR(k_for(Distribution::student_t, 5, 0.05), 2.570582, 1e-6);  // t table, 5 dof
  EXPECT_NEAR(k_for(Distribution::student_t, INFINITY, 0.05), 1.959964, 1e-6);
  // chi^2 with 10 dof: 95% quantile 18.307 -> (1.8307 - 1)/sqrt(0.2).
  EXPECT_NEAR(k_for(Distribution::chi_squared, 10, 0.05), (1.83070 - 1.0) / std::sqrt(0.2), 1e-4);
  EXPECT_THROW(k_for(Distribution::student_t, 0.5, 0.05), std::invalid_argument);
  EXPECT_THROW(k_for(Distribution::normal, 1, 0.0), std::invalid_argument);
}

TEST(Tolerance, BonferroniSplitsTheSuiteRateOverStatisticalChecksOnly) {
  std::vector<Check> checks(5);
  for (auto& c : checks) {
    c.measured = 0;
    c.predicted = 0;
    c.stderr_ = 1;
  }
  checks[3].stderr_ = 0;               // exact: no share
  checks[4].expect_agreement = false;  // deviation: no share
  const auto a = assign_tolerances(checks, 0.01);
  EXPECT_EQ(a.statistical_checks, 3u);
  EXPECT_DOUBLE_EQ(a.per_check_false_alarm, 0.01 / 3);
  EXPECT_NEAR(checks[0].k_sigma, k_for(Distribution::normal, INFINITY, 0.01 / 3), 1e-12);
  EXPECT_EQ(checks[3].k_sigma, 0.0);
}

// The family-wise false-alarm rate of M checks, each a mean of R Gaussian realisations with the
// estimated standard error, when every prediction is exact. The Bonferroni bound says <= alpha;
// for independent checks it is 1 - (1 - alpha/M)^M, just below alpha. A normal k in place of
// Student's would give several times alpha at R = 6 (this test would fail). 4000 suites give the
// rate to +-0.0035 (binomial); the bounds are 4 such errors wide.
TEST(Tolerance, FamilyWiseFalseAlarmRateIsAsDesigned) {
  const std::size_t suites = 4000, M = 40, R = 6;
  const double alpha = 0.05;
  std::mt19937_64 gen(12345);
  std::normal_distribution<double> g(0.0, 1.0);
  std::size_t alarms = 0;
  for (std::size_t s = 0; s < suites; ++s) {
    std::vector<Check> checks(M);
    for (auto& c : checks) {
      std::vector<double> x(R);
      for (auto& v : x) v = 3.0 + 0.5 * g(gen);
      const auto e = mean_over_realisations(x);
      c.measured = e.value;
      c.stderr_ = e.stderr_;
      c.distribution = e.distribution;
      c.dof = e.dof;
      c.predicted = 3.0;
    }
    assign_tolerances(checks, alpha);
    bool any = false;
    for (const auto& c : checks) any = any || c.status() == Status::fail;
    alarms += any;
  }
  const double rate = static_cast<double>(alarms) / suites;
  const double expected = 1.0 - std::pow(1.0 - alpha / M, static_cast<double>(M));
  EXPECT_NEAR(rate, expected, 4 * std::sqrt(expected * (1 - expected) / suites)) << rate;
}

// And the power: a shift of 12 standard errors in one check of 40 is caught almost always.
TEST(Tolerance, ALargeShiftIsCaught) {
  std::mt19937_64 gen(7);
  std::normal_distribution<double> g(0.0, 1.0);
  std::size_t caught = 0;
  for (int s = 0; s < 200; ++s) {
    std::vector<Check> checks(40);
    for (std::size_t k = 0; k < checks.size(); ++k) {
      std::vector<double> x(16);
      for (auto& v : x) v = g(gen) + (k == 0 ? 3.0 : 0.0);  // 3 = 12 standard errors of a mean of 16
      const auto e = mean_over_realisations(x);
      checks[k].measured = e.value;
      checks[k].stderr_ = e.stderr_;
      checks[k].distribution = e.distribution;
      checks[k].dof = e.dof;
      checks[k].predicted = 0.0;
    }
    assign_tolerances(checks, 0.01);
    caught += checks[0].status() == Status::fail;
  }
  EXPECT_GE(caught, 190);
}

}  // namespace
}  // namespace haff::validation
