#include "theory/mixture.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <stdexcept>
#include <string>

#include <fmt/format.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_multiroots.h>
#include <gsl/gsl_roots.h>
#include <gsl/gsl_vector.h>
#include <Eigen/Dense>

#include "theory/closed_form/mixture_statics.hpp"
#include "theory/mixture_sonine_rates.hpp"
#include "theory/preconditions.hpp"
#include "theory/statics.hpp"

namespace haff::theory {

namespace {

std::vector<double> fractions_of(const Mixture& m) {
  std::vector<double> x;
  for (const auto& s : m.species) x.push_back(s.fraction);
  return x;
}

std::vector<double> sigmas_of(const Mixture& m) {
  std::vector<double> sigma;
  for (const auto& s : m.species) sigma.push_back(s.sigma);
  return sigma;
}

// S_d = 2 pi^(d/2) / Gamma(d/2): 2 pi (d = 2), 4 pi (d = 3).
double sphere_surface(int d) {
  return d == 3 ? 4.0 * std::numbers::pi : 2.0 * std::numbers::pi;
}

// c_ij = S_d n_j chi_ij sigma_ij^(d-1): the rate of <psi>_i per unit time from collisions with j
// is c_ij K_ij[psi] (mixture_sonine_rates.hpp).
std::vector<double> pair_prefactors(const Mixture& m) {
  const std::size_t s = m.size();
  const auto chi = contact_values(m);
  std::vector<double> c(s * s);
  for (std::size_t i = 0; i < s; ++i)
    for (std::size_t j = 0; j < s; ++j) {
      const double sigma_ij = 0.5 * (m.species[i].sigma + m.species[j].sigma);
      c[i * s + j] = sphere_surface(m.d) * m.n * m.species[j].fraction * chi[i * s + j] * std::pow(sigma_ij, m.d - 1);
    }
  return c;
}

void require_temperatures(const Mixture& m, std::span<const double> T, std::span<const double> a) {
  if (T.size() != m.size())
    throw std::invalid_argument(
        fmt::format("{} partial temperatures given for a mixture of {} species", T.size(), m.size()));
  for (double t : T) require_positive("partial temperature T_i", t);
  if (!a.empty() && a.size() != m.size())
    throw std::invalid_argument(
        fmt::format("{} Sonine coefficients given for a mixture of {} species", a.size(), m.size()));
}

// beta_ij = mu_ji (1 + r_ij): the fraction of the normal relative velocity that i loses.
double beta(const Mixture& m, std::size_t i, std::size_t j) {
  const double mi = m.species[i].mass, mj = m.species[j].mass;
  return mj / (mi + mj) * (1.0 + m.r(i, j));
}

void reject_nonlinear(SonineApproximation approximation) {
  if (approximation == SonineApproximation::nonlinear)
    throw std::invalid_argument(
        "the mixture theory has the Maxwellian level and the first Sonine level linear in the a_i (none, linear); "
        "nonlinear is not derived for mixtures");
}

// --- the ratio solver ------------------------------------------------------------------------
// Unknowns y_i = ln(T_i / T_s), i < s - 1 (T_s = 1); residual(T) returns s - 1 dimensionless
// values that vanish at the solution.
using Residual = std::function<std::vector<double>(const std::vector<double>& T)>;

std::vector<double> temperatures_from_logs(std::size_t s, const double* y) {
  std::vector<double> T(s, 1.0);
  for (std::size_t i = 0; i + 1 < s; ++i) T[i] = std::exp(y[i]);
  return T;
}

struct ScalarData {
  const Residual* f;
  bool failed = false;
  std::string error;
};

double scalar_residual(double y, void* params) {
  auto* p = static_cast<ScalarData*>(params);
  try {
    return (*p->f)(temperatures_from_logs(2, &y))[0];
  } catch (const std::exception& e) {  // a C callback must not throw: report after the solver
    p->failed = true;
    p->error = e.what();
    return GSL_NAN;
  }
}

// Binary: bracket the root of residual(y) outward from y0 in steps growing from 0.02 by 1.5,
// then Brent (gsl_root_fsolver_brent) to a bracket of 1e-14 on y.
std::vector<double> solve_binary(const Residual& f, double y0) {
  ScalarData data{&f, false, {}};
  const double f0 = scalar_residual(y0, &data);
  if (data.failed) throw std::runtime_error(data.error);
  if (f0 == 0.0) return {std::exp(y0), 1.0};
  // The previous point on each side still has f0's sign; the first sign change brackets a root.
  double lo = y0, hi = y0;
  bool bracketed = false;
  double inner_pos = y0, inner_neg = y0;
  for (double step = 0.02; step <= 600.0 && !bracketed; step *= 1.5) {
    for (const double y : {y0 + step, y0 - step}) {
      if (std::abs(y) > 700.0) continue;  // exp(y) would overflow
      const double fy = scalar_residual(y, &data);
      if (data.failed) throw std::runtime_error(data.error);
      if (fy == 0.0) return {std::exp(y), 1.0};
      double& inner = y > y0 ? inner_pos : inner_neg;
      if ((fy > 0.0) != (f0 > 0.0)) {
        lo = std::min(inner, y);
        hi = std::max(inner, y);
        bracketed = true;
        break;
      }
      inner = y;
    }
  }
  if (!bracketed) throw std::runtime_error("mixture: no temperature ratio in [e^-600, e^600] balances the two species");
  gsl_function fn{&scalar_residual, &data};
  gsl_root_fsolver* solver = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  gsl_error_handler_t* old_handler = gsl_set_error_handler_off();
  int status = gsl_root_fsolver_set(solver, &fn, lo, hi);
  double root = 0.5 * (lo + hi);
  bool converged = false;
  for (int iter = 0; status == GSL_SUCCESS && iter < 500 && !converged; ++iter) {
    status = gsl_root_fsolver_iterate(solver);
    if (status != GSL_SUCCESS) break;
    root = gsl_root_fsolver_root(solver);
    converged = gsl_root_test_interval(gsl_root_fsolver_x_lower(solver), gsl_root_fsolver_x_upper(solver), 1e-14,
                                       0.0) == GSL_SUCCESS;
  }
  gsl_set_error_handler(old_handler);
  gsl_root_fsolver_free(solver);
  if (data.failed) throw std::runtime_error(data.error);
  if (!converged)
    throw std::runtime_error(
        fmt::format("mixture: temperature-ratio root search did not converge ({})", gsl_strerror(status)));
  return {std::exp(root), 1.0};
}

struct VectorData {
  const Residual* f;
  std::size_t s;
  bool failed = false;
  std::string error;
};

int vector_residual(const gsl_vector* y, void* params, gsl_vector* out) {
  auto* p = static_cast<VectorData*>(params);
  try {
    const auto res = (*p->f)(temperatures_from_logs(p->s, y->data));
    for (std::size_t i = 0; i + 1 < p->s; ++i) gsl_vector_set(out, i, res[i]);
  } catch (const std::exception& e) {
    p->failed = true;
    p->error = e.what();
    return GSL_EBADFUNC;
  }
  return GSL_SUCCESS;
}

// s >= 3: Powell's hybrid method (gsl_multiroot_fsolver_hybrids) from y0, until every residual
// is below 1e-13.
std::vector<double> solve_many(std::size_t s, const Residual& f, const std::vector<double>& y0) {
  VectorData data{&f, s, false, {}};
  gsl_multiroot_function fn{&vector_residual, s - 1, &data};
  gsl_vector* y = gsl_vector_calloc(s - 1);
  for (std::size_t i = 0; i + 1 < s; ++i) gsl_vector_set(y, i, y0[i]);
  gsl_multiroot_fsolver* solver = gsl_multiroot_fsolver_alloc(gsl_multiroot_fsolver_hybrids, s - 1);
  gsl_error_handler_t* old_handler = gsl_set_error_handler_off();
  int status = gsl_multiroot_fsolver_set(solver, &fn, y);
  bool converged = status == GSL_SUCCESS && gsl_multiroot_test_residual(solver->f, 1e-13) == GSL_SUCCESS;
  for (int iter = 0; status == GSL_SUCCESS && iter < 1000 && !converged; ++iter) {
    status = gsl_multiroot_fsolver_iterate(solver);
    if (status != GSL_SUCCESS) break;
    converged = gsl_multiroot_test_residual(solver->f, 1e-13) == GSL_SUCCESS;
  }
  std::vector<double> T = temperatures_from_logs(s, solver->x->data);
  gsl_set_error_handler(old_handler);
  gsl_multiroot_fsolver_free(solver);
  gsl_vector_free(y);
  if (data.failed) throw std::runtime_error(data.error);
  if (!converged)
    throw std::runtime_error(
        fmt::format("mixture: the temperature ratios of {} species did not converge ({})", s, gsl_strerror(status)));
  return T;
}

// The ratios T_i / T_s at which `f` vanishes, searched from the ratios `start` (empty: equal
// temperatures); one species: {1}.
std::vector<double> solve_ratios(std::size_t s, const Residual& f, const std::vector<double>& start = {}) {
  if (s == 1) return {1.0};
  std::vector<double> y0(s - 1, 0.0);
  for (std::size_t i = 0; i + 1 < s && !start.empty(); ++i) y0[i] = std::log(start[i] / start[s - 1]);
  if (s == 2) return solve_binary(f, y0[0]);
  return solve_many(s, f, y0);
}

double weighted_sum(const Mixture& m, const std::vector<double>& v) {
  double sum = 0.0;
  for (std::size_t i = 0; i < m.size(); ++i) sum += m.species[i].fraction * v[i];
  return sum;
}

// The a_i of the state at the temperatures T: zero at the Maxwellian level.
std::vector<double> level_coefficients(const Mixture& m, const std::vector<double>& T, SonineState state,
                                       SonineApproximation approximation) {
  if (approximation == SonineApproximation::maxwellian) return std::vector<double>(m.size(), 0.0);
  return sonine_coefficients(m, T, state);
}

// Species that collide with each other (fraction > 0) dissipate energy somewhere.
bool bulk_dissipates(const Mixture& m) {
  for (std::size_t i = 0; i < m.size(); ++i)
    for (std::size_t j = 0; j < m.size(); ++j)
      if (m.species[i].fraction > 0.0 && m.species[j].fraction > 0.0 && m.r(i, j) < 1.0) return true;
  return false;
}

}  // namespace

void validate(const Mixture& m) {
  require_dimension(m.d);
  require_positive("number density n", m.n);
  if (m.species.empty()) throw std::invalid_argument("a mixture needs at least one species");
  const std::size_t s = m.size();
  double total = 0.0;
  for (std::size_t i = 0; i < s; ++i) {
    const auto& sp = m.species[i];
    require_positive(fmt::format("mass m_{} of species {}", i + 1, i + 1), sp.mass);
    require_positive(fmt::format("diameter sigma_{} of species {}", i + 1, i + 1), sp.sigma);
    require_non_negative(fmt::format("mole fraction x_{} of species {}", i + 1, i + 1), sp.fraction);
    total += sp.fraction;
  }
  if (!(std::abs(total - 1.0) <= 1e-9))
    throw std::invalid_argument(fmt::format("the mole fractions sum to {}, not 1", total));
  if (m.restitution.size() != s * s)
    throw std::invalid_argument(fmt::format("the restitution matrix has {} entries; {} species need {} x {} = {}",
                                            m.restitution.size(), s, s, s, s * s));
  for (std::size_t i = 0; i < s; ++i)
    for (std::size_t j = 0; j < s; ++j) {
      const double r = m.r(i, j);
      if (!std::isfinite(r) || !(r > 0.0) || !(r <= 1.0))
        throw std::invalid_argument(fmt::format(
            "restitution coefficient r_{}{} = {} is outside (0, 1]: r = 1 is elastic, r > 1 creates energy and "
            "r <= 0 is not a collision of smooth hard spheres",
            i + 1, j + 1, r));
      if (r != m.r(j, i))
        throw std::invalid_argument(fmt::format("the restitution matrix is not symmetric: r_{}{} = {} but r_{}{} = {}",
                                                i + 1, j + 1, r, j + 1, i + 1, m.r(j, i)));
    }
  const double phi = packing_fraction(m);
  const double phi_max = close_packing_fraction(m.d);
  if (!(phi < phi_max * (1.0 - 1e-12)))
    throw std::invalid_argument(
        fmt::format("number density n = {} gives the mixture packing fraction phi = {:.4f}, at or above close "
                    "packing {:.4f} in d = {}: no fluid state exists there",
                    m.n, phi, phi_max, m.d));
}

Mixture binary_mixture(const BinaryMixtureInputs& in) {
  require_positive("mass ratio m_1/m_2", in.mass_ratio);
  require_positive("size ratio sigma_1/sigma_2", in.size_ratio);
  require_positive("mass m_2", in.mass2);
  require_positive("diameter sigma_2", in.sigma2);
  if (!std::isfinite(in.x1) || !(in.x1 >= 0.0 && in.x1 <= 1.0))
    throw std::invalid_argument(fmt::format("mole fraction x_1 = {} is outside [0, 1]", in.x1));
  Mixture m;
  m.d = in.d;
  m.n = in.n;
  m.species = {{in.mass_ratio * in.mass2, in.size_ratio * in.sigma2, in.x1}, {in.mass2, in.sigma2, 1.0 - in.x1}};
  m.restitution = {in.r11, in.r12, in.r12, in.r22};
  validate(m);
  return m;
}

double packing_fraction(const Mixture& m) {
  const auto x = fractions_of(m);
  const auto sigma = sigmas_of(m);
  return closed_form::mixture_packing_fraction(m.d, m.n, x, sigma);
}

std::vector<double> contact_values(const Mixture& m) {
  const auto x = fractions_of(m);
  const auto sigma = sigmas_of(m);
  return closed_form::mixture_contact_values(m.d, m.n, x, sigma);
}

double mean_mass(const Mixture& m) {
  double sum = 0.0;
  for (const auto& s : m.species) sum += s.fraction * s.mass;
  return sum;
}

std::vector<double> partial_cooling_rates(const Mixture& m, std::span<const double> T, std::span<const double> a) {
  require_temperatures(m, T, a);
  const std::size_t s = m.size();
  const auto c = pair_prefactors(m);
  const double d = m.d;
  std::vector<double> zeta(s, 0.0);
  for (std::size_t i = 0; i < s; ++i) {
    const double mi = m.species[i].mass;
    const double pi_ = T[i] / mi;
    for (std::size_t j = 0; j < s; ++j) {
      if (c[i * s + j] == 0.0) continue;  // no partners of species j (a tracer)
      const double mj = m.species[j].mass;
      const double pj = T[j] / mj;
      const double r = m.r(i, j);
      const double mu_ij = mi / (mi + mj), mu_ji = mj / (mi + mj);
      // The Maxwellian zeta_ij in the form whose energy-exchange term vanishes exactly at
      // T_i = T_j (docs/theory.md): c_ij sqrt(2/pi)/d mu_ji (1 + r) sqrt(p_i + p_j)
      // [2 mu_ij (1 - T_j/T_i) + (1 - r) mu_ji (1 + p_j/p_i)].
      const double bracket = 2.0 * mu_ij * (1.0 - T[j] / T[i]) + (1.0 - r) * mu_ji * (1.0 + pj / pi_);
      double rate = std::sqrt(2.0 / std::numbers::pi) / d * mu_ji * (1.0 + r) * std::sqrt(pi_ + pj) * bracket;
      if (!a.empty()) {
        // Sonine part: -(d<v^2>/dt)/<v^2> with <v^2>_i = d p_i.
        const MixturePairRates k = mixture_pair_rates(m.d, beta(m, i, j), pi_, pj);
        rate -= (a[i] * k.rate[1][1] + a[j] * k.rate[1][2]) / (d * pi_);
      }
      zeta[i] += c[i * s + j] * rate;
    }
  }
  return zeta;
}

std::vector<double> pair_collision_frequencies(const Mixture& m, std::span<const double> T, std::span<const double> a) {
  require_temperatures(m, T, a);
  const std::size_t s = m.size();
  const auto c = pair_prefactors(m);
  std::vector<double> omega(s * s, 0.0);
  for (std::size_t i = 0; i < s; ++i)
    for (std::size_t j = 0; j < s; ++j) {
      if (c[i * s + j] == 0.0) continue;
      const double pi_ = T[i] / m.species[i].mass, pj = T[j] / m.species[j].mass;
      double rate = std::sqrt((pi_ + pj) / (2.0 * std::numbers::pi));
      if (!a.empty()) {
        const MixturePairRates k = mixture_pair_rates(m.d, beta(m, i, j), pi_, pj);
        rate += a[i] * k.rate[0][1] + a[j] * k.rate[0][2];
      }
      omega[i * s + j] = c[i * s + j] * rate;
    }
  return omega;
}

std::vector<double> collision_frequencies(const Mixture& m, std::span<const double> T, std::span<const double> a) {
  const std::size_t s = m.size();
  const auto pair = pair_collision_frequencies(m, T, a);
  std::vector<double> omega(s, 0.0);
  for (std::size_t i = 0; i < s; ++i)
    for (std::size_t j = 0; j < s; ++j) omega[i] += pair[i * s + j];
  return omega;
}

double collision_rate(const Mixture& m, std::span<const double> T, std::span<const double> a) {
  return weighted_sum(m, collision_frequencies(m, T, a));
}

double mixture_cooling_rate(const Mixture& m, std::span<const double> T, std::span<const double> a) {
  const auto zeta = partial_cooling_rates(m, T, a);
  double loss = 0.0, total = 0.0;
  for (std::size_t i = 0; i < m.size(); ++i) {
    loss += m.species[i].fraction * T[i] * zeta[i];
    total += m.species[i].fraction * T[i];
  }
  return loss / total;
}

std::vector<double> sonine_coefficients(const Mixture& m, std::span<const double> T, SonineState state) {
  require_temperatures(m, T, {});
  const std::size_t s = m.size();
  const auto c = pair_prefactors(m);
  const double k = 2.0 * (m.d + 2.0);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(s), static_cast<Eigen::Index>(s));
  Eigen::VectorXd b = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(s));
  for (std::size_t i = 0; i < s; ++i) {
    const auto ii = static_cast<Eigen::Index>(i);
    const double pi_ = T[i] / m.species[i].mass;
    for (std::size_t j = 0; j < s; ++j) {
      if (c[i * s + j] == 0.0) continue;
      const auto jj = static_cast<Eigen::Index>(j);
      const double pj = T[j] / m.species[j].mass;
      const MixturePairRates K = mixture_pair_rates(m.d, beta(m, i, j), pi_, pj);
      const double cij = c[i * s + j];
      // R4_i - k p_i [(1 + a_i) R2_i (HCS) or R2_i (white noise)] = 0, linear in the a's.
      b(ii) -= cij * (K.rate[2][0] - k * pi_ * K.rate[1][0]);
      double own = K.rate[2][1] - k * pi_ * K.rate[1][1];
      if (state == SonineState::homogeneous_cooling) own -= k * pi_ * K.rate[1][0];
      A(ii, ii) += cij * own;
      A(ii, jj) += cij * (K.rate[2][2] - k * pi_ * K.rate[1][2]);
    }
  }
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(A);
  if (!lu.isInvertible())
    throw std::runtime_error(
        "mixture: the fourth-moment balances of the Sonine coefficients are singular at these temperatures: the first "
        "Sonine level does not describe this mixture");
  const Eigen::VectorXd x = lu.solve(b);
  return {x.data(), x.data() + x.size()};
}

