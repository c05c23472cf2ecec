// Check kinds of homogeneous states measured by time averages: energy conservation, collision
// frequency, pressure, a2 and the velocity distribution.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "theory/collision_frequency.hpp"
#include "theory/statics.hpp"
#include "validation/checks/helpers.hpp"
#include "validation/checks/kinds.hpp"
#include "validation/finite_size.hpp"

namespace haff::validation::checks {

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

GasState state_param(Params& p, const TheoryInputs& in) {
  return parse_gas_state(p.text("state", std::string(to_string(in.state))));
}
theory::SonineApproximation approximation_param(Params& p) {
  return parse_approximation(p.text("approximation", "linear"));
}
}  // namespace

// Elastic runs conserve energy: max |T(tau)/T(0) - 1| over every sample and realisation.
void energy_conservation(const CheckContext& ctx, Params&, CheckOutput& out) {
  const Curves T = one_time(ctx.results, series::temperature);
  // Viscoelastic spheres are elastic only at b = 0 (production.r keeps its default 1 with that rule).
  const auto& pr = ctx.config.production;
  const bool viscoelastic = pr.rule == md::config::CollisionRule::named("viscoelastic");
  if (pr.r != 1.0 || (viscoelastic && pr.viscoelastic_b.value_or(0.0) != 0.0) ||
      ctx.config.thermostat.kind != md::config::ThermostatKind::named("none"))
    throw std::invalid_argument(
        "energy_conservation applies to elastic runs without a thermostat (viscoelastic spheres: "
        "production.viscoelastic_b = 0)");
  double worst = 0.0;
  for (const auto& row : T.value) {
    const double T0 = row.front();
    for (double x : row)
      if (std::isfinite(x)) worst = std::max(worst, std::abs(x / T0 - 1.0));
  }
  Check c;
  c.name = ctx.name();
  c.observable = "max |T(tau)/T(0) - 1|";
  c.estimator = fmt::format(
      "largest relative change of T over {} samples in each of {} realisations (exact, no "
      "statistical error)",
      T.grid.size(), T.count());
  c.prediction = "0: elastic collisions conserve kinetic energy, and the centre-of-mass frame is fixed";
  c.measured = worst;
  c.stderr_ = 0.0;
  c.predicted = 0.0;
  out.checks.push_back(std::move(c));
}

// Collision frequency per particle at unit temperature, omega/sqrt(T), in a steady state.
void collision_frequency(const CheckContext& ctx, Params& p, CheckOutput& out) {
  const TheoryInputs in = theory_inputs(ctx.config);
  const Curves T = one_time(ctx.results, series::temperature);
  const Window w = window(p, "tau", 0.0, tau_end(ctx.config));
  const GasState state = state_param(p, in);
  const auto approx = approximation_param(p);
  const auto terms = requested_terms(p, {"sonine", "nonlinear"});
  const auto idx = window_indices(T.grid, w.from, w.to);
  if (idx.size() < 2) throw MissingData("collision_frequency: fewer than 2 samples in the window");
  std::vector<double> values;
  for (std::size_t r = 0; r < T.count(); ++r) {
    const double dtau = T.grid[idx.back()] - T.grid[idx.front()];
    const double dt = T.other[r][idx.back()] - T.other[r][idx.front()];
    double sqrtT = 0;
    for (auto i : idx) sqrtT += std::sqrt(T.value[r][i]);
    sqrtT /= static_cast<double>(idx.size());
    values.push_back(dtau / dt / sqrtT);
  }
  const auto predict = [&](theory::SonineApproximation a, theory::VacfSonineClosure) {
    return theory::collision_frequency(in.gas, 1.0, state_a2(in, state, a), a);
  };
  Check c = predicted_check(ctx, "collision frequency per particle omega/sqrt(T/m)",
                            fmt::format("per realisation: (tau_b - tau_a)/(t_b - t_a) over tau in [{}, {}], divided "
                                        "by the mean sqrt(T) of its samples",
                                        w.from, w.to),
                            mean_over_realisations(values), predict, approx, terms);
  c.prediction = fmt::format(
      "Enskog omega = 2 pi^((d-1)/2)/Gamma(d/2) chi n sigma^(d-1) sqrt(T/m) (1 - a2/16), "
      "chi = {} (Carnahan-Starling 3D / Henderson 2D), a2 = {:.6g} ({} state, {} Sonine)",
      theory::contact_value(in.gas), state_a2(in, state, approx), to_string(state), p.text("approximation", "linear"));
  out.checks.push_back(std::move(c));
}

