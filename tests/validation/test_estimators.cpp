#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "validation/estimators.hpp"
#include "validation/finite_size.hpp"

namespace haff::validation {
namespace {

TEST(Estimators, MeanOverRealisationsSkipsMissingValues) {
  const std::vector<double> x{1.0, 2.0, NAN, 3.0};
  const auto e = mean_over_realisations(x);
  EXPECT_DOUBLE_EQ(e.value, 2.0);
  EXPECT_DOUBLE_EQ(e.stderr_, std::sqrt(1.0 / 3.0));
  EXPECT_EQ(e.samples, 3u);
  EXPECT_EQ(e.dof, 2.0);
  EXPECT_EQ(e.distribution, Distribution::student_t);
  EXPECT_TRUE(std::isnan(mean_over_realisations(std::vector<double>{1.0}).stderr_));
}

TEST(Estimators, LineFitIsExactOnALine) {
  const std::vector<double> x{0, 1, 2, 3, 4}, y{1, 3, 5, 7, 9}, w{1, 2, 1, 5, 1};
  const auto f = fit_line(x, y, w);
  EXPECT_NEAR(f.slope, 2.0, 1e-14);
  EXPECT_NEAR(f.intercept, 1.0, 1e-14);
  EXPECT_EQ(f.points, 5u);
}

TEST(Estimators, QuadraticThroughOriginIsExactOnAParabola) {
  std::vector<double> x, y, w;
  for (int i = 0; i <= 10; ++i) {
    x.push_back(0.05 * i);
    y.push_back(-0.7 * x.back() + 0.2 * x.back() * x.back());
    w.push_back(1.0 + i);
  }
  const auto b = fit_quadratic_through_origin(x, y, w);
  EXPECT_NEAR(b[0], -0.7, 1e-12);
  EXPECT_NEAR(b[1], 0.2, 1e-11);
}

// The jackknife of a mean is the usual standard error of the mean.
TEST(Estimators, JackknifeOfTheMeanIsTheStandardError) {
  const std::vector<double> x{1.0, 4.0, 2.0, 8.0, 5.0};
  const auto jk = jackknife(x.size(), [&](const std::vector<bool>& keep) {
    double s = 0;
    int n = 0;
    for (std::size_t i = 0; i < x.size(); ++i)
      if (keep[i]) {
        s += x[i];
        ++n;
      }
    return s / n;
  });
  const auto m = mean_over_realisations(x);
  EXPECT_NEAR(jk.value, m.value, 1e-14);
  EXPECT_NEAR(jk.stderr_, m.stderr_, 1e-13);
  EXPECT_EQ(jk.dof, 4.0);
}

// Blocking of an AR(1) series recovers the error of the mean of a correlated series:
// var(mean) = sigma^2/n (1 + rho)/(1 - rho) for large n. Fixed seed; 2^16 samples give the error
// to a few per cent, the tolerance is 15%.
TEST(Estimators, BlockingOfACorrelatedSeries) {
  std::mt19937_64 gen(3);
  std::normal_distribution<double> g(0.0, 1.0);
  const double rho = 0.9;
  const std::size_t n = 1 << 16;
  std::vector<double> x(n);
  x[0] = g(gen);
  for (std::size_t i = 1; i < n; ++i) x[i] = rho * x[i - 1] + std::sqrt(1 - rho * rho) * g(gen);
  const auto e = blocking_mean(x);
  const double expected = std::sqrt((1 + rho) / (1 - rho) / n);
  EXPECT_NEAR(e.stderr_, expected, 0.15 * expected);
}

TEST(Estimators, WindowIndicesIncludeTheEnds) {
  const std::vector<double> g{0.0, 0.1, 0.2, 0.30000000000000004, 0.4};
  EXPECT_EQ(window_indices(g, 0.1, 0.3), (std::vector<std::size_t>{1, 2, 3}));
}

// The exact finite-N velocity statistics, against sampling: N velocities with zero total
// momentum and fixed energy (Gaussian draws, centred, rescaled: uniform on the sphere in the
// zero-momentum subspace). 20000 snapshots of N = 5 in 3D give a2 to +-0.002 (stderr); the
// prediction is -2/(3 4 + 2) = -0.142857. Tolerance 4 standard errors.
TEST(FiniteSize, MicrocanonicalA2AndComponentDistribution) {
  const int d = 3;
  const long long N = 5;
  std::mt19937_64 gen(11);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> a2s;
  double inside = 0, total = 0;
  for (int s = 0; s < 20000; ++s) {
    std::vector<double> v(N * d);
    for (auto& x : v) x = g(gen);
    for (int k = 0; k < d; ++k) {
      double m = 0;
      for (long long i = 0; i < N; ++i) m += v[i * d + k];
      for (long long i = 0; i < N; ++i) v[i * d + k] -= m / N;
    }
    double s2 = 0;
    for (double x : v) s2 += x * x;
    const double T = s2 / (N * d);
    double c2 = 0, c4 = 0;
    for (long long i = 0; i < N; ++i) {
      double q = 0;
      for (int k = 0; k < d; ++k) {
        const double c = v[i * d + k] / std::sqrt(T);
        q += c * c;
        inside += std::abs(c) <= 1.0;
        total += 1;
      }
      c2 += q;
      c4 += q * q;
    }
    c2 /= N;
    c4 /= N;
    a2s.push_back(d / (d + 2.0) * c4 / (c2 * c2) - 1.0);
  }
  const auto e = mean_over_realisations(a2s);
  EXPECT_NEAR(e.value, microcanonical_a2(d, N), 4 * e.stderr_);
  const double p = microcanonical_component_cdf(1.0, d, N) - microcanonical_component_cdf(-1.0, d, N);
  const double frac = inside / total;
  // The components of a snapshot are correlated; 4 binomial errors of the snapshot count is generous.
  EXPECT_NEAR(frac, p, 4 * std::sqrt(p * (1 - p) / 20000.0));
  // Large N tends to the Gaussian.
  EXPECT_NEAR(microcanonical_component_cdf(1.0, 3, 1000000), 0.841344746, 1e-6);
}

}  // namespace
}  // namespace haff::validation
