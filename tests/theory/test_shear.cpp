#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>
#include <tuple>

#include "theory/shear.hpp"
#include "theory/statics.hpp"
#include "theory/transport.hpp"

namespace haff::theory {
namespace {

constexpr std::array models{ShearModel::grad, ShearModel::grad_nonlinear, ShearModel::bgk};
constexpr std::array densities{ShearDensityModel::enskog, ShearDensityModel::chi, ShearDensityModel::boltzmann};

double trace(const ShearState& s) {
  return s.P_xx + s.P_yy + (s.d == 3 ? s.P_zz : 0.0);
}

TEST(Shear, GradClosedFormAtHalfRestitution3D) {
  // Santos, Garzo & Dufty, PRE 69, 061303 (2004) closed forms evaluated by hand at d = 3,
  // r = 1/2: zeta* = (5/12)(3/4) = 5/16, beta = (3/2)(5/2)/4 = 15/16, so
  // P*_yy = 1 - zeta*/beta = 2/3, P*_xx = 5/3, eta* = (beta - zeta*)/beta^2 = 32/45,
  // a*^2 = 3 zeta* beta^2/(2(beta - zeta*)) = 675/1024, a* = 15 sqrt(3)/32.
  for (ShearModel m : {ShearModel::grad, ShearModel::bgk}) {
    const auto s = uniform_shear_state(3, 0.5, 0.0, m);
    EXPECT_NEAR(s.a_star, 15.0 * std::sqrt(3.0) / 32.0, 1e-14);
    EXPECT_NEAR(s.P_yy, 2.0 / 3.0, 1e-14);
    EXPECT_NEAR(s.P_zz, 2.0 / 3.0, 1e-14);
    EXPECT_NEAR(s.P_xx, 5.0 / 3.0, 1e-14);
    EXPECT_NEAR(s.eta_star, 32.0 / 45.0, 1e-14);
    EXPECT_NEAR(s.P_xy, -s.eta_star * s.a_star, 1e-14);
    EXPECT_NEAR(s.zeta_star, 5.0 / 16.0, 1e-15);
  }
}

TEST(Shear, GradClosedFormAtHalfRestitution2D) {
  // d = 2, r = 1/2: zeta* = (4/8)(3/4) = 3/8, beta = (3/2)(7 - 3/2)/8 = 33/32, so
  // P*_yy = 1 - 12/33 = 7/11, P*_xx = 15/11, eta* = (21/32)/(33/32)^2 = 224/363,
  // a*^2 = 2 (3/8)(33/32)^2 / (2 (21/32)) = 1089/1792.
  const auto s = uniform_shear_state(2, 0.5, 0.0, ShearModel::grad);
  EXPECT_NEAR(s.P_yy, 7.0 / 11.0, 1e-14);
  EXPECT_NEAR(s.P_xx, 15.0 / 11.0, 1e-14);
  EXPECT_NEAR(s.eta_star, 224.0 / 363.0, 1e-14);
  EXPECT_NEAR(s.a_star, std::sqrt(1089.0 / 1792.0), 1e-14);
  EXPECT_TRUE(std::isnan(s.P_zz));
}

TEST(Shear, ExactEnergyBalanceHoldsAtEveryLevel) {
  // a P_xy = -(d/2) n T zeta, i.e. a* P*_xy + (d/2) zeta* = 0, with the total P_xy and the
  // level's own zeta*: the trace of the moment equations, which no level may violate.
  for (int d : {2, 3})
    for (ShearModel m : models)
      for (ShearDensityModel dm : densities)
        for (double r : {0.3, 0.5, 0.7, 0.9, 0.99})
          for (double phi : {0.0, 0.0105, 0.1, 0.3}) {
            const auto s = uniform_shear_state(d, r, phi, m, dm);
            EXPECT_NEAR(s.a_star * s.P_xy + 0.5 * d * s.zeta_star, 0.0, 1e-13)
                << "d=" << d << " r=" << r << " phi=" << phi << " " << shear_model_name(m);
          }
}

TEST(Shear, TraceIsTheEquationOfState) {
  // Dilute: tr P* = d. Enskog: the kinetic trace is d and the collisional transfer adds
  // d 2^(d-2)(1+r) phi chi, so tr P*/d is the compressibility factor of statics.hpp.
  for (int d : {2, 3})
    for (ShearModel m : models)
      for (double r : {0.5, 0.7, 0.9}) {
        EXPECT_NEAR(trace(uniform_shear_state(d, r, 0.0, m)), d, 1e-13);
        EXPECT_NEAR(trace(uniform_shear_state(d, r, 0.2, m, ShearDensityModel::chi)), d, 1e-13);
        const double phi = 0.2;
        EXPECT_NEAR(trace(uniform_shear_state(d, r, phi, m)) / d, compressibility_factor(d, phi, r), 1e-13);
      }
}

TEST(Shear, ElasticLimitOfTheDiluteGas) {
  // r -> 1: no cooling, so a* -> 0, P* -> I and eta* -> 1 at the level's own normalisation,
  // eta_0 = the first-Sonine (Chapman-Cowling first approximation) elastic viscosity.
  for (int d : {2, 3})
    for (ShearModel m : models) {
      const auto s = uniform_shear_state(d, 1.0, 0.0, m);
      EXPECT_EQ(s.a_star, 0.0);
      EXPECT_NEAR(s.eta_star, 1.0, 1e-15);
      EXPECT_NEAR(s.P_xx, 1.0, 1e-15);
      EXPECT_NEAR(s.P_yy, 1.0, 1e-15);
      EXPECT_EQ(s.P_xy, 0.0);
      EXPECT_EQ(s.zeta_star, 0.0);
      // continuity: near r = 1, a*^2 ~ d zeta*/2 and eta* = 1 - O(1 - r)
      const auto near = uniform_shear_state(d, 1.0 - 1e-6, 0.0, m);
      EXPECT_NEAR(near.eta_star, 1.0, 1e-5);
      EXPECT_NEAR(near.a_star * near.a_star / (0.5 * d * near.zeta_star), 1.0, 1e-5);
    }
}

TEST(Shear, ElasticLimitIsTheEnskogViscosity) {
  // r = 1 at packing fraction phi: eta*(a* -> 0) is the Enskog first-approximation viscosity.
  // 3D [Chapman & Cowling 1970, sec. 16.41; the elastic limit of Lun, Savage, Jeffrey &
  // Chepurniy, J. Fluid Mech. 140, 223 (1984)]: (1/chi)(1 + 8 phi chi/5)^2 + 768 phi^2 chi/(25 pi).
  // 2D hard disks [Gass, J. Chem. Phys. 54, 1898 (1971)]: 1/chi + 2 phi + (1 + 8/pi) chi phi^2.
  for (double phi : {0.0105, 0.1, 0.3}) {
    const double chi3 = contact_value(3, phi);
    const auto s3 = uniform_shear_state(3, 1.0, phi, ShearModel::grad);
    EXPECT_NEAR(s3.eta_star,
                std::pow(1.0 + 1.6 * phi * chi3, 2) / chi3 + 768.0 * phi * phi * chi3 / (25.0 * std::numbers::pi),
                1e-13);
    const double chi2 = contact_value(2, phi);
    const auto s2 = uniform_shear_state(2, 1.0, phi, ShearModel::grad);
    EXPECT_NEAR(s2.eta_star, 1.0 / chi2 + 2.0 * phi + (1.0 + 8.0 / std::numbers::pi) * chi2 * phi * phi, 1e-13);
    EXPECT_NEAR(shear_viscosity_navier_stokes(3, 1.0, phi), s3.eta_star, 1e-13);
    // pressure: the elastic Enskog equation of state on the diagonal
    EXPECT_NEAR(s3.P_yy, 1.0 + 4.0 * phi * chi3, 1e-13);
  }
}

TEST(Shear, EnskogNavierStokesViscosityHasTheGarzoDuftyForm) {
  // Garzo & Dufty, PRE 59, 5895 (1999), at a2 = 0 and without the cooling shift zeta*/2 (the
  // steady state has none): eta* = eta_k [1 + 2^(d-1)(1+r) phi chi/(d+2)] + d gamma*/(d+2),
  // eta_k = [1 - 2^(d-2)(1+r)(1-3r) phi chi/(d+2)]/(chi nu_eta*), gamma* = 2^(2d+1)(1+r) phi^2 chi/(pi(d+2)).
  for (int d : {2, 3})
    for (double r : {0.5, 0.8})
      for (double phi : {0.05, 0.25}) {
        const double dd = d, chi = contact_value(d, phi);
        const double nu_eta = (1 + r) * (2 * dd + 3 - 3 * r) / (4 * dd);
        const double eta_k = (1 - std::pow(2.0, d - 2) * (1 + r) * (1 - 3 * r) * phi * chi / (dd + 2)) / (chi * nu_eta);
        const double gamma = std::pow(2.0, 2 * d + 1) * (1 + r) * phi * phi * chi / (std::numbers::pi * (dd + 2));
        const double expected =
            eta_k * (1 + std::pow(2.0, d - 1) * (1 + r) * phi * chi / (dd + 2)) + dd / (dd + 2) * gamma;
        EXPECT_NEAR(shear_viscosity_navier_stokes(d, r, phi), expected, 1e-13);
      }
}

// The steady moment equations written out here, independently of shear.cpp: with kinetic
// Pi* (traceless) and a*, R_ij = a*(delta_ix P_yj + delta_jx P_yi) - Lambda*_ij.
std::array<double, 4> residuals(const ShearState& s, double l1, double l2) {
  const int d = s.d;
  const double chi = s.chi, beta = s.integrals.beta, z = s.integrals.zeta_star, a = s.a_star;
  const double xx = s.Pk_xx - 1, yy = s.Pk_yy - 1, zz = d == 3 ? s.Pk_zz - 1 : 0.0, xy = s.Pk_xy;
  const double Q = xx * xx + yy * yy + zz * zz + 2 * xy * xy;
  const double pc_xy = s.P_xy - s.Pk_xy;
  const double iso = chi * (-z + l2 * Q) - 2.0 / d * a * pc_xy;
  const double L_xx = chi * (-beta * xx + l1 * (xx * xx + xy * xy)) + iso;
  const double L_yy = chi * (-beta * yy + l1 * (yy * yy + xy * xy)) + iso;
  const double L_zz = chi * (-beta * zz + l1 * zz * zz) + iso;
  const double L_xy = chi * (-beta * xy + l1 * xy * (xx + yy)) - s.enskog.kappa * a;
  return {2 * a * xy - L_xx, -L_yy, d == 3 ? -L_zz : 0.0, a * (1 + yy) - L_xy};
}

TEST(Shear, SolutionsSatisfyTheMomentEquations) {
  // Quadratic coefficients as printed by theory/derivations/shear_moments.py (3D: lambda1 =
  // -(1+r)(3-r)/56, lambda2 = (1+r)(3r+5)/672 -> at r = 0.7 -0.0698214286, 0.0179613095;
  // 2D: lambda2 = -3(1-r^2)/128 = -0.011953125 at r = 0.7).
  const std::map<int, std::pair<double, double>> quad{{3, {-0.0698214286, 0.0179613095}}, {2, {0.0, -0.011953125}}};
  for (int d : {2, 3})
    for (double phi : {0.0, 0.0105, 0.2}) {
      const auto lin = uniform_shear_state(d, 0.7, phi, ShearModel::grad);
      for (double R : residuals(lin, 0.0, 0.0)) EXPECT_NEAR(R, 0.0, 1e-14) << "grad d=" << d << " phi=" << phi;
      const auto non = uniform_shear_state(d, 0.7, phi, ShearModel::grad_nonlinear);
      EXPECT_GT(non.iterations, 0);
      for (double R : residuals(non, quad.at(d).first, quad.at(d).second))
        EXPECT_NEAR(R, 0.0, 2e-10) << "grad-nonlinear d=" << d << " phi=" << phi;  // lambdas to 1e-10
      // the kinetic collisional transfer: P^c*_xy = 2 transfer Pi*_xy/(d+2) - c2 a*
      EXPECT_NEAR(non.P_xy - non.Pk_xy,
                  2.0 * non.enskog.transfer / (d + 2.0) * non.Pk_xy - non.enskog.transfer_shear * non.a_star, 1e-15);
    }
}

TEST(Shear, QuadraticTermsSplitYyFromZz) {
  // Linear Grad and BGK give P_yy = P_zz; the quadratic collisional moment makes P_zz > P_yy
  // (the sign the simulations show; docs/theory.md sec. 15) and leaves the trace at d.
  for (double r : {0.5, 0.7, 0.9}) {
    EXPECT_EQ(uniform_shear_state(3, r, 0.0, ShearModel::grad).P_yy,
              uniform_shear_state(3, r, 0.0, ShearModel::grad).P_zz);
    const auto s = uniform_shear_state(3, r, 0.0, ShearModel::grad_nonlinear);
    EXPECT_GT(s.P_zz - s.P_yy, 0.0);
    EXPECT_NEAR(trace(s), 3.0, 1e-13);
  }
}

// BGK fourth moments by a dense solve of every degree-4 moment equation (all monomials at once,
// Eigen), independent of the triangular recursion in shear.cpp:
//   (nu' + 2 zeta) M_pqs + a p M_(p-1)(q+1)s = nu' M^Maxwell_pqs.
double bgk_a2_dense(int d, double nu, double zeta, double a) {
  std::map<std::tuple<int, int, int>, int> index;
  for (int p = 0; p <= 4; ++p)
    for (int q = 0; p + q <= 4; ++q) {
      const int s = 4 - p - q;
      if (d == 2 && s != 0) continue;
      index[{p, q, s}] = static_cast<int>(index.size());
    }
  const int n = static_cast<int>(index.size());
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(n);
  auto gauss = [](int k) { return k == 0 ? 1.0 : k == 2 ? 1.0 : k == 4 ? 3.0 : 0.0; };
  // second moments first (degree 2, drag zeta): P_yy = nu/(nu+zeta), P_xy = -a P_yy/(nu+zeta), ...
  const double Pyy = nu / (nu + zeta), Pxy = -a * Pyy / (nu + zeta), Pxx = (nu - 2 * a * Pxy) / (nu + zeta);
  for (const auto& [key, i] : index) {
    const auto [p, q, s] = key;
    A(i, i) = nu + 2 * zeta;
    if (p > 0) A(i, index.at({p - 1, q + 1, s})) += a * p;
    b[i] = nu * gauss(p) * gauss(q) * gauss(s);
  }
  const Eigen::VectorXd M = A.fullPivLu().solve(b);
  auto m = [&](int p, int q, int s) { return M[index.at({p, q, s})]; };
  double V4 = m(4, 0, 0) + m(0, 4, 0) + 2 * m(2, 2, 0);
  double V2 = Pxx + Pyy;
  if (d == 3) {
    V4 += m(0, 0, 4) + 2 * (m(2, 0, 2) + m(0, 2, 2));
    V2 += Pyy;
  }
  return d * V4 / ((d + 2.0) * V2 * V2) - 1.0;
}

TEST(Shear, BgkFourthCumulant) {
  for (int d : {2, 3})
    for (double r : {0.5, 0.7, 0.9}) {
      const auto s = uniform_shear_state(d, r, 0.0, ShearModel::bgk);
      const auto c = s.integrals;
      EXPECT_NEAR(c.bgk_rate, (1 + r) * ((d + 1) + (d - 1) * r) / (4.0 * d), 1e-15);
      EXPECT_NEAR(s.a2, bgk_a2_dense(d, c.bgk_rate, c.zeta_star, s.a_star), 1e-13) << "d=" << d << " r=" << r;
      EXPECT_GT(s.a2, 0.0);                                                 // shearing overpopulates the tails
      EXPECT_EQ(uniform_shear_state(d, r, 0.0, ShearModel::grad).a2, 0.0);  // Grad's f: a2 = 0 exactly
    }
  EXPECT_NEAR(uniform_shear_state(3, 1.0, 0.0, ShearModel::bgk).a2, 0.0, 1e-15);
}

TEST(Shear, ChiModelIsTheRescaledBoltzmannGas) {
  // Only the collision rate carries chi: the steady state depends on a/(chi nu_0), so against the
  // dilute nu_0 a* = chi a*_B, eta* = eta*_B/chi, and P* is the Boltzmann one.
  for (int d : {2, 3})
    for (ShearModel m : models) {
      const double phi = 0.0105;
      const auto b = uniform_shear_state(d, 0.7, phi, m, ShearDensityModel::boltzmann);
      const auto c = uniform_shear_state(d, 0.7, phi, m, ShearDensityModel::chi);
      const double chi = contact_value(d, phi);
      EXPECT_NEAR(c.a_star, chi * b.a_star, 1e-13);
      EXPECT_NEAR(c.eta_star, b.eta_star / chi, 1e-13);
      EXPECT_NEAR(c.P_yy, b.P_yy, 1e-13);
      EXPECT_NEAR(c.P_xy, b.P_xy, 1e-13);
      EXPECT_NEAR(b.chi, 1.0, 0.0);
    }
}

TEST(Shear, EnskogCorrectionsAtThePapersDensity) {
  // n = 0.02 (phi = 0.01047, chi = 1.0267) at r = 0.7: against the Boltzmann limit, chi and the
  // pair displacement raise a* by about 1 per cent and the normal stresses by the collisional
  // pressure 2(1+r) phi chi = 3.7 per cent, more than DSMC's statistical error, so a comparison
  // must use the density model that matches the simulation.
  const Gas gas{3, 0.02, 1.0, 1.0};
  const auto e = uniform_shear_state(gas, 0.7, ShearModel::grad);
  const auto b = uniform_shear_state(gas, 0.7, ShearModel::grad, ShearDensityModel::boltzmann);
  EXPECT_NEAR(e.phi, std::numbers::pi * 0.02 / 6.0, 1e-15);
  EXPECT_GT(e.a_star / b.a_star - 1.0, 0.005);
  EXPECT_LT(e.a_star / b.a_star - 1.0, 0.03);
  const double transfer = 2.0 * 1.7 * e.phi * e.chi;
  EXPECT_NEAR(e.P_yy - e.Pk_yy, transfer * (1.0 + 0.4 * (e.Pk_yy - 1.0)), 1e-15);
  EXPECT_NEAR(e.enskog.transfer, transfer, 1e-15);
}

TEST(Shear, SteadyTemperatureReproducesTheReducedShearRate) {
  const Gas gas{3, 0.02, 1.0, 1.0};
  for (ShearModel m : models) {
    const auto s = uniform_shear_state(gas, 0.7, m);
    const auto T = steady_shear_temperature(gas, s, 0.01);
    ASSERT_TRUE(T.has_value());
    EXPECT_NEAR(0.01 / reference_collision_frequency(gas, *T), s.a_star, 1e-14);
  }
  EXPECT_FALSE(steady_shear_temperature(gas, uniform_shear_state(gas, 1.0, ShearModel::grad), 0.01).has_value());
  EXPECT_THROW(steady_shear_temperature(gas, uniform_shear_state(gas, 0.7, ShearModel::grad), -1.0),
               std::invalid_argument);
}

TEST(Shear, ElasticViscousHeating) {
  // r = 1, Boltzmann limit: dT/dt = (2/(d n)) eta a^2 with eta_0 = 5/(16 sigma^2) sqrt(m T/pi)
  // (3D) and its second-Sonine correction 205/202 = 1 + 3/202; 2D eta_0 = sqrt(m T/pi)/(2 sigma)
  // and 51/50. Values by hand for n = 0.001, a = 0.1, T = 2, sigma = m = 1.
  const Gas g3{3, 0.001, 1.0, 1.0};
  const double eta3 = 5.0 / 16.0 * std::sqrt(2.0 / std::numbers::pi);
  const auto h3 = viscous_heating(g3, 1.0, 0.1, 2.0, ShearDensityModel::boltzmann);
  EXPECT_NEAR(h3.eta, eta3, 1e-15);
  EXPECT_NEAR(h3.dT_dt, 2.0 / (3 * 0.001) * eta3 * 0.01, 1e-12);
  EXPECT_NEAR(h3.dT_dt_second_sonine, h3.dT_dt * (1.0 + 3.0 / 202.0), 1e-12);
  EXPECT_EQ(h3.cooling, 0.0);
  const Gas g2{2, 0.001, 1.0, 1.0};
  const auto h2 = viscous_heating(g2, 1.0, 0.1, 2.0, ShearDensityModel::boltzmann);
  EXPECT_NEAR(h2.eta, 0.5 * std::sqrt(2.0 / std::numbers::pi), 1e-15);
  EXPECT_NEAR(h2.dT_dt_second_sonine / h2.dT_dt, 51.0 / 50.0, 1e-14);
  // inelastic: the cooling term is chi zeta_0 T
  const auto h = viscous_heating(g3, 0.8, 0.1, 2.0, ShearDensityModel::boltzmann);
  EXPECT_NEAR(h.cooling, 5.0 / 12.0 * 0.36 * reference_collision_frequency(g3, 2.0) * 2.0, 1e-14);
  EXPECT_NEAR(elastic_viscosity_second_sonine_factor(3), 1.0 + 3.0 / 202.0, 1e-15);
}

TEST(Shear, RejectsBadInput) {
  EXPECT_THROW(parse_shear_model("burnett"), std::invalid_argument);
  EXPECT_THROW(parse_shear_density_model("dense"), std::invalid_argument);
  EXPECT_THROW(uniform_shear_state(4, 0.7, 0.0, ShearModel::grad), std::invalid_argument);
  EXPECT_THROW(uniform_shear_state(3, 1.2, 0.0, ShearModel::grad), std::invalid_argument);
  EXPECT_THROW(uniform_shear_state(3, 0.7, -0.1, ShearModel::grad), std::invalid_argument);
  EXPECT_THROW(uniform_shear_state(3, 0.7, 0.8, ShearModel::grad), std::invalid_argument);  // above close packing
  EXPECT_EQ(parse_shear_model("grad-nonlinear"), ShearModel::grad_nonlinear);
  EXPECT_EQ(shear_model_name(ShearModel::bgk), "bgk");
}

}  // namespace
}  // namespace haff::theory
