#include "validation/synthetic.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include <fmt/format.h>
#include <gsl/gsl_cdf.h>
#include <gsl/gsl_sf_gamma.h>

#include "md/config/serialise.hpp"
#include "theory/collision_frequency.hpp"
#include "theory/stability.hpp"
#include "theory/statics.hpp"
#include "theory/vacf.hpp"
#include "validation/finite_size.hpp"
#include "validation/series.hpp"
#include "validation/theory_inputs.hpp"

namespace haff::validation {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
using md::config::Clock;

// FNV-1a of the configuration's physics (output and checkpoint settings left out), so that two
// variants of a sweep with the same seed still draw independent noise, and the same variant
// draws the same noise wherever its report goes.
std::uint64_t physics_hash(const md::config::RunConfig& c) {
  md::config::RunConfig p = c;
  p.output = {};
  p.checkpoint = {};
  p.ensemble.threads = 1;
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char ch : md::config::to_toml(p)) h = (h ^ ch) * 1099511628211ull;
  return h;
}

std::mt19937_64 stream(const md::config::RunConfig& c, std::int64_t realisation, std::uint64_t salt,
                       std::uint64_t which) {
  const std::uint64_t h = physics_hash(c);
  std::seed_seq seq{static_cast<std::uint64_t>(c.system.seed),   static_cast<std::uint64_t>(realisation), salt, which,
                    static_cast<std::uint64_t>(h & 0xffffffffu), static_cast<std::uint64_t>(h >> 32)};
  return std::mt19937_64(seq);
}

// Unit-variance AR(1) noise along a grid with correlation length `corr` (in grid units).
std::vector<double> correlated_noise(std::mt19937_64& gen, const std::vector<double>& grid, double corr) {
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> out(grid.size());
  for (std::size_t i = 0; i < grid.size(); ++i) {
    if (i == 0) {
      out[i] = g(gen);
      continue;
    }
    const double rho = std::exp(-std::abs(grid[i] - grid[i - 1]) / corr);
    out[i] = rho * out[i - 1] + std::sqrt(1.0 - rho * rho) * g(gen);
  }
  return out;
}

// Multinomial counts by sequential binomials.
std::vector<double> multinomial(std::mt19937_64& gen, long long n, const std::vector<double>& p) {
  std::vector<double> counts(p.size(), 0.0);
  double left = 1.0;
  long long remaining = n;
  for (std::size_t b = 0; b < p.size() && remaining > 0; ++b) {
    const double q = left > 0 ? std::clamp(p[b] / left, 0.0, 1.0) : 0.0;
    std::binomial_distribution<long long> bin(remaining, q);
    const long long k = bin(gen);
    counts[b] = static_cast<double>(k);
    remaining -= k;
    left -= p[b];
  }
  return counts;
}

// Interpolates y(x) linearly (x ascending); NaN outside.
double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
  if (x.empty() || at < x.front() - 1e-12 || at > x.back() + 1e-12) return nan;
  const auto it = std::lower_bound(x.begin(), x.end(), at);
  if (it == x.end()) return y.back();
  const auto i = static_cast<std::size_t>(it - x.begin());
  if (i == 0 || *it == at) return y[i];
  const double f = (at - x[i - 1]) / (x[i] - x[i - 1]);
  return y[i - 1] + f * (y[i] - y[i - 1]);
}

struct Truth {
  TheoryInputs in;
  bool elastic = false;
  std::vector<double> tau, t, T, a2;  // on a fine grid covering production, for interpolation
  double excess_rate = 0.0;           // 2 lambda of a growing shear flow (0 when stable)
  double estimator_bias = 0.0;        // of the snapshot a2 (included in `a2`)
  double tau_max = 0.0;
  double T_at(double tau_) const { return interpolate(this->tau, T, tau_); }
  double t_at(double tau_) const { return interpolate(this->tau, t, tau_); }
  double a2_at(double tau_) const { return interpolate(this->tau, a2, tau_); }
  double tau_at_time(double time) const { return interpolate(t, this->tau, time); }
};