double noise_reference_mass(const Mixture& m, const MixtureHeating& h) {
  require_non_negative("reference mass of the force noise", h.reference_mass);
  return h.reference_mass > 0.0 ? h.reference_mass : mean_mass(m);
}

std::vector<double> species_heating_rates(const Mixture& m, const MixtureHeating& h) {
  validate(m);
  require_non_negative("noise amplitude A", h.amplitude);
  require_positive("noise variance s^2", h.noise_variance);
  if (h.particles < 0 || h.particles == 1)
    throw std::invalid_argument(
        fmt::format("particle number N = {} is invalid: use N >= 2 (or 0 for the thermodynamic limit); with N = 1 the "
                    "centre-of-mass removal takes away all the heat",
                    h.particles));
  const double m_ref = noise_reference_mass(m, h);
  const std::size_t s = m.size();
  // Kick scale s_k per species and the sums over all N particles: M = N <m>,
  // sum_k m_k^2 s_k^2 = N <m^2 s^2>.
  std::vector<double> scale(s);
  double m2s2 = 0.0;
  for (std::size_t i = 0; i < s; ++i) {
    scale[i] = h.scaling == NoiseScaling::force ? m_ref / m.species[i].mass : 1.0;
    m2s2 += m.species[i].fraction * std::pow(m.species[i].mass * scale[i], 2);
  }
  const double N = static_cast<double>(h.particles);
  const double mbar = mean_mass(m);
  std::vector<double> H(s);
  for (std::size_t i = 0; i < s; ++i) {
    const double mi = m.species[i].mass, si2 = scale[i] * scale[i];
    // Var(dv_i - dV) per component, dV = sum_k m_k dv_k / M: s_i^2 - 2 m_i s_i^2/M + sum m_k^2 s_k^2/M^2.
    const double kept = h.particles == 0 ? si2 : si2 * (1.0 - 2.0 * mi / (N * mbar)) + m2s2 / (N * mbar * mbar);
    H[i] = h.amplitude * h.noise_variance * mi * kept;
  }
  return H;
}