// Compressibility factor Z = p/(n T) from the pressure observer's interval averages.
void pressure(const CheckContext& ctx, Params& p, CheckOutput& out) {
  const TheoryInputs in = theory_inputs(ctx.config);
  const Curves Z = one_time(ctx.results, series::pressure, series::pressure_Z);
  const Window w = window(p, "tau", 0.0, tau_end(ctx.config));
  std::vector<double> values;
  for (std::size_t r = 0; r < Z.count(); ++r) {
    double sum = 0, weight = 0;
    for (std::size_t i = 1; i < Z.grid.size(); ++i) {
      if (Z.grid[i - 1] < w.from - 1e-9 || Z.grid[i] > w.to + 1e-9) continue;
      const double dt = Z.other[r][i] - Z.other[r][i - 1];
      if (!(dt > 0) || !std::isfinite(Z.value[r][i])) continue;
      sum += Z.value[r][i] * dt;
      weight += dt;
    }
    values.push_back(weight > 0 ? sum / weight : nan);
  }
  const double phi = theory::packing_fraction(in.gas);
  Check c;
  c.name = ctx.name();
  c.observable = "compressibility factor Z = p/(n T)";
  c.estimator = fmt::format("per realisation: time-weighted average of the interval values of Z over tau in [{}, {}]",
                            w.from, w.to);
  fill(c, mean_over_realisations(values));
  c.predicted = theory::compressibility_factor(in.gas.d, phi, in.r);
  c.prediction = fmt::format(
      "Enskog virial equation of state 1 + 2^(d-2)(1 + r) phi chi at phi = {:.6g}, chi = {:.6g} "
      "(Carnahan & Starling 1969 / Henderson 1975; Garzo & Dufty, PRE 59, 5895 (1999))",
      phi, theory::contact_value(in.gas));
  out.checks.push_back(std::move(c));
}

// The fourth cumulant a2, time-averaged over a window.
void a2(const CheckContext& ctx, Params& p, CheckOutput& out) {
  const TheoryInputs in = theory_inputs(ctx.config);
  const Curves a = one_time(ctx.results, series::velocity_moments, series::moment_a2);
  const Window w = window(p, "tau", 0.0, tau_end(ctx.config));
  const GasState state = state_param(p, in);
  const auto approx = approximation_param(p);
  const auto terms = requested_terms(p, {"nonlinear"});
  const auto idx = window_indices(a.grid, w.from, w.to);
  Check c;
  c.name = ctx.name();
  c.observable = "a2 = d/(d+2) <c^4>/<c^2>^2 - 1";
  c.estimator = fmt::format("tau in [{}, {}]", w.from, w.to);
  fill(c, time_average(a, idx));
  Prediction predict;
  if (state == GasState::elastic) {
    c.predicted = microcanonical_a2(in.gas.d, in.N);
    c.prediction = fmt::format(
        "-2/(d(N-1) + 2) = {:.4g}: the exact a2 of a snapshot of N = {} elastic particles at "
        "fixed energy and momentum (0 for N -> infinity)",
        c.predicted, in.N);
    predict = [&](theory::SonineApproximation, theory::VacfSonineClosure) { return c.predicted; };
  } else {
    // The observers' a2 is the snapshot estimator d/(d+2) <c^4>/<c^2>^2 - 1 over N particles of
    // zero total momentum: for a Maxwellian it is biased by exactly -2/(d(N-1) + 2) (the
    // normalised velocities are uniform on the sphere, finite_size.hpp), and for a distribution
    // with a small a2 by the same amount up to O(a2/N). The prediction carries that bias.
    const double bias = microcanonical_a2(in.gas.d, in.N);
    predict = [&, bias](theory::SonineApproximation ap, theory::VacfSonineClosure) {
      return state_a2(in, state, ap) + bias;
    };
    c.predicted = predict(approx, theory::VacfSonineClosure::standard);
    c.prediction = fmt::format("{} a2 = {:.6g} of the {} ({}), plus the finite-N bias {:.3g} of the snapshot estimator",
                               p.text("approximation", "linear"), state_a2(in, state, approx),
                               state == GasState::cooling ? "homogeneous cooling state" : "white-noise steady state",
                               approx == theory::SonineApproximation::nonlinear
                                   ? "Brilliantov & Poeschel, PRE 61, 2809 (2000)"
                                   : "van Noije & Ernst, Granular Matter 1, 57 (1998)",
                               bias);
  }
  add_computed_terms(c, terms, predict, approx, theory::VacfSonineClosure::standard);
  // Figure: a2(tau) with the prediction.
  Figure f;
  f.title = fmt::format("{}: a2", ctx.variant.name);
  f.xlabel = "tau (collisions per particle)";
  f.ylabel = "a2";
  f.xscale = "symlog";
  f.series.push_back(points("simulation", a.grid, a.mean(), a.error()));
  f.series.push_back(line("theory", {a.grid.front(), a.grid.back()}, {c.predicted, c.predicted}));
  f.vlines = {w.from};
  f.caption =
      "Ensemble mean of a2 with its standard error; the line is the prediction, the marker the start of the "
      "averaging window.";
  out.figures.push_back(std::move(f));
  out.checks.push_back(std::move(c));
}

