// Statistical calibration of the check kinds on synthetic ensembles drawn around the theory with
// N-particle noise that is correlated along each curve (validation/synthetic.hpp). If an
// estimator's standard error is honest, z = (measured - predicted)/stderr follows Student's t with
// R - 1 degrees of freedom: the fraction of |z| beyond the 95% quantile is 5%. 300 repetitions
// (fixed salts 0..299) give that fraction to +-1.3% (binomial); the test accepts 1% to 11%, which a
// stderr wrong by 30% either way would leave (|z| > t_0.975 at a 1.3 or 0.77 times wider z has
// probability 16% or 1%). A second test injects a systematic error and requires that the check
// fails. Small systems keep each repetition in milliseconds.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <map>

#include <gsl/gsl_cdf.h>

#include "synthetic_scenario.hpp"

namespace haff::validation {
namespace {

const char* cooling = R"(
[system]
N = 1000
n = 0.02
seed = 5
[production]
r = 0.8
tau_max = 60.0
[sampling]
observables = ["time", "temperature", "velocity_moments"]
two_time = ["velocity_autocorrelation"]
tau_w = [10.0, 20.0, 30.0]
[sampling.tau]
spacing = "linear"
start = 0.0
points = 61
[sampling.lag]
spacing = "list"
values = [0.0, 0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.45, 0.5, 1.0, 2.0]
[ensemble]
realisations = 8
[validation]
title = "t"
rationale = "r"
requires = ["solver.edmd"]
[validation.tiers.quick]
ensemble.realisations = 8
[[validation.checks]]
kind = "haff_rate_tau"
tau_from = 10.0
[[validation.checks]]
kind = "haff_rate_t"
tau_from = 10.0
[[validation.checks]]
kind = "a2"
tau_from = 10.0
[[validation.checks]]
kind = "vacf_initial_rate"
lag_to = 0.5
[[validation.checks]]
kind = "vacf_identity"
lag_to = 0.5
tau_from = 10.0
)";

struct Tally {
  int beyond = 0, total = 0;
  double sum_z = 0;
};

TEST(Calibration, ZScoresOfTheCoolingChecksFollowStudentT) {
  const auto run = test::prepare(cooling);
  const double q = gsl_cdf_tdist_Qinv(0.025, 7.0);
  std::map<std::string, Tally> tally;
  for (std::uint64_t salt = 0; salt < 300; ++salt) {
    SyntheticOptions o;
    o.salt = salt;
    for (const auto& c : test::run_checks(run, o)) {
      ASSERT_TRUE(std::isfinite(c.z())) << c.name << ": " << c.note;
      auto& t = tally[c.name];
      t.beyond += std::abs(c.z()) > q;
      t.sum_z += c.z();
      ++t.total;
    }
  }
  ASSERT_EQ(tally.size(), 5u);
  for (const auto& [name, t] : tally) {
    const double frac = static_cast<double>(t.beyond) / t.total;
    std::cout << name << ": " << frac << " beyond the 95% quantile, mean z " << t.sum_z / t.total << '\n';
    EXPECT_GE(frac, 0.01) << name << ": the standard error is too large";
    EXPECT_LE(frac, 0.11) << name << ": the standard error is too small, or the estimator biased";
    // No bias: the mean z of 300 draws has a standard error of about 0.07.
    EXPECT_LT(std::abs(t.sum_z / t.total), 0.3) << name;
  }
}

TEST(Calibration, InjectedErrorsAreCaught) {
  const auto run = test::prepare(cooling);
  SyntheticOptions o;
  o.salt = 1000;
  for (const auto& c : test::run_checks(run, o, 0.01))
    EXPECT_EQ(c.status(), Status::pass) << c.name << " z = " << c.z();
  o.cooling_rate_bias = 0.05;  // 5% faster cooling: dozens of standard errors of the Haff rate
  o.vacf_rate_bias = 0.2;      // 20% faster decorrelation
  o.a2_bias = 0.02;
  for (const auto& c : test::run_checks(run, o, 0.01)) {
    if (c.name.find("haff_rate_tau") != std::string::npos || c.name.find("vacf_initial_rate") != std::string::npos ||
        c.name.find("/a2") != std::string::npos) {
      EXPECT_EQ(c.status(), Status::fail) << c.name << " z = " << c.z();
    }
  }
}

const char* elastic = R"(
[system]
N = 500
n = 0.19098593171027
seed = 9
[equilibration]
tau = 5.0
[production]
r = 1.0
tau_max = 20.0
[sampling]
observables = ["time", "temperature", "velocity_moments", "pressure"]
two_time = ["velocity_autocorrelation"]
tau_w = [5.0, 10.0, 15.0]
[sampling.tau]
spacing = "linear"
start = 0.0
points = 41
[sampling.lag]
spacing = "list"
values = [0.0, 0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.45, 0.5, 1.0]
[sampling.histogram]
tau = [5.0, 12.0, 19.0]
bins = 40
kinds = ["component"]
[ensemble]
realisations = 8
[validation]
title = "t"
rationale = "r"
requires = ["solver.edmd"]
[validation.tiers.quick]
ensemble.realisations = 8
[[validation.checks]]
kind = "collision_frequency"
[[validation.checks]]
kind = "pressure"
[[validation.checks]]
kind = "a2"
[[validation.checks]]
kind = "velocity_distribution"
[[validation.checks]]
kind = "vacf_initial_rate"
[[validation.checks]]
kind = "energy_conservation"
)";

// The equilibrium checks, including the chi-squared test of the histogram (whose z is
// (chi^2/dof - 1)/sqrt(2/dof): its two-sided 5% tail is about 5% for 30 dof and more).
TEST(Calibration, ZScoresOfTheEquilibriumChecks) {
  const auto run = test::prepare(elastic);
  std::map<std::string, Tally> tally;
  for (std::uint64_t salt = 0; salt < 300; ++salt) {
    SyntheticOptions o;
    o.salt = salt;
    for (const auto& c : test::run_checks(run, o)) {
      if (c.stderr_ == 0.0) {  // energy conservation: synthetic elastic T is exactly constant
        EXPECT_EQ(c.measured, 0.0) << c.name;
        EXPECT_EQ(c.status(), Status::pass) << c.name;
        continue;
      }
      const double q = c.distribution == Distribution::student_t ? gsl_cdf_tdist_Qinv(0.025, c.dof) : 1.959964;
      auto& t = tally[c.name];
      t.beyond += std::abs(c.z()) > q;
      t.sum_z += c.z();
      ++t.total;
    }
  }
  ASSERT_EQ(tally.size(), 5u);
  for (const auto& [name, t] : tally) {
    const double frac = static_cast<double>(t.beyond) / t.total;
    std::cout << name << ": " << frac << " beyond the 95% quantile, mean z " << t.sum_z / t.total << '\n';
    EXPECT_GE(frac, 0.01) << name;
    EXPECT_LE(frac, 0.11) << name;
    EXPECT_LT(std::abs(t.sum_z / t.total), 0.3) << name;
  }
}

}  // namespace
}  // namespace haff::validation