Truth make_truth(const md::config::RunConfig& c, const SyntheticOptions& o, const std::vector<double>& extra_taus) {
  Truth tr;
  tr.in = theory_inputs(c);
  tr.elastic = tr.in.state == GasState::elastic;
  tr.tau_max = c.production.tau_max.value_or(0.0);
  if (!(tr.tau_max > 0)) throw std::invalid_argument("synthetic results need production.tau_max");
  std::vector<double> grid;
  const int n = 400;  // fine enough for linear interpolation (T changes by < 2% per step)
  for (int k = 0; k <= n; ++k) grid.push_back(tr.tau_max * k / n);
  grid.insert(grid.end(), extra_taus.begin(), extra_taus.end());
  std::sort(grid.begin(), grid.end());
  grid.erase(std::unique(grid.begin(), grid.end()), grid.end());
  const auto approx = theory::SonineApproximation::linear;
  const auto h = temperature_history(tr.in, tr.in.state, approx, grid, /*relaxing=*/!tr.elastic);
  tr.tau = grid;
  tr.t = h.t;
  tr.T = h.T;
  tr.a2 = h.a2;
  // What the observers' snapshot estimator of a2 gives: the state's a2 plus its finite-N bias
  // (exact for the elastic gas, finite_size.hpp).
  if (tr.elastic) std::fill(tr.a2.begin(), tr.a2.end(), 0.0);
  tr.estimator_bias = microcanonical_a2(tr.in.gas.d, tr.in.N);
  for (auto& x : tr.a2) x += tr.estimator_bias + o.a2_bias;
  for (std::size_t i = 0; i < grid.size(); ++i) {
    if (tr.in.state == GasState::cooling && o.cooling_rate_bias != 0.0)
      tr.T[i] = tr.in.T0 * std::pow(tr.T[i] / tr.in.T0, 1.0 + o.cooling_rate_bias);
    if (tr.in.state != GasState::cooling) tr.T[i] *= 1.0 + o.temperature_bias;
    tr.t[i] /= 1.0 + o.collision_rate_bias;
  }
  if (o.clustering && tr.in.state == GasState::cooling) {
    const auto box = theory::box_stability(tr.in.gas, tr.in.r, tr.in.min_edge(), approx);
    if (box.unstable()) {
      tr.excess_rate = 2.0 * std::max(box.shear_growth_rate_per_collision, box.longitudinal_growth_rate_per_collision);
      const double e0 = 1.0 / static_cast<double>(tr.in.N);
      for (std::size_t i = 0; i < grid.size(); ++i) {
        const double e = e0 * std::exp(tr.excess_rate * grid[i]);
        tr.T[i] *= 1.0 + e / (1.0 + e / 3.0);
      }
    }
  }
  return tr;
}

double vacf_rate(const Truth& tr, double tau_w, const SyntheticOptions& o) {
  if (tr.elastic)
    return theory::vacf_decay_rate(theory::VacfModel::hard_spheres, tr.in.gas.d, 1.0) * (1.0 + o.vacf_rate_bias);
  return theory::vacf_decay_rate(theory::VacfModel::hard_spheres, tr.in.gas.d, tr.in.r,
                                 tr.a2_at(tau_w) - tr.estimator_bias, theory::VacfSonineClosure::modified) *
         (1.0 + o.vacf_rate_bias);
}

// Bin probabilities of one scaled component (exact finite-N marginal for elastic runs, the
// first-Sonine marginal phi(x)[1 + a2 He4(x)/8] otherwise) or of the scaled speed (Maxwellian).
std::vector<double> bin_probabilities(const Truth& tr, const std::vector<double>& edges, bool speed, double a2) {
  auto cdf = [&](double x) {
    if (speed) return gsl_sf_gamma_inc_P(0.5 * tr.in.gas.d, 0.5 * x * x);
    if (tr.elastic) return microcanonical_component_cdf(x, tr.in.gas.d, tr.in.N);
    const double phi = std::exp(-0.5 * x * x) / std::sqrt(2.0 * M_PI);
    return gsl_cdf_ugaussian_P(x) - a2 / 8.0 * phi * (x * x * x - 3.0 * x);
  };
  std::vector<double> p;
  for (std::size_t b = 0; b + 1 < edges.size(); ++b) p.push_back(std::max(0.0, cdf(edges[b + 1]) - cdf(edges[b])));
  return p;
}

}  // namespace