// Pearson's chi^2 of the pooled component histogram against the exact finite-N
// Maxwell-Boltzmann marginal of the microcanonical gas.
void velocity_distribution(const CheckContext& ctx, Params& p, CheckOutput& out) {
  const TheoryInputs in = theory_inputs(ctx.config);
  if (in.state != GasState::elastic)
    throw std::invalid_argument("velocity_distribution compares with Maxwell-Boltzmann: elastic runs only");
  const Histograms h = histograms(ctx.results, series::component_histogram);
  const Window w = window(p, "tau", 0.0, tau_end(ctx.config));
  const double min_expected = p.number("min_expected", 5.0);
  const double min_separation = p.number("min_separation", 5.0);
  if (!ctx.config.sampling.histogram.scaled)
    throw std::invalid_argument("velocity_distribution needs scaled histograms (sampling.histogram.scaled = true)");
  const auto samples = window_indices(h.grid, w.from, w.to);
  if (samples.empty()) throw MissingData("no histogram in the window");
  for (std::size_t k = 1; k < samples.size(); ++k)
    if (h.grid[samples[k]] - h.grid[samples[k - 1]] < min_separation)
      throw std::invalid_argument(fmt::format(
          "histograms at tau {} and {} are closer than min_separation = {} collisions per particle: their counts are "
          "not independent",
          h.grid[samples[k - 1]], h.grid[samples[k]], min_separation));
  const std::size_t bins = h.edges.size() - 1;
  const double per_histogram = static_cast<double>(in.N) * in.gas.d;  // components per histogram
  const double total = per_histogram * static_cast<double>(samples.size() * h.realisations.size());
  std::vector<double> observed(bins, 0.0), expected(bins, 0.0);
  for (std::size_t b = 0; b < bins; ++b) {
    const double width = h.edges[b + 1] - h.edges[b];
    for (const auto& rec : h.density)
      for (auto s : samples) observed[b] += rec[s][b] * width * per_histogram;
    expected[b] = total * (microcanonical_component_cdf(h.edges[b + 1], in.gas.d, in.N) -
                           microcanonical_component_cdf(h.edges[b], in.gas.d, in.N));
  }
  // Cells with too few expected counts are pooled with everything outside the range into one.
  double chi2 = 0, rest_o = total, rest_e = total;
  std::size_t cells = 0;
  for (std::size_t b = 0; b < bins; ++b)
    if (expected[b] >= min_expected) {
      chi2 += (observed[b] - expected[b]) * (observed[b] - expected[b]) / expected[b];
      rest_o -= observed[b];
      rest_e -= expected[b];
      ++cells;
    }
  if (rest_e >= min_expected) {
    chi2 += (rest_o - rest_e) * (rest_o - rest_e) / rest_e;
    ++cells;
  }
  if (cells < 3) throw MissingData("velocity_distribution: fewer than 3 cells with enough expected counts");
  const double dof = static_cast<double>(cells - 1);
  Check c;
  c.name = ctx.name();
  c.observable = "chi^2/dof of the velocity-component histogram";
  c.estimator = fmt::format(
      "Pearson chi^2 of {} pooled counts ({} histograms x {} realisations x N d) in {} cells "
      "(expected >= {}; the rest pooled), dof = {}",
      total, samples.size(), h.realisations.size(), cells, min_expected, dof);
  c.measured = chi2 / dof;
  c.stderr_ = std::sqrt(2.0 / dof);
  c.distribution = Distribution::chi_squared;
  c.dof = dof;
  c.predicted = 1.0;
  c.prediction = fmt::format(
      "Maxwell-Boltzmann at fixed energy and momentum: c^2/n ~ Beta(1/2, (n-1)/2), n = d(N-1) = "
      "{} (exact for hard spheres; the Gaussian for N -> infinity)",
      velocity_degrees_of_freedom(in.gas.d, in.N));
  // Figure: pooled density with the exact marginal.
  Figure f;
  f.title = fmt::format("{}: velocity components", ctx.variant.name);
  f.xlabel = "c = v/sqrt(T/m)";
  f.ylabel = "probability density";
  f.yscale = "log";
  std::vector<double> x, y, e, ty;
  for (std::size_t b = 0; b < bins; ++b) {
    const double width = h.edges[b + 1] - h.edges[b];
    x.push_back(0.5 * (h.edges[b] + h.edges[b + 1]));
    y.push_back(observed[b] / (total * width));
    e.push_back(std::sqrt(std::max(expected[b], 1.0)) / (total * width));
    ty.push_back(expected[b] / (total * width));
  }
  f.series.push_back(points("simulation (pooled)", x, y, e));
  f.series.push_back(line("Maxwell-Boltzmann (N = " + std::to_string(in.N) + ")", x, ty));
  f.caption =
      "Pooled histogram of the scaled velocity components; error bars are the Poisson error of the expected "
      "count.";
  out.figures.push_back(std::move(f));
  out.checks.push_back(std::move(c));
}