MixtureCoolingState mixture_cooling_state(const Mixture& m, SonineApproximation approximation) {
  validate(m);
  reject_nonlinear(approximation);
  const std::size_t s = m.size();
  const auto state = SonineState::homogeneous_cooling;
  const Residual residual = [&](const std::vector<double>& T) {
    const auto a = level_coefficients(m, T, state, approximation);
    const auto zeta = partial_cooling_rates(m, T, a);
    const double nu = collision_rate(m, T, a);
    std::vector<double> out(s - 1);
    for (std::size_t i = 0; i + 1 < s; ++i) out[i] = (zeta[i] - zeta[s - 1]) / nu;
    return out;
  };
  // The first Sonine level starts from the Maxwellian ratios, a few per cent away.
  std::vector<double> start;
  if (approximation != SonineApproximation::maxwellian)
    start = mixture_cooling_state(m, SonineApproximation::maxwellian).temperature_fractions;
  const auto ratios = solve_ratios(s, residual, start);
  const double T = weighted_sum(m, ratios);
  MixtureCoolingState out;
  for (double rho : ratios) out.temperature_fractions.push_back(rho / T);
  const auto& gamma = out.temperature_fractions;
  out.a2 = level_coefficients(m, gamma, state, approximation);
  out.cooling_rate_t = mixture_cooling_rate(m, gamma, out.a2);
  out.collision_frequencies_t = collision_frequencies(m, gamma, out.a2);
  out.collision_rate_t = weighted_sum(m, out.collision_frequencies_t);
  out.cooling_rate_tau = out.cooling_rate_t / out.collision_rate_t;
  return out;
}

