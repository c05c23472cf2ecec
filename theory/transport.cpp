#include "theory/transport.hpp"

#include <cmath>
#include <numbers>

#include "theory/collision_frequency.hpp"
#include "theory/cooling.hpp"
#include "theory/preconditions.hpp"

namespace haff::theory {

DiluteTransport dilute_transport_with_a2(int d, double r, double a2) {
  require_dimension(d);
  require_restitution(r);
  const double dd = d;
  DiluteTransport t;
  t.a2 = a2;
  t.zeta_star = (dd + 2.0) / (4.0 * dd) * (1.0 - r * r) * (1.0 + 3.0 * a2 / 16.0);
  t.nu_eta_star = (1.0 + r) * (2.0 * dd + 3.0 - 3.0 * r) / (4.0 * dd) * (1.0 - a2 / 32.0);
  t.nu_kappa_star =
      (1.0 + r) / dd *
      ((dd - 1.0) / 2.0 + 3.0 * (dd + 8.0) * (1.0 - r) / 16.0 + (4.0 + 5.0 * dd - 3.0 * (4.0 - dd) * r) * a2 / 512.0);
  t.eta_star = 1.0 / (t.nu_eta_star - 0.5 * t.zeta_star);
  t.kappa_star = (dd - 1.0) / dd * (1.0 + 2.0 * a2) / (t.nu_kappa_star - 2.0 * t.zeta_star);
  t.mu_star = 2.0 * t.zeta_star * (t.kappa_star + (dd - 1.0) * a2 / (dd * t.zeta_star)) /
              (2.0 * t.nu_kappa_star - 3.0 * t.zeta_star);
  if (r == 1.0) t.mu_star = 0.0;  // 0/0 above only through a2 = 0 and zeta* = 0: no mu elastically
  return t;
}

DiluteTransport dilute_transport(int d, double r, SonineApproximation approximation) {
  return dilute_transport_with_a2(d, r, a2_coefficient(d, r, SonineState::homogeneous_cooling, approximation));
}

double elastic_shear_viscosity(const Gas& gas, double T) {
  validate(gas);
  require_positive("temperature T", T);
  const double d = gas.d;
  return (d + 2.0) * std::tgamma(0.5 * d) / (8.0 * std::pow(std::numbers::pi, 0.5 * (d - 1.0))) *
         std::sqrt(gas.mass * T) / std::pow(gas.sigma, d - 1.0);
}

double elastic_viscosity_second_sonine_factor(int d) {
  require_dimension(d);
  return d == 3 ? 205.0 / 202.0 : 51.0 / 50.0;
}

double elastic_thermal_conductivity(const Gas& gas, double T) {
  const double d = gas.d;
  return d * (d + 2.0) / (2.0 * (d - 1.0)) * elastic_shear_viscosity(gas, T) / gas.mass;
}

double reference_collision_frequency(const Gas& gas, double T) {
  return gas.n * T / elastic_shear_viscosity(gas, T);
}

double tagged_particle_sonine_factor(double a2, TaggedParticleClosure closure, SonineApproximation approximation) {
  if (closure == TaggedParticleClosure::none || approximation == SonineApproximation::maxwellian) return 1.0;
  if (closure == TaggedParticleClosure::standard) return 1.0 - a2 / 32.0;
  return cooling_sonine_factor(a2, approximation);  // both ~ <g^3>: nu_D = zeta/(1 - r)
}

double self_diffusion_rate(const Gas& gas, double r, double T, double a2, TaggedParticleClosure closure,
                           SonineApproximation approximation) {
  require_restitution(r);
  return (1.0 + r) / gas.d * collision_frequency_maxwellian(gas, T) *
         tagged_particle_sonine_factor(a2, closure, approximation);
}

double self_diffusion_elastic(const Gas& gas, double T) {
  return gas.d * T / (2.0 * gas.mass * collision_frequency_maxwellian(gas, T));
}

double self_diffusion_hcs(const Gas& gas, double r, double T, double a2, TaggedParticleClosure closure,
                          SonineApproximation approximation) {
  const double nu = self_diffusion_rate(gas, r, T, a2, closure, approximation);
  const SonineApproximation zeta_order =
      closure == TaggedParticleClosure::none ? SonineApproximation::maxwellian : approximation;
  const double zeta = cooling_rate(gas, r, T, a2, zeta_order);
  return T / gas.mass / (nu - 0.5 * zeta);
}

double self_diffusion_steady(const Gas& gas, double r, double T, double a2, TaggedParticleClosure closure,
                             SonineApproximation approximation) {
  return T / gas.mass / self_diffusion_rate(gas, r, T, a2, closure, approximation);
}

}  // namespace haff::theory
