// The white-noise steady state against kinetic theory, and Poisson against global kicks.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "md/thermostats/defaults.hpp"
#include "tests/support/engine_test_support.hpp"
#include "tests/support/statistics.hpp"
#include "theory/closed_form/sonine.hpp"

namespace haff::md {
namespace {

using testing::mean_and_se;
using testing::Stats;

namespace defaults = thermostat_defaults;

// Time-averaged T and a2 = d/(d+2) <w^4>/<w^2>^2 - 1 (w: velocity in the centre-of-mass frame),
// sampled every tau = 1 from tau_start on.
class SteadyStateMoments final : public Observer<3> {
 public:
  explicit SteadyStateMoments(double tau_start) : next_(tau_start) {}
  double next_tau() const override { return next_; }
  void sample(const View<3>& v, Clock) override {
    const Vec<3> P = v.momentum();
    const double n = static_cast<double>(v.size());
    double s2 = 0, s4 = 0;
    for (std::size_t i = 0; i < v.size(); ++i) {
      double w2 = 0;
      for (int k = 0; k < 3; ++k) {
        const double c = v.velocity(i)[k] - P[k] / n;
        w2 += c * c;
      }
      s2 += w2;
      s4 += w2 * w2;
    }
    const double m2 = s2 / n, m4 = s4 / n;
    T_sum += m2 / 3.0;
    a2_sum += 3.0 / 5.0 * m4 / (m2 * m2) - 1.0;
    ++samples;
    next_ += 1.0;
  }
  double T_sum = 0, a2_sum = 0;
  int samples = 0;

 private:
  double next_;
};

struct SteadyState {
  Stats T, a2;
};

// R realisations at the paper's n = 0.02, r = 0.8, A = 0.001 and the default dt, started at the
// closed-form Ts, relaxed for tau = 20, averaged over tau in [20, 20 + tau_avg].
template <class Thermo>
SteadyState measure(std::size_t n_particles, int realisations, double tau_avg) {
  const double r = 0.8, A = 0.001, n = 0.02;
  const double Ts = defaults::steady_temperature(3, n, 1.0, 1.0, r, A, n_particles);
  WhiteNoiseParameters p;
  p.A = A;
  p.dt = defaults::dt(3, n, 1.0, 1.0, r, A, n_particles);
  std::vector<double> T, a2;
  for (int real = 0; real < realisations; ++real) {
    p.realisation = static_cast<std::uint32_t>(real);
    Engine<3, ConstantRestitution, Thermo> e(
        make_initial_state<3>(n_particles, n, Placement::random, Ts, 29, static_cast<std::uint64_t>(real)),
        ConstantRestitution(r), Thermo(p));
    e.start_thermostat();
    SteadyStateMoments obs(20.0);
    e.add_observer(obs);
    e.run(StopCondition::at_tau(20.0 + tau_avg));
    T.push_back(obs.T_sum / obs.samples / Ts);
    a2.push_back(obs.a2_sum / obs.samples);
  }
  return {mean_and_se(T), mean_and_se(a2)};
}

// Steady temperature: heating (A/12)(1 - 1/N) balances the Enskog cooling with the first Sonine
// correction (md/thermostats/defaults.hpp gives the closed form and its sources). Tolerance: 3
// standard errors over realisations plus 1% model error (beyond-first-Sonine terms, a2^2 and a3,
// change Ts by well under 0.5% at r = 0.8; velocity correlations at phi = 0.01 and the finite kick
// interval dt = 0.1 mean free times by less than the pilot study's 0.2% resolution).
// a2 near van Noije & Ernst's white-noise value (Granular Matter 1, 57 (1998)): tolerance 3
// standard errors plus 25% of |a2| for the truncation of the Sonine expansion, a3 being of the
// same order as a2 [Brilliantov & Poeschel, EPL 74, 424 (2006)]; the dt study (paper/dt_study.md)
// finds a2 = -0.0094(3) for dt <= 0.1 mean free times against -0.0087 at first Sonine order.
// A Gaussian (a2 = 0) fails the check. Eight realisations: fewer give unreliable error bars.
TEST(WhiteNoiseSteadyState, TemperatureAndKurtosisMatchKineticTheory) {
  const SteadyState s = measure<WhiteNoise<3>>(1500, 8, 100.0);
  const double a2_theory = theory::closed_form::a2_linear(3, 0.8, true);
  std::printf("T/Ts = %.5f +- %.5f; a2 = %.5f +- %.5f (van Noije-Ernst %.5f)\n", s.T.mean, s.T.se, s.a2.mean, s.a2.se,
              a2_theory);
  EXPECT_NEAR(s.T.mean, 1.0, 3.0 * s.T.se + 0.01);
  EXPECT_NEAR(s.a2.mean, a2_theory, 3.0 * s.a2.se + 0.25 * std::abs(a2_theory));
  EXPECT_LT(3.0 * s.a2.se + 0.25 * std::abs(a2_theory), std::abs(a2_theory)) << "the check must exclude a2 = 0";
}

// Independent Poisson kicks of rate 1/dt inject the same energy per unit time and must give the
// same steady state as global kicks every dt: T and a2 agree within 3 combined standard errors.
TEST(WhiteNoiseSteadyState, PoissonAndGlobalKicksAgree) {
  const SteadyState g = measure<WhiteNoise<3>>(1000, 4, 60.0);
  const SteadyState p = measure<WhiteNoisePoisson<3>>(1000, 4, 60.0);
  std::printf("global: T/Ts = %.5f +- %.5f, a2 = %.5f +- %.5f; Poisson: T/Ts = %.5f +- %.5f, a2 = %.5f +- %.5f\n",
              g.T.mean, g.T.se, g.a2.mean, g.a2.se, p.T.mean, p.T.se, p.a2.mean, p.a2.se);
  EXPECT_NEAR(g.T.mean, p.T.mean, 3.0 * std::hypot(g.T.se, p.T.se));
  EXPECT_NEAR(g.a2.mean, p.a2.mean, 3.0 * std::hypot(g.a2.se, p.a2.se));
}

}  // namespace
}  // namespace haff::md
