// Viscoelastic spheres in DSMC (the rule of md/rules/viscoelastic.hpp: the restitution of each
// collision from its sampled normal impact speed) against the moment equations of
// theory/viscoelastic.hpp: the cooling exponent d ln T / d ln t of free cooling and the temperature
// reached. Fixed seeds.
#include <gsl/gsl_fit.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "md/dsmc/instances.hpp"
#include "md/init/velocities.hpp"
#include "md/rules/viscoelastic.hpp"
#include "md/stats/running.hpp"
#include "theory/statics.hpp"
#include "theory/viscoelastic.hpp"

namespace haff::md::dsmc {
namespace {

namespace th = haff::theory;
using stats::RunningStats;

// Least-squares slope of y against x (GSL).
double slope(const std::vector<double>& x, const std::vector<double>& y) {
  double c0 = 0.0, c1 = 0.0, cov00 = 0.0, cov01 = 0.0, cov11 = 0.0, sumsq = 0.0;
  gsl_fit_linear(x.data(), 1, y.data(), 1, x.size(), &c0, &c1, &cov00, &cov01, &cov11, &sumsq);
  return c1;
}

// Free cooling from a Maxwellian at T0 = 1 with b = 0.1 (r = 0.90 at the mean impact speed, rising
// as the gas cools), 4 realisations of N = 20000 to tau = 150. Per realisation: the slope of ln T
// against ln t over tau = 60..150 (10 points); predicted: the same fit to the moment equations'
// T(t) at the realisations' mean times, from T0 and a2 = 0. DSMC solves the Boltzmann equation,
// so the theory's only approximation is its first Sonine order, linear in a2 (|a2| < 0.02 here).
// Tolerance: 3 standard errors plus 1% of the exponent, the estimate of that truncation the
// validation scenario viscoelastic_cooling states (its EDMD run agrees to 0.1%). The exponent is
// far from Haff's -2 of a constant restitution, and from the asymptotic -5/3 it approaches slowly;
// it depends only weakly on b (a 20% larger b shifts it by 0.7%), so the temperature itself is
// checked too: per realisation T/T_theory at its own end time t (tau = 150). T ~ (b t)^(-5/3) late,
// so b enters at full strength (20% in b is 26% in T). A relative error eps of the theory's cooling
// rate changes T by about (5/3) eps at late times; the truncation's eps is of order 3|a2|/16 < 0.4%
// here, so the tolerance is 3 standard errors plus 1% of T.
template <int D>
void check_cooling_exponent(double b) {
  const std::vector<double> taus{60, 70, 80, 90, 100, 110, 120, 130, 140, 150};
  RunningStats exponent, T_over_theory;
  th::ViscoelasticModel model;
  model.gas = th::Gas{D, 0.02, 1.0, 1.0};
  model.b = b;
  std::vector<double> mean_t(taus.size(), 0.0);
  const int realisations = 4;
  for (int k = 0; k < realisations; ++k) {
    Parameters p;
    p.number_density = 0.02;
    p.chi = th::contact_value(th::Gas{D, p.number_density, 1.0, 1.0});
    p.seed = 41;
    p.realisation = static_cast<std::uint64_t>(k);
    Simulation<D, HardSphereKernel<D>, NoThermostat<D>, ViscoelasticRestitution> sim(
        draw_velocities<D>(20000, VelocityDistribution::gaussian, 1.0, 1.0, 41, static_cast<std::uint64_t>(k)), p, {},
        ViscoelasticRestitution(b));
    const double T0 = sim.view().temperature();
    std::vector<double> lt, lT;
    for (std::size_t i = 0; i < taus.size(); ++i) {
      sim.run(StopCondition::at_tau(taus[i]));
      lt.push_back(std::log(sim.time()));
      lT.push_back(std::log(sim.view().temperature() / T0));
      mean_t[i] += sim.time() / realisations;
    }
    exponent.add(slope(lt, lT));
    const std::vector<double> end{0.0, sim.time()};
    T_over_theory.add(sim.view().temperature() / th::integrate_viscoelastic(model, T0, 0.0, end).T.back());
  }
  std::vector<double> times{0.0};
  times.insert(times.end(), mean_t.begin(), mean_t.end());
  const auto h = th::integrate_viscoelastic(model, 1.0, 0.0, times);
  std::vector<double> lt, lT;
  for (std::size_t k = 1; k < h.t.size(); ++k) lt.push_back(std::log(h.t[k])), lT.push_back(std::log(h.T[k]));
  const double predicted = slope(lt, lT);
  std::printf("d = %d, b = %g: d ln T/d ln t = %.4f +- %.4f (theory %.4f); T/T_theory at tau = 150: %.4f +- %.4f\n", D,
              b, exponent.mean(), exponent.error(), predicted, T_over_theory.mean(), T_over_theory.error());
  EXPECT_NEAR(exponent.mean(), predicted, 3 * exponent.error() + 0.01 * std::abs(predicted));
  EXPECT_NEAR(T_over_theory.mean(), 1.0, 3 * T_over_theory.error() + 0.01);
}

TEST(DsmcViscoelastic, CoolingExponentAndTemperature3D) {
  check_cooling_exponent<3>(0.1);
}
TEST(DsmcViscoelastic, CoolingExponentAndTemperature2D) {
  check_cooling_exponent<2>(0.1);
}

}  // namespace
}  // namespace haff::md::dsmc
