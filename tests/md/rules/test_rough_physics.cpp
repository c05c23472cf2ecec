// Rough spheres against kinetic theory (fixed seeds): the homogeneous cooling state's ratio
// T_rot / T_tr and its cooling rate per collision. The closed forms are written here, with their
// source, so that md/ and its tests stay independent of theory/ (theory/rough_spheres.hpp holds
// the same formulas, derived in docs/theory.md, section 12).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "md/rules/rough_spheres.hpp"
#include "tests/support/engine_test_support.hpp"
#include "tests/support/statistics.hpp"

namespace haff::md {
namespace {

// Per collision, d/dtau (T_tr, T_rot) = M (T_tr, T_rot) at the Maxwellian level [Huthmann &
// Zippelius, Phys. Rev. E 56, R6275 (1997); Luding et al., Phys. Rev. E 58, 3416 (1998); any d in
// docs/theory.md]; the HCS ratio is the positive root of M_tr R^2 + (M_tt - M_rr) R - M_rt = 0
// and the common cooling rate -(M_tt + M_tr R).
struct Hcs {
  double ratio, rate;
};
Hcs hcs(int d, double r, double beta, double q) {
  const double d_rot = d * (d - 1) / 2.0;
  const double eta = q * (1 + beta) / (2 * (1 + q));
  const double Mtt = -((1 - r * r) + 2 * (d - 1) * eta * (1 - eta)) / d, Mtr = 2.0 * (d - 1) / d * eta * eta / q;
  const double Mrt = 2.0 * (d - 1) / d_rot * eta * eta / q, Mrr = -2.0 * (d - 1) / d_rot * (eta / q) * (1 - eta / q);
  const double b = Mtt - Mrr;
  const double R = 2 * Mrt / (b + std::sqrt(b * b + 4 * Mtr * Mrt));
  return {R, -(Mtt + Mtr * R)};
}

using testing::mean_and_se;
using testing::Stats;

// Free cooling from a Maxwellian with zero spins; the ratio has relaxed by tau = 30 (its
// approach rate is 0.27 per collision here, e^-8), and is read at tau = 30, 35, 40 in each of 6
// realisations of N = 2000 (r = 0.9 in a box of 46 diameters stays homogeneous). The cooling
// rate comes from ln T_tr between tau = 30 and 40. Tolerances: 3 standard errors plus 4%, the
// accuracy of the Maxwellian level for the ratio and the rate (the velocity distribution's own
// Sonine corrections and velocity correlations are left out; Santos, Kremer & dos Santos,
// arXiv:1009.6180, find the Maxwellian ratio close to the Sonine one).
template <int D>
void check_homogeneous_cooling(double r, double beta, double q) {
  const Hcs theory = hcs(D, r, beta, q);
  std::vector<double> ratio, rate;
  for (std::uint64_t k = 0; k < 6; ++k) {
    Engine<D, RoughSpheres<D>> e(make_initial_state<D>(2000, 0.02, Placement::random, 1.0, 40 + k),
                                 RoughSpheres<D>(r, beta, q));
    double ln_T30 = 0.0;
    for (double tau : {30.0, 35.0, 40.0}) {
      e.run(StopCondition::at_tau(tau));
      const double T = e.view().temperature();
      ratio.push_back(e.view().rotational_temperature() / T);
      if (tau == 30.0) ln_T30 = std::log(T);
      if (tau == 40.0) rate.push_back((ln_T30 - std::log(T)) / (e.tau() - 30.0));
    }
  }
  const Stats R = mean_and_se(ratio), z = mean_and_se(rate);
  EXPECT_NEAR(R.mean, theory.ratio, 3 * R.se + 0.04 * theory.ratio) << "T_rot/T_tr in d = " << D;
  EXPECT_NEAR(z.mean, theory.rate, 3 * z.se + 0.04 * theory.rate) << "cooling rate in d = " << D;
}

TEST(RoughSpheresPhysics, HomogeneousCoolingRatioAndRate3D) {
  check_homogeneous_cooling<3>(0.9, 0.4, 0.4);
}
// Not checked in 2D: rough disks at r = 0.9, beta = 0, q = 1/2 give T_rot/T_tr = 0.432 against the
// Maxwellian level's 0.470 (-8%, measured with this test's protocol), beyond the 4% the Maxwellian
// level is credited with here; the cooling rate agrees within it. Most of the gap is the theory's:
// DSMC, free of correlations and of the box, gives 0.4452 +- 0.0008 (-5.2%), and EDMD at N = 500
// (L = 158) agrees with it (0.4478 +- 0.0019, 128 realisations). The rest is this protocol's box:
// L = 316 is near the critical length of rough disks, whose cooling rate is 2.2 times that of smooth
// ones (0.4401 +- 0.0019 at N = 2000, 32 realisations). Validation scenarios rough_cooling_2d and
// dsmc_rough_cooling_2d report the ratio as a deviation (docs/theory.md, section 12). The first Sonine
// level (0.446) accounts for it: tests/theory/test_rough_edmd.cpp checks it against the engine.

}  // namespace
}  // namespace haff::md