md::io::EnsembleResults synthesise(const md::config::RunConfig& c, const SyntheticOptions& o) {
  if (c.sampling.t.spacing != md::config::GridSpacing::none)
    throw std::invalid_argument("synthetic results: series on the t grid are not synthesised (sampling.t)");
  const auto grid = c.sampling.tau.expand();
  const auto& hcfg = c.sampling.histogram;
  std::vector<double> extra = grid;
  extra.insert(extra.end(), c.sampling.tau_w.begin(), c.sampling.tau_w.end());
  const Truth tr = make_truth(c, o, extra);
  const int d = tr.in.gas.d;
  const double N = static_cast<double>(tr.in.N);
  const double m = tr.in.gas.mass;
  const double n_density = tr.in.gas.n;
  const double Z_theory = theory::compressibility_factor(d, theory::packing_fraction(tr.in.gas), tr.in.r);
  const double noise = o.noise;

  md::io::EnsembleResults results;
  auto one_time = [&](const std::string& name, std::vector<std::size_t> shape) {
    md::io::OneTimeSeries s;
    s.name = name;
    s.clock = Clock::tau;
    s.grid = grid;
    for (double tau : grid) s.step.push_back(static_cast<std::int64_t>(std::ceil(tau * N / 2.0)));
    s.value_shape = std::move(shape);
    s.make_tables();
    s.attributes.emplace_back("description", "synthetic: drawn around the kinetic theory, not simulated");
    return s;
  };
  // The velocity-field observables are not drawn: their checks find no series and are skipped.
  const auto field = [](const std::string& name) {
    return name == "structure_factor" || name == "velocity_correlation" || name == "transverse_correlation";
  };
  for (const auto& name : c.sampling.observables) {
    if (field(name)) continue;
    std::vector<std::size_t> shape;
    if (name == series::velocity_moments) shape = {3};
    if (name == series::pressure) shape = {4};
    results.observables.push_back(one_time(name, shape));
  }
  if (!hcfg.tau.empty())
    for (const auto& kind : hcfg.kinds) {
      md::io::OneTimeSeries s;
      s.name = "velocity_histogram/" + kind;
      s.clock = Clock::tau;
      s.grid = hcfg.tau;
      for (double tau : s.grid) s.step.push_back(static_cast<std::int64_t>(std::ceil(tau * N / 2.0)));
      s.value_shape = {static_cast<std::size_t>(hcfg.bins)};
      s.make_tables();
      std::vector<double> edges;
      const double lo = kind == "speed" ? 0.0 : -hcfg.range;
      for (std::int64_t b = 0; b <= hcfg.bins; ++b)
        edges.push_back(lo + (hcfg.range - lo) * static_cast<double>(b) / static_cast<double>(hcfg.bins));
      s.constants.emplace_back(std::string(series::bin_edges), edges);
      results.observables.push_back(std::move(s));
    }
  if (!c.sampling.tau_w.empty())
    for (const auto& name : c.sampling.two_time) {
      if (field(name)) continue;
      if (name != series::vacf)
        throw std::invalid_argument(fmt::format("synthetic results: two-time series {} is not synthesised", name));
      for (const auto* suffix : {"", "_normalised"}) {
        md::io::TwoTimeSeries s;
        s.name = name + suffix;
        s.clock = c.sampling.clock;
        s.waiting = c.sampling.tau_w;
        s.lag = c.sampling.lag.expand();
        s.make_tables();
        results.dynamics.push_back(std::move(s));
      }
    }

  const double sigma_lnT = tr.elastic ? 0.0 : noise * std::sqrt(2.0 / (d * N));
  const double sigma_a2 = noise * std::sqrt(8.0 / (d * (d + 2.0) * N));
  for (std::int64_t r = c.ensemble.first; r < c.ensemble.first + c.ensemble.realisations; ++r) {
    auto gen = stream(c, r, o.salt, 1);
    const auto eta_T = correlated_noise(gen, grid, 2.0);
    const auto eta_t = correlated_noise(gen, grid, 50.0);
    const auto eta_a = correlated_noise(gen, grid, 1.0);
    const auto eta_Z = correlated_noise(gen, grid, 0.5);
    const std::size_t n = grid.size();
    std::vector<double> T(n), t(n), a2(n);
    for (std::size_t i = 0; i < n; ++i) {
      T[i] = tr.T_at(grid[i]) * std::exp(sigma_lnT * eta_T[i] - 0.5 * sigma_lnT * sigma_lnT);
      t[i] = tr.t_at(grid[i]) * (1.0 + noise * eta_t[i] / std::sqrt(N * std::max(grid[i], 1.0)));
      a2[i] = tr.a2_at(grid[i]) + sigma_a2 * eta_a[i];
    }
    t[0] = grid[0] == 0.0 ? 0.0 : t[0];
    for (auto& s : results.observables) {
      if (s.name.rfind("velocity_histogram/", 0) == 0) continue;
      const std::size_t per = s.values.record_size() / n;
      std::vector<double> v(s.values.record_size(), nan);
      for (std::size_t i = 0; i < n; ++i) {
        const double dtau = i ? grid[i] - grid[i - 1] : grid[i];
        const double dt = i ? t[i] - t[i - 1] : t[i];
        double* out = &v[i * per];
        if (s.name == series::temperature)
          out[0] = T[i];
        else if (s.name == series::time)
          out[0] = t[i];
        else if (s.name == "tau")
          out[0] = grid[i];
        else if (s.name == "collisions")
          out[0] = std::ceil(grid[i] * N / 2.0);
        else if (s.name == "kinetic_energy")
          out[0] = 0.5 * N * d * T[i];
        else if (s.name == series::collision_rate)
          out[0] = dt > 0 ? dtau / dt : nan;
        else if (s.name == series::velocity_moments) {
          const double c2 = d * T[i] / m;
          out[0] = c2;
          out[1] = (1.0 + a2[i]) * (d + 2.0) / d * c2 * c2;
          out[2] = a2[i];
        } else if (s.name == series::pressure) {
          if (dt > 0) {
            const double Tbar = i ? 0.5 * (T[i] + T[i - 1]) : T[i];
            const double sd = noise * std::max(Z_theory - 1.0, 0.01) * std::sqrt(2.0 / (N * dtau));
            const double Z = 1.0 + (Z_theory - 1.0) * (1.0 + o.pressure_bias) + sd * eta_Z[i];
            out[0] = Z * n_density * Tbar;
            out[1] = n_density * Tbar;
            out[2] = out[0] - out[1];
            out[3] = Z;
          }
        } else
          throw std::invalid_argument(fmt::format("synthetic results: observable {} is not synthesised", s.name));
      }
      s.values.insert(r, std::move(v));
      s.other_clock.insert(r, t);
    }
    // Histograms.
    for (auto& s : results.observables) {
      if (s.name.rfind("velocity_histogram/", 0) != 0) continue;
      const bool speed = s.name.ends_with("speed");
      const auto& edges = s.constants.front().second;
      const std::size_t bins = edges.size() - 1;
      auto hgen = stream(c, r, o.salt, speed ? 3 : 2);
      std::vector<double> v;
      std::vector<double> other;
      const long long samples = speed ? tr.in.N : tr.in.N * d;
      for (double tau : s.grid) {
        const auto p = bin_probabilities(tr, edges, speed, tr.a2_at(tau) - tr.estimator_bias);
        const auto counts = multinomial(hgen, samples, p);
        for (std::size_t b = 0; b < bins; ++b)
          v.push_back(counts[b] / (static_cast<double>(samples) * (edges[b + 1] - edges[b])));
        other.push_back(tr.t_at(tau));
      }
      s.values.insert(r, std::move(v));
      s.other_clock.insert(r, std::move(other));
    }
    // Autocorrelation.
    for (std::size_t k = 0; k < results.dynamics.size(); k += 2) {
      auto& C = results.dynamics[k];
      auto& Cn = results.dynamics[k + 1];
      auto vgen = stream(c, r, o.salt, 4 + k);
      std::vector<double> vc, vn;
      for (double w : C.waiting) {
        const auto eta = correlated_noise(vgen, C.lag, 0.5);
        const double tau_w = C.clock == Clock::tau ? w : tr.tau_at_time(w);
        const double gamma = vacf_rate(tr, tau_w, o);
        const double Tw = tr.T_at(tau_w);
        for (std::size_t l = 0; l < C.lag.size(); ++l) {
          const double tau = C.clock == Clock::tau ? w + C.lag[l] : tr.tau_at_time(w + C.lag[l]);
          if (!std::isfinite(tau) || tau > tr.tau_max + 1e-9) {
            vc.push_back(nan);
            vn.push_back(nan);
            continue;
          }
          const double exact = std::exp(-gamma * (tau - tau_w));
          const double cbar = exact + noise * std::sqrt(std::max(0.0, 1.0 - exact * exact) / (d * N)) * eta[l];
          vn.push_back(cbar);
          vc.push_back(d * Tw / m * cbar);
        }
      }
      C.values.insert(r, std::move(vc));
      Cn.values.insert(r, std::move(vn));
    }
  }
  return results;
}

double* synthetic_bias(SyntheticOptions& options, std::string_view name) {
  for (const auto& b : synthetic_biases)
    if (name == b.name) return &(options.*b.member);
  return nullptr;
}

std::string synthetic_bias_names() {
  std::string out;
  for (const auto& b : synthetic_biases) out += (out.empty() ? "" : ", ") + std::string(b.name);
  return out;
}

Simulator synthetic_simulator(SyntheticOptions options) {
  Simulator s;
  s.name = "synthetic";
  s.synthetic = true;
  s.description =
      "values drawn around the kinetic-theory predictions with N-particle noise (validation/synthetic.hpp): a "
      "self-test "
      "of the harness, not a simulation";
  s.capabilities = capability::thermostats();
  s.capabilities.insert(capability::edmd);
  s.simulate = [options](const md::config::RunConfig& c) { return synthesise(c, options); };
  return s;
}

}  // namespace haff::validation