std::vector<double> mixture_heated_ratios(const Mixture& m, const MixtureHeating& h,
                                          SonineApproximation approximation) {
  reject_nonlinear(approximation);
  const std::size_t s = m.size();
  // The ratios do not depend on A: use the shape of the heating at A = 1.
  MixtureHeating unit = h;
  unit.amplitude = 1.0;
  const auto H = species_heating_rates(m, unit);
  const auto state = SonineState::white_noise;
  const Residual residual = [&](const std::vector<double>& T) {
    const auto a = level_coefficients(m, T, state, approximation);
    const auto zeta = partial_cooling_rates(m, T, a);
    const double nu = collision_rate(m, T, a);
    std::vector<double> out(s - 1);
    // zeta_i T_i / H_i = zeta_s T_s / H_s, made dimensionless with T_s/H_s and the collision rate.
    for (std::size_t i = 0; i + 1 < s; ++i) out[i] = (zeta[i] * T[i] * H[s - 1] / (H[i] * T[s - 1]) - zeta[s - 1]) / nu;
    return out;
  };
  std::vector<double> start;
  if (approximation != SonineApproximation::maxwellian)
    start = mixture_heated_ratios(m, h, SonineApproximation::maxwellian);
  return solve_ratios(s, residual, start);
}

bool mixture_has_steady_state(const Mixture& m, const MixtureHeating& h) {
  validate(m);
  return h.amplitude > 0.0 && bulk_dissipates(m);
}