// The kinds of this file, in the order of the reference (docs/validation.md, `haff validate --check-reference`).
std::vector<CheckKind> equilibrium_kinds() {
  return {
      {.kind = "energy_conservation",
       .observable = "max |T(tau)/T(0) - 1|",
       .estimator = "max |T(tau)/T(0) − 1| over samples and realisations (exact)",
       .prediction = "0 (r = 1; viscoelastic spheres only at `production.viscoelastic_b = 0`)",
       .parameters = {},
       .parameter_notes = "",
       .run = energy_conservation},
      {.kind = "collision_frequency",
       .observable = "omega/sqrt(T)",
       .estimator = "per realisation (tau_b − tau_a)/(t_b − t_a) over the window, over its mean sqrt(T)",
       .prediction = "Enskog omega_1 (1 − a2/16), chi of Carnahan–Starling/Henderson",
       .parameters = {"tau_from", "tau_to", "state", "approximation", "model"},
       .parameter_notes = "",
       .run = collision_frequency},
      {.kind = "pressure",
       .observable = "Z = p/(n T)",
       .estimator = "time-weighted mean of the pressure observer's interval Z = p/(n⟨T⟩)",
       .prediction = "1 + 2^(d−2)(1 + r) phi chi",
       .parameters = {"tau_from", "tau_to"},
       .parameter_notes = "",
       .run = pressure},
      {.kind = "a2",
       .observable = "a2",
       .estimator = "time average of a2",
       .prediction = "elastic: −2/(d(N−1) + 2) (exact, finite N); HCS or white-noise a2",
       .parameters = {"tau_from", "tau_to", "state", "approximation", "model"},
       .parameter_notes = "",
       .run = a2},
      {.kind = "velocity_distribution",
       .observable = "chi^2/dof of the component histogram",
       .estimator = "Pearson chi²/dof of the pooled component histogram (chi-squared)",
       .prediction = "exact finite-N Maxwell–Boltzmann marginal, c²/n ~ Beta(1/2, (n−1)/2)",
       .parameters = {"tau_from", "tau_to", "min_expected", "min_separation"},
       .parameter_notes = "",
       .run = velocity_distribution},
  };
}

}  // namespace haff::validation::checks
