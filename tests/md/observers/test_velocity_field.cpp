// The velocity-field observables against states whose structure factors and pair correlations
// are known exactly (a lattice, plane waves in the velocities), against a brute-force pair sum,
// and against the uncorrelated gas, where S = S_par/T = S_perp/T = 1 in expectation.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "md/observers/structure_factor.hpp"
#include "md/observers/transverse_correlation.hpp"
#include "md/observers/velocity_correlation.hpp"
#include "md/observers/wave_shells.hpp"
#include "tests/md/observers/fake_state.hpp"

namespace haff::md {
namespace {

using testing::FakeState;

StructureOptions exact_only(double exact_k) {
  StructureOptions c;
  c.exact_k = exact_k;
  c.sparse_shells = 0;
  return c;
}

TEST(WaveShells, CubeHasTheLatticeShellsWithHalfTheirVectors) {
  const WaveShells w = make_wave_shells({10.0, 10.0, 10.0}, 1.0, exact_only(2.0));
  // |n|^2 = 1, 2, 3, 4 hold 6, 12, 8, 6 vectors; one of each +-k pair is kept.
  ASSERT_EQ(w.shells(), 4u);
  EXPECT_EQ(w.count, (std::vector<double>{3, 6, 4, 3}));
  for (std::size_t s = 0; s < 4; ++s)
    EXPECT_NEAR(w.k[s], 2.0 * std::numbers::pi / 10.0 * std::sqrt(static_cast<double>(s + 1)), 1e-12);
  EXPECT_EQ(w.exact_shells(), 4u);
  const WaveShells w2 = make_wave_shells({10.0, 10.0}, 1.0, exact_only(2.0));
  EXPECT_EQ(w2.count, (std::vector<double>{2, 2, 2}));  // |n|^2 = 1, 2, 4
}

TEST(WaveShells, SparseShellsClimbToKMaxAlongTheDiagonals) {
  StructureOptions c = exact_only(2.0);
  c.sparse_shells = 4;
  c.k_max = 1.0;
  const WaveShells w = make_wave_shells({20.0, 20.0, 20.0}, 1.0, c);
  ASSERT_EQ(w.shells(), 4u + 4u);
  EXPECT_EQ(w.exact_shells(), 4u);
  for (std::size_t s = 4; s < 8; ++s) {
    EXPECT_EQ(w.count[s], 13.0);
    EXPECT_GT(w.k[s], w.k[s - 1]);
  }
  // Each vector lies within half its direction's step (at most 0.27 here) of the target 2 pi.
  EXPECT_NEAR(w.k.back(), 2.0 * std::numbers::pi, 0.3);
}

// n^3 particles on a simple cubic lattice of spacing L / n.
FakeState<3> cubic_lattice(int n, double L) {
  FakeState<3> s(L);
  std::uint32_t id = 0;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      for (int c = 0; c < n; ++c) {
        const double h = L / n;
        s.add({(a + 0.25) * h, (b + 0.25) * h, (c + 0.25) * h}, {0, 0, 0}, id++);
      }
  return s;
}

TEST(StructureFactor, LatticeScattersOnlyAtItsReciprocalVectors) {
  FakeState<3> s = cubic_lattice(4, 8.0);
  for (auto& b : s.blocks) b.hot.v = {1.0, 0.0, 0.0};  // any T > 0
  s.blocks[0].hot.v = {-1.0, 0.5, 0.0};
  const WaveShells w = make_wave_shells({8.0, 8.0, 8.0}, 1.0, exact_only(4.0));
  std::vector<double> out(w.shells() * structure_values);
  structure_factors(s.view(), w, out.data());
  for (std::size_t sh = 0; sh < w.shells(); ++sh) {
    // Only |n|^2 = 16, i.e. n = (4, 0, 0) and its permutations, is a reciprocal lattice vector.
    const bool bragg = std::abs(w.k[sh] - 2.0 * std::numbers::pi / 8.0 * 4.0) < 1e-9;
    EXPECT_NEAR(out[sh * structure_values], bragg ? 64.0 : 0.0, 1e-9) << "shell " << sh;
  }
}

// Particles on a lattice with a velocity field u e_vel cos(k0 x), k0 = 2 pi / L: the current at
// k0 e_x is u N / 2 along e_vel, zero at every other shell-1 vector.
FakeState<3> plane_wave(int vel_axis) {
  FakeState<3> s = cubic_lattice(6, 12.0);
  for (auto& b : s.blocks) {
    b.hot.v = {0.0, 0.0, 0.0};
    b.hot.v[vel_axis] = 2.0 * std::cos(2.0 * std::numbers::pi / 12.0 * b.hot.x[0]);
  }
  return s;
}

TEST(StructureFactor, TransversePlaneWaveIsAllTransverse) {
  const WaveShells w = make_wave_shells({12.0, 12.0, 12.0}, 1.0, exact_only(1.0));
  ASSERT_EQ(w.shells(), 1u);
  std::vector<double> out(structure_values);
  structure_factors(plane_wave(1).view(), w, out.data());
  const double N = 216.0, u = 2.0;
  // |j_perp|^2 = (u N / 2)^2 in one of the shell's 3 vectors; T/m = <c^2>/d = (u^2 / 2) / 3.
  EXPECT_NEAR(out[1], 0.0, 1e-9);                                    // S_par
  EXPECT_NEAR(out[2], u * u * N * N / 4.0 / (2.0 * N * 3.0), 1e-9);  // S_perp
  EXPECT_NEAR(out[4], out[2] / (u * u / 6.0), 1e-9);
  EXPECT_NEAR(out[4], N / 4.0, 1e-9);
}

TEST(StructureFactor, LongitudinalPlaneWaveIsAllLongitudinal) {
  const WaveShells w = make_wave_shells({12.0, 12.0, 12.0}, 1.0, exact_only(1.0));
  std::vector<double> out(structure_values);
  structure_factors(plane_wave(0).view(), w, out.data());
  const double N = 216.0, u = 2.0;
  EXPECT_NEAR(out[1], u * u * N * N / 4.0 / (N * 3.0), 1e-9);
  EXPECT_NEAR(out[2], 0.0, 1e-9);
  EXPECT_NEAR(out[3], N / 2.0, 1e-9);
}

// N particles at uniform random positions with i.i.d. Gaussian velocities.
template <int D>
FakeState<D> uncorrelated_gas(std::size_t N, double L, std::uint64_t seed) {
  FakeState<D> s(L);
  std::mt19937_64 gen(seed);
  std::uniform_real_distribution<double> where(0.0, L);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (std::size_t i = 0; i < N; ++i) {
    Vec<D> x, v;
    for (int a = 0; a < D; ++a) {
      x[a] = where(gen);
      v[a] = normal(gen);
    }
    s.add(x, v, static_cast<std::uint32_t>(i));
  }
  return s;
}

template <int D>
void check_uncorrelated_gas_gives_one() {
  // Each of 80 configurations gives the vector-weighted mean of S, m S_par/T and m S_perp/T over
  // all exact shells (|k| <= 5 2 pi/L: 40 vectors in 2D, 257 in 3D); the mean over the
  // configurations must lie within 4 standard errors of 1 (a false alarm with probability 6e-5 per
  // quantity). Each vector's value is an exponential or chi-square variable of relative spread 1
  // or less, so the standard error is at most 1/sqrt(40 x 80) = 0.018; it is checked to be below
  // 0.03, so a test that only passes by being noisy fails. The 1/N corrections from
  // the fixed centre of mass and from T estimated on the same sample are below 1e-3 at N = 1000.
  const double L = 20.0;
  const WaveShells w = make_wave_shells(std::vector<double>(D, L), 1.0, exact_only(5.0));
  const int configurations = 80;
  for (std::size_t q : {std::size_t{0}, std::size_t{3}, std::size_t{4}}) {
    double sum = 0.0, sum2 = 0.0;
    for (int r = 0; r < configurations; ++r) {
      const FakeState<D> s = uncorrelated_gas<D>(1000, L, 977u * static_cast<std::uint64_t>(r) + q);
      std::vector<double> out(w.shells() * structure_values);
      structure_factors(s.view(), w, out.data());
      double mean = 0.0, vectors = 0.0;
      for (std::size_t sh = 0; sh < w.shells(); ++sh) {
        mean += w.count[sh] * out[sh * structure_values + q];
        vectors += w.count[sh];
      }
      mean /= vectors;
      sum += mean;
      sum2 += mean * mean;
    }
    const double m = sum / configurations;
    const double error = std::sqrt((sum2 / configurations - m * m) / (configurations - 1));
    EXPECT_LT(error, 0.03) << "value " << q;
    EXPECT_NEAR(m, 1.0, 4.0 * error) << "value " << q;
  }
}

TEST(StructureFactor, UncorrelatedGasGivesOneAtEveryShell3D) {
  check_uncorrelated_gas_gives_one<3>();
}
TEST(StructureFactor, UncorrelatedGasGivesOneAtEveryShell2D) {
  check_uncorrelated_gas_gives_one<2>();
}

TEST(StructureFactor, SparseShellsAgreeWithTheTabulatedRouteAtTheSameVector) {
  // The same wave vectors reached by the phase tables (exact shells) and by direct sines and
  // cosines (sparse shells): exact_k = 3 tabulates (2, 0, 0); a sparse shell of a run with
  // exact_k = 1.5 reaches it along the axes.
  const FakeState<3> s = uncorrelated_gas<3>(500, 10.0, 5u);
  const WaveShells tab = make_wave_shells({10.0, 10.0, 10.0}, 1.0, exact_only(3.0));
  StructureOptions c = exact_only(1.5);
  c.sparse_shells = 1;
  c.k_max = 2.0 / 10.0;  // 2 pi 2 / L
  const WaveShells sparse = make_wave_shells({10.0, 10.0, 10.0}, 1.0, c);
  const FourierSums a = fourier_sums(s.view(), tab, mean_velocity(s.view()));
  const FourierSums b = fourier_sums(s.view(), sparse, mean_velocity(s.view()));
  std::size_t compared = 0;
  for (std::size_t m = sparse.exact_vectors; m < sparse.vectors(); ++m)
    for (std::size_t p = 0; p < tab.vectors(); ++p) {
      bool same = true;
      for (int d = 0; d < 3; ++d) same = same && tab.n[3 * p + d] == sparse.n[3 * m + d];
      if (!same) continue;
      for (std::size_t v = 0; v < a.stride(); ++v) EXPECT_NEAR(a.at(p)[v], b.at(m)[v], 1e-9);
      ++compared;
    }
  EXPECT_GE(compared, 3u);
}

TEST(StructureFactorRecorder, SamplesOnItsGrid) {
  const WaveShells w = make_wave_shells({12.0, 12.0, 12.0}, 1.0, exact_only(1.0));
  StructureFactorRecorder<3> rec(Clock::tau, {0.0, 1.0}, w);
  rec.sample(plane_wave(1).view(), Clock::tau);
  EXPECT_EQ(rec.next_tau(), 1.0);
  EXPECT_NEAR(rec.at(0)[4], 54.0, 1e-9);
  EXPECT_TRUE(std::isnan(rec.records()[0].values[structure_values + 4]));
}

TEST(TransverseCorrelationRecorder, EqualTimeValueIsSPerpAndFollowsTheField) {
  const WaveShells w = make_wave_shells({12.0, 12.0, 12.0}, 1.0, exact_only(2.0));
  TransverseCorrelationRecorder<3> rec(Clock::tau, {0.0}, {0.0, 1.0}, w, 2);
  FakeState<3> s = plane_wave(1);
  rec.sample(s.view(), Clock::tau);
  // Later the wave has decayed to a third and reversed: F / F(w, w) = -1/3 on shell 1.
  for (auto& b : s.blocks) b.hot.v[1] *= -1.0 / 3.0;
  rec.sample(s.view(), Clock::tau);
  const auto r = rec.records();
  ASSERT_EQ(r.size(), 2u);
  ASSERT_EQ(r[0].values.size(), 4u);  // [w][lags][shells]
  std::vector<double> sf(w.shells() * structure_values);
  structure_factors(plane_wave(1).view(), w, sf.data());
  EXPECT_NEAR(r[0].values[0], sf[2], 1e-9);  // F_perp(k1; 0, 0) = S_perp(k1)
  EXPECT_NEAR(r[1].values[0], 1.0, 1e-12);
  EXPECT_NEAR(r[1].values[2], -1.0 / 3.0, 1e-12);
  EXPECT_NEAR(r[0].values[2], -sf[2] / 3.0, 1e-9);
}

// The pair sums of velocity_correlation by brute force over all ordered pairs, binned by the
// minimum-image offset of their mesh cells exactly as the mesh pass does.
template <int D>
std::vector<double> brute_force_pairs(const FakeState<D>& s, std::size_t M) {
  const View<D> view = s.view();
  const double L = s.box.edge[0], h = L / static_cast<double>(M);
  const DistanceBins bins = distance_bins(std::vector<double>(D, L), M);
  const Vec<D> V = mean_velocity(view);
  double c2 = 0.0;
  for (std::size_t i = 0; i < view.size(); ++i) c2 += norm2<D>(relative_velocity(view, i, V));
  const double thermal = c2 / (D * static_cast<double>(view.size()));
  std::vector<double> pairs(bins.count), par(bins.count), trace(bins.count), offsets(bins.count);
  auto cell = [&](double x) { return static_cast<long>(x / L * static_cast<double>(M)); };
  for (std::size_t i = 0; i < view.size(); ++i)
    for (std::size_t j = 0; j < view.size(); ++j) {
      if (i == j) continue;
      Vec<D> R;
      double r2 = 0.0;
      for (int a = 0; a < D; ++a) {
        long o = (cell(view.position(i)[a]) - cell(view.position(j)[a]) + static_cast<long>(M)) % static_cast<long>(M);
        if (2 * o > static_cast<long>(M)) o -= static_cast<long>(M);
        R[a] = static_cast<double>(o) * h;
        r2 += R[a] * R[a];
      }
      if (r2 == 0.0) continue;
      const auto b = static_cast<long>(std::floor(std::sqrt(r2) / bins.spacing + 0.5)) - 1;
      if (b < 0 || b >= static_cast<long>(bins.count)) continue;
      const Vec<D> ci = relative_velocity(view, i, V), cj = relative_velocity(view, j, V);
      double along_i = 0.0, along_j = 0.0;
      for (int a = 0; a < D; ++a) {
        along_i += ci[a] * R[a];
        along_j += cj[a] * R[a];
      }
      pairs[b] += 1.0;
      par[b] += along_i * along_j / r2;
      trace[b] += dot<D>(ci, cj);
    }
  std::vector<double> out;
  for (std::size_t b = 0; b < bins.count; ++b) {
    out.push_back(pairs[b]);
    out.push_back(par[b] / (pairs[b] * thermal));
    out.push_back((trace[b] - par[b]) / ((D - 1) * pairs[b] * thermal));
  }
  return out;
}

template <int D>
void check_mesh_pass_against_brute_force() {
  const std::size_t M = 8;
  FakeState<D> s = uncorrelated_gas<D>(150, 8.0, 11u);
  // A velocity field with long-range order, so the C are far from 0.
  for (auto& b : s.blocks) b.hot.v[1] += 1.5 * std::sin(2.0 * std::numbers::pi / 8.0 * b.hot.x[0]);
  VelocityCorrelationRecorder<D> rec(Clock::tau, {0.0}, std::vector<double>(D, 8.0), M);
  rec.sample(s.view(), Clock::tau);
  const auto expected = brute_force_pairs<D>(s, M);
  const DistanceBins bins = distance_bins(std::vector<double>(D, 8.0), M);
  ASSERT_EQ(bins.count, 4u);
  // g: the brute-force pair count over the ideal-gas count of the bin's mesh offsets.
  std::vector<double> offsets(bins.count, 0.0);
  const std::size_t cells = D == 2 ? M * M : M * M * M;
  for (std::size_t q = 0; q < cells; ++q) {
    double r2 = 0.0;
    for (std::size_t rest = q, a = 0; a < D; ++a, rest /= M) {
      const double i = static_cast<double>(rest % M), o = 2 * (rest % M) > M ? i - static_cast<double>(M) : i;
      r2 += o * o;  // mesh spacing 1
    }
    const auto b = static_cast<long>(std::floor(std::sqrt(r2) + 0.5)) - 1;
    if (r2 > 0.0 && b >= 0 && b < static_cast<long>(bins.count)) offsets[static_cast<std::size_t>(b)] += 1.0;
  }
  const double ideal = 150.0 * 149.0 / static_cast<double>(cells);
  for (std::size_t b = 0; b < bins.count; ++b) {
    EXPECT_NEAR(rec.at(0)[3 * b], expected[3 * b] / (offsets[b] * ideal), 1e-12) << "g, bin " << b;
    EXPECT_NEAR(rec.at(0)[3 * b + 1], expected[3 * b + 1], 1e-9) << "C_par, bin " << b;
    EXPECT_NEAR(rec.at(0)[3 * b + 2], expected[3 * b + 2], 1e-9) << "C_perp, bin " << b;
    EXPECT_GT(std::abs(expected[3 * b + 1]) + std::abs(expected[3 * b + 2]), 1e-3);
  }
}

TEST(VelocityCorrelationRecorder, MeshPassEqualsBruteForcePairSum3D) {
  check_mesh_pass_against_brute_force<3>();
}
TEST(VelocityCorrelationRecorder, MeshPassEqualsBruteForcePairSum2D) {
  check_mesh_pass_against_brute_force<2>();
}

TEST(VelocityCorrelationRecorder, UncorrelatedGasHasFlatPairCorrelationAndNoVelocityCorrelation) {
  // 20000 ideal-gas particles on a 16^3 mesh: bins 2-8 hold more than 1.7e6 ordered pairs, m > 170
  // partners per particle, so g has a Poisson error below 1e-3 and each C a standard error of
  // about 1/sqrt(N m) < 6e-4; the tolerances 0.005 are more than 5 of these errors.
  const FakeState<3> s = uncorrelated_gas<3>(20000, 30.0, 3u);
  VelocityCorrelationRecorder<3> rec(Clock::tau, {0.0}, {30.0, 30.0, 30.0}, 16);
  rec.sample(s.view(), Clock::tau);
  for (std::size_t b = 1; b < 8; ++b) {
    EXPECT_NEAR(rec.at(0)[3 * b], 1.0, 0.005) << "bin " << b;
    EXPECT_NEAR(rec.at(0)[3 * b + 1], 0.0, 0.005) << "bin " << b;
    EXPECT_NEAR(rec.at(0)[3 * b + 2], 0.0, 0.005) << "bin " << b;
  }
}

}  // namespace
}  // namespace haff::md