MixtureSteadyState mixture_steady_state(const Mixture& m, const MixtureHeating& h, SonineApproximation approximation) {
  validate(m);
  if (!(h.amplitude > 0.0))
    throw std::invalid_argument("noise amplitude A = 0: without heating there is no steady state");
  if (!bulk_dissipates(m))
    throw std::invalid_argument(
        "every pair of species present collides elastically (r_ij = 1): a heated elastic mixture warms forever, no "
        "steady state");
  const auto ratios = mixture_heated_ratios(m, h, approximation);
  const auto H = species_heating_rates(m, h);
  const auto state = SonineState::white_noise;
  const auto a = level_coefficients(m, ratios, state, approximation);
  const auto zeta = partial_cooling_rates(m, ratios, a);
  // Total heating = total loss: sum x_i H_i = lambda^(3/2) sum x_i zeta_i(rho) rho_i.
  double loss = 0.0, heat = 0.0;
  for (std::size_t i = 0; i < m.size(); ++i) {
    loss += m.species[i].fraction * zeta[i] * ratios[i];
    heat += m.species[i].fraction * H[i];
  }
  if (!(loss > 0.0)) throw std::runtime_error("mixture: no energy loss at the heated temperature ratios");
  const double lambda = std::pow(heat / loss, 2.0 / 3.0);
  MixtureSteadyState out;
  for (double rho : ratios) out.temperatures.push_back(lambda * rho);
  out.temperature = weighted_sum(m, out.temperatures);
  out.a2 = a;
  out.heating_rates = H;
  out.collision_frequencies = collision_frequencies(m, out.temperatures, a);
  out.collision_rate = weighted_sum(m, out.collision_frequencies);
  return out;
}

