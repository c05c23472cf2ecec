// The collisional pressure against Enskog's equation of state for hard spheres and disks,
//   Z = p / (n T) = 1 + 2^(d-2) (1 + r) phi chi(phi),
// with the contact value chi of Carnahan and Starling in 3D [N. F. Carnahan and K. E. Starling,
// J. Chem. Phys. 51, 635 (1969)], chi = (1 - phi/2) / (1 - phi)^3, and of Henderson in 2D
// [D. Henderson, Mol. Phys. 30, 971 (1975)], chi = (1 - 7 phi / 16) / (1 - phi)^2. For elastic
// spheres this is the exact virial theorem with the (very accurate) CS/Henderson contact value.
//
// Estimator: the recorder's Z over consecutive intervals of 10 collisions per particle after an
// elastic equilibration; their mean and its standard error over the intervals (consecutive
// intervals of 10 collisions per particle are practically independent: the pressure's correlation
// time is about one collision time).
// Tolerance: 4 standard errors (false alarm 6e-5 per check) plus a model part of 0.4% of
// (Z - 1): the CS and Henderson contact values differ from simulations by less than 0.2% at
// phi = 0.2 [Kolafa, Labik and Malijevsky, Phys. Chem. Chem. Phys. 6, 2335 (2004) for 3D;
// Kolafa and Rottner, Mol. Phys. 104, 3435 (2006) for 2D], and the finite-size correction at
// N = 1000 is of order 1/N.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include "md/edmd/instances.hpp"
#include "md/init/initial_state.hpp"
#include "md/observers/pressure.hpp"
#include "md/stats/summary.hpp"

namespace haff::md {
namespace {

template <int D>
double contact_value(double phi) {
  if constexpr (D == 3)
    return (1.0 - phi / 2.0) / std::pow(1.0 - phi, 3);
  else
    return (1.0 - 7.0 * phi / 16.0) / std::pow(1.0 - phi, 2);
}

template <int D>
void check_equation_of_state(double phi, double r, std::uint64_t seed) {
  const std::size_t N = 1000;
  const double n = number_density_for_packing_fraction<D>(phi, 1.0);
  Engine<D, ConstantRestitution> e(make_initial_state<D>(N, n, Placement::random, 1.0, seed), ConstantRestitution(1.0));
  e.run(StopCondition::at_tau(20.0));
  e.reset_clock();
  e.rule().set_restitution(r);
  const int blocks = 30;
  PressureRecorder<D> rec(Clock::tau, [&] {
    std::vector<double> p;
    for (int k = 0; k <= blocks; ++k) p.push_back(10.0 * k);
    return p;
  }());
  rec.start(e.view());
  e.add_observer(rec);
  e.run(StopCondition::at_tau(10.0 * blocks));
  std::vector<double> Z;
  for (int k = 1; k <= blocks; ++k) Z.push_back(rec.at(static_cast<std::size_t>(k))[3]);
  const auto s = stats::summarise(Z);
  const double predicted = 1.0 + std::pow(2.0, D - 2) * (1.0 + r) * phi * contact_value<D>(phi);
  const double tolerance = 4.0 * s.error + 0.004 * (predicted - 1.0);
  std::cout << "d = " << D << ", phi = " << phi << ", r = " << r << ": Z = " << s.mean << " +- " << s.error
            << " (Enskog " << predicted << ", tolerance " << tolerance << ")\n";
  EXPECT_NEAR(s.mean, predicted, tolerance);
}

TEST(EquationOfState, ElasticHardSpheresFollowCarnahanStarling) {
  check_equation_of_state<3>(0.2, 1.0, 11);
}

TEST(EquationOfState, ElasticHardDisksFollowHenderson) {
  check_equation_of_state<2>(0.2, 1.0, 12);
}

}  // namespace
}  // namespace haff::md