namespace {

// The largest real root of a s^3 + b s^2 + c s + e = 0 (a != 0): trigonometric form when the three
// roots are real, Cardano's otherwise, then two Newton steps to round-off.
double largest_cubic_root(double a, double b, double c, double e) {
  const double B = b / a, C = c / a, E = e / a;
  const double p = C - B * B / 3.0;
  const double q = 2.0 * B * B * B / 27.0 - B * C / 3.0 + E;
  const double disc = q * q / 4.0 + p * p * p / 27.0;
  double t = 0.0;
  if (disc < 0.0) {
    const double rho = std::sqrt(-p / 3.0);
    const double arg = std::clamp(-q / (2.0 * rho * rho * rho), -1.0, 1.0);
    t = 2.0 * rho * std::cos(std::acos(arg) / 3.0);
  } else {
    const double sq = std::sqrt(disc);
    t = std::cbrt(-q / 2.0 + sq) + std::cbrt(-q / 2.0 - sq);
  }
  double x = t - B / 3.0;
  for (int it = 0; it < 2; ++it) {
    const double f = ((a * x + b) * x + c) * x + e;
    const double df = (3.0 * a * x + 2.0 * b) * x + c;
    if (df != 0.0) x -= f / df;
  }
  return x;
}

struct TracerSetup {
  std::size_t t, h;
  double beta, k;
};

TracerSetup tracer_setup(const Mixture& m, std::size_t tracer) {
  validate(m);
  if (m.size() != 2) throw std::invalid_argument("the tracer limit in closed form is for a binary mixture");
  if (tracer > 1) throw std::invalid_argument(fmt::format("tracer species {} does not exist", tracer + 1));
  if (m.species[tracer].fraction != 0.0)
    throw std::invalid_argument(
        fmt::format("the tracer limit needs x_{} = 0, not {}", tracer + 1, m.species[tracer].fraction));
  const std::size_t h = 1 - tracer;
  const auto chi = contact_values(m);
  const double sigma_h = m.species[h].sigma;
  const double sigma_th = 0.5 * (m.species[tracer].sigma + sigma_h);
  const double b = beta(m, tracer, h);
  const double rhh = m.r(h, h);
  const double k = std::sqrt(2.0) * chi[h * 2 + h] * std::pow(sigma_h, m.d - 1) * (1.0 - rhh * rhh) /
                   (2.0 * b * chi[tracer * 2 + h] * std::pow(sigma_th, m.d - 1));
  return {tracer, h, b, k};
}

// T_t / T_h from s = sqrt(1 + (T_t/m_t)/(T_h/m_h)).
double tracer_ratio_from_s(const Mixture& m, const TracerSetup& ts, double s) {
  return m.species[ts.t].mass / m.species[ts.h].mass * (s * s - 1.0);
}

}  // namespace

double tracer_temperature_ratio_hcs(const Mixture& m, std::size_t tracer) {
  const TracerSetup ts = tracer_setup(m, tracer);
  const double s = largest_cubic_root(2.0 - ts.beta, -ts.k, -2.0, ts.k);
  return tracer_ratio_from_s(m, ts, s);
}

double tracer_temperature_ratio_heated(const Mixture& m, std::size_t tracer, const MixtureHeating& h) {
  const TracerSetup ts = tracer_setup(m, tracer);
  MixtureHeating unit = h;
  unit.amplitude = 1.0;
  const auto H = species_heating_rates(m, unit);
  const double hh = H[ts.t] / H[ts.h] * m.species[ts.h].mass / m.species[ts.t].mass;
  const double s = largest_cubic_root(2.0 - ts.beta, 0.0, -2.0, -ts.k * hh);
  return tracer_ratio_from_s(m, ts, s);
}

}  // namespace haff::theory
