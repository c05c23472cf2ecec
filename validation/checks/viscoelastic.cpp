// Check kinds of viscoelastic spheres against the Brilliantov-Poeschel moment equations for T and
// a2 (theory/viscoelastic.hpp, CVODE): the cooling exponent d ln T/d ln t of free cooling (with
// Haff's -2 and the asymptotic -5/3 for reference), the steady temperature under white noise, and
// a2 in either state.
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "theory/heating.hpp"
#include "theory/viscoelastic.hpp"
#include "validation/checks/helpers.hpp"
#include "validation/checks/kinds.hpp"
#include "validation/finite_size.hpp"

namespace haff::validation::checks {

namespace {
// The theory's model of the configured gas; throws unless the rule is viscoelastic with b > 0.
theory::ViscoelasticModel viscoelastic_model(const md::config::RunConfig& c, const char* kind) {
  if (c.production.rule != md::config::CollisionRule::named("viscoelastic") || !c.production.viscoelastic_b ||
      !(*c.production.viscoelastic_b > 0.0))
    throw std::invalid_argument(
        fmt::format("{} applies to production.rule = \"viscoelastic\" with production.viscoelastic_b > 0", kind));
  const TheoryInputs in = theory_inputs(c);
  theory::ViscoelasticModel model;
  model.gas = in.gas;
  model.b = *c.production.viscoelastic_b;
  model.heating = in.heated() ? theory::heating_rate(in.heating, in.gas.mass) : 0.0;
  return model;
}
}  // namespace

// Per realisation: the least-squares slope of ln T against ln t over the tau window; predicted: the
// same fit to the theory's T at the ensemble-mean times of the window's samples (T0 the
// equilibrated temperature, a2 = 0 at the start of production).
void viscoelastic_cooling_exponent(const CheckContext& ctx, Params& p, CheckOutput& out) {
  const auto& config = ctx.config;
  const theory::ViscoelasticModel model = viscoelastic_model(config, "viscoelastic_cooling_exponent");
  if (config.thermostat.kind != md::config::ThermostatKind::named("none"))
    throw std::invalid_argument("viscoelastic_cooling_exponent applies to free cooling (thermostat.kind = \"none\")");
  const Window w = window(p, "tau", 10.0, tau_end(config));
  if (ctx.synthetic) {
    // The synthetic draw follows the constant-r theory, which has no viscoelastic cooling.
    out.checks.push_back(skipped_check(ctx.name(), ctx.variant.name, "d ln T / d ln t",
                                       "synthetic results follow the constant-r theory"));
    return;
  }
  const TheoryInputs in = theory_inputs(config);
  const Curves T = one_time(ctx.results, series::temperature);
  const auto idx = window_indices(T.grid, w.from, w.to);
  auto x = T.other, y = T.value;
  for (auto& row : x)
    for (auto& v : row) v = v > 0 ? std::log(v) : std::numeric_limits<double>::quiet_NaN();
  for (auto& row : y)
    for (auto& v : row) v = v > 0 ? std::log(v) : std::numeric_limits<double>::quiet_NaN();
  const auto slopes = per_realisation_slopes(x, y, idx, uniform_weights(idx.size()));

  const auto t_mean = T.other_mean();
  std::vector<double> times{0.0};
  for (std::size_t i : idx) times.push_back(t_mean[i]);
  const auto h = theory::integrate_viscoelastic(model, in.T0, 0.0, times);
  std::vector<double> lt, lT;
  for (std::size_t k = 1; k < h.t.size(); ++k) lt.push_back(std::log(h.t[k])), lT.push_back(std::log(h.T[k]));

  Check c;
  c.name = ctx.name();
  c.observable = "d ln T / d ln t";
  c.estimator =
      fmt::format("per realisation: least-squares slope of ln T against ln t over tau in [{}, {}] ({} points)", w.from,
                  w.to, idx.size());
  fill(c, mean_over_realisations(slopes));
  c.predicted = fit_line(lt, lT, uniform_weights(lt.size())).slope;
  c.prediction = fmt::format(
      "the same fit to T(t) of the Brilliantov-Poeschel moment equations for T and a2 (PRE 61, 5573 (2000); "
      "first Sonine order, linear in a2; exact contact-ODE restitution, b = {}), integrated by CVODE from T0 = {:.6g}, "
      "a2 = 0; the asymptote is -5/3, Haff's law (constant r) gives -2",
      model.b, in.T0);

  Figure f;
  f.title = fmt::format("{}: T(t) of viscoelastic spheres", ctx.variant.name);
  f.xlabel = "t";
  f.ylabel = "T / T0";
  f.xscale = "log";
  f.yscale = "log";
  auto mean = T.mean(), err = T.error();
  std::vector<double> ts, Ts, Es;
  for (std::size_t i = 0; i < mean.size(); ++i) {
    if (!(t_mean[i] > 0.0)) continue;
    ts.push_back(t_mean[i]);
    Ts.push_back(mean[i] / in.T0);
    Es.push_back(err[i] / in.T0);
  }
  f.series.push_back(points("simulation", ts, Ts, Es));
  if (!ts.empty()) {
    std::vector<double> grid{0.0};
    for (double t : ts) grid.push_back(t);
    const auto full = theory::integrate_viscoelastic(model, in.T0, 0.0, grid);
    std::vector<double> th, haff, five_thirds;
    const double t_ref = ts.back(), T_ref = full.T.back() / in.T0;
    for (std::size_t k = 1; k < full.t.size(); ++k) {
      th.push_back(full.T[k] / in.T0);
      haff.push_back(T_ref * std::pow(full.t[k] / t_ref, -2.0));
      five_thirds.push_back(T_ref * std::pow(full.t[k] / t_ref, -5.0 / 3.0));
    }
    f.series.push_back(line("theory (CVODE)", ts, th));
    f.series.push_back(line("Haff t^-2", ts, haff, PlotStyle::dashed));
    f.series.push_back(line("t^-5/3", ts, five_thirds, PlotStyle::dashed));
  }
  f.caption =
      "Ensemble mean temperature against the mean time, with the moment-equation theory; the t^-2 and t^-5/3 lines "
      "pass through the theory at the last time.";
  out.figures.push_back(std::move(f));
  out.checks.push_back(std::move(c));
}

// Time average of T over a tau window in the white-noise steady state against the fixed point of
// the moment equations (both the T and the a2 rate vanish). Computed term "finite_n" as for
// steady_temperature: the tau-clock average of a T fluctuating by O(N^-1/2) is biased by about T/(dN).
void viscoelastic_steady_temperature(const CheckContext& ctx, Params& p, CheckOutput& out) {
  const theory::ViscoelasticModel model = viscoelastic_model(ctx.config, "viscoelastic_steady_temperature");
  if (!(model.heating > 0.0)) throw std::invalid_argument("viscoelastic_steady_temperature needs a thermostat");
  const Window w = window(p, "tau", p.number("tau_from"), tau_end(ctx.config));
  const auto terms = requested_terms(p, {"finite_n"});
  if (ctx.synthetic) {
    out.checks.push_back(skipped_check(ctx.name(), ctx.variant.name, "steady temperature Ts",
                                       "synthetic results follow the constant-r theory"));
    return;
  }
  const TheoryInputs in = theory_inputs(ctx.config);
  const Curves T = one_time(ctx.results, series::temperature);
  const auto idx = window_indices(T.grid, w.from, w.to);
  if (idx.empty()) throw MissingData("viscoelastic_steady_temperature: no sample in the window");
  const auto ss = theory::viscoelastic_steady_state(model);
  Check c;
  c.name = ctx.name();
  c.observable = "steady temperature Ts";
  c.estimator = fmt::format("T averaged over the tau samples in [{}, {}]", w.from, w.to);
  fill(c, time_average(T, idx));
  c.predicted = ss.T;
  c.prediction = fmt::format(
      "the fixed point of the Brilliantov-Poeschel moment equations for T and a2 under white noise (first Sonine "
      "order, linear in a2; exact contact-ODE restitution, b = {}): H = m A s^2 (1 - 1/N) = {:.6g} balances the "
      "cooling at delta = b (2Ts/m)^(1/10) = {:.4g}, a2 = {:.4g}",
      model.b, model.heating, ss.delta, ss.a2);
  for (const auto& t : terms)
    if (t == "finite_n") c.model.push_back(finite_n_temperature_term(ss.T, in.gas.d, in.N));
  Figure f =
      steady_temperature_figure(fmt::format("{}: T(tau) of heated viscoelastic spheres", ctx.variant.name), T, w.from);
  f.series.push_back(line("Ts (moment equations)", {T.grid.front(), T.grid.back()}, {ss.T, ss.T}));
  out.figures.push_back(std::move(f));
  out.checks.push_back(std::move(c));
}

// Time average of a2 over a tau window against the moment equations: the steady a2 under white
// noise, or in free cooling the mean of a2(t) (integrated from T0 and a2 = 0 at the start of
// production) at the ensemble-mean times of the window's samples. Both carry the finite-N bias
// -2/(d(N-1) + 2) of the snapshot estimator at zero total momentum (as the kind a2 does).
void viscoelastic_a2(const CheckContext& ctx, Params& p, CheckOutput& out) {
  const theory::ViscoelasticModel model = viscoelastic_model(ctx.config, "viscoelastic_a2");
  const Window w = window(p, "tau", p.number("tau_from"), tau_end(ctx.config));
  if (ctx.synthetic) {
    out.checks.push_back(
        skipped_check(ctx.name(), ctx.variant.name, "a2", "synthetic results follow the constant-r theory"));
    return;
  }
  const TheoryInputs in = theory_inputs(ctx.config);
  const Curves a = one_time(ctx.results, series::velocity_moments, series::moment_a2);
  const auto idx = window_indices(a.grid, w.from, w.to);
  if (idx.empty()) throw MissingData("viscoelastic_a2: no sample in the window");
  const double bias = microcanonical_a2(in.gas.d, in.N);
  const bool heated = model.heating > 0.0;
  std::vector<double> theory_t, theory_a2;  // for the figure
  double predicted = 0.0;
  std::string source;
  if (heated) {
    const auto ss = theory::viscoelastic_steady_state(model);
    predicted = ss.a2;
    source =
        fmt::format("the steady a2 = {:.5g} under white noise (Ts = {:.5g}, delta = {:.4g})", ss.a2, ss.T, ss.delta);
  } else {
    const auto t_mean = a.other_mean();
    std::vector<double> times{0.0};
    for (std::size_t i = 0; i < t_mean.size(); ++i)
      if (t_mean[i] > times.back()) times.push_back(t_mean[i]);
    const auto h = theory::integrate_viscoelastic(model, in.T0, 0.0, times);
    theory_t = h.t;
    theory_a2 = h.a2;
    std::vector<double> at_window{0.0};
    for (std::size_t i : idx) at_window.push_back(t_mean[i]);
    const auto hw = theory::integrate_viscoelastic(model, in.T0, 0.0, at_window);
    for (std::size_t k = 1; k < hw.a2.size(); ++k) predicted += hw.a2[k];
    predicted /= static_cast<double>(hw.a2.size() - 1);
    source = fmt::format(
        "the mean of a2(t) of free cooling, integrated by CVODE from T0 = {:.6g} and a2 = 0, at the "
        "ensemble-mean times of the {} samples ({:.4g})",
        in.T0, idx.size(), predicted);
  }
  Check c;
  c.name = ctx.name();
  c.observable = "a2 = d/(d+2) <c^4>/<c^2>^2 - 1";
  c.estimator = fmt::format("tau in [{}, {}]", w.from, w.to);
  fill(c, time_average(a, idx));
  c.predicted = predicted + bias;
  c.prediction = fmt::format(
      "{} of the Brilliantov-Poeschel moment equations (first Sonine order, linear in a2; exact contact-ODE "
      "restitution, b = {}), plus the finite-N bias {:.3g} of the snapshot estimator",
      source, model.b, bias);
  Figure f;
  f.title = fmt::format("{}: a2 of viscoelastic spheres", ctx.variant.name);
  f.xlabel = "tau (collisions per particle)";
  f.ylabel = "a2";
  f.xscale = "symlog";
  f.series.push_back(points("simulation", a.grid, a.mean(), a.error()));
  if (heated) {
    f.series.push_back(line("steady a2 + bias", {a.grid.front(), a.grid.back()}, {c.predicted, c.predicted}));
  } else {
    // The theory against tau: its own tau(t) is not the simulation's, so plot it at the samples'
    // tau by matching the ensemble-mean times.
    const auto t_mean = a.other_mean();
    std::vector<double> taus, values;
    std::size_t k = 0;
    for (std::size_t i = 0; i < t_mean.size(); ++i) {
      while (k + 1 < theory_t.size() && theory_t[k] < t_mean[i]) ++k;
      if (k < theory_t.size() && theory_t[k] == t_mean[i])
        taus.push_back(a.grid[i]), values.push_back(theory_a2[k] + bias);
    }
    f.series.push_back(line("moment equations + bias", taus, values));
  }
  f.vlines = {w.from};
  f.caption = "Ensemble mean of a2 with its standard error against the moment equations; the marker starts the window.";
  out.figures.push_back(std::move(f));
  out.checks.push_back(std::move(c));
}

// The kinds of this file, in the order of the reference (docs/validation.md, `haff validate --check-reference`).
std::vector<CheckKind> viscoelastic_kinds() {
  return {
      {.kind = "viscoelastic_cooling_exponent",
       .observable = "d ln T / d ln t",
       .estimator = "per-realisation LS slope of ln T against ln t (its own t) over a tau window",
       .prediction = "the same fit to T(t) of the viscoelastic moment equations (theory/viscoelastic, CVODE, a2 from "
                     "0), at the ensemble-mean times; free cooling with `production.rule = \"viscoelastic\"` only; "
                     "skipped on synthetic results",
       .parameters = {"tau_from", "tau_to"},
       .parameter_notes = "",
       .run = viscoelastic_cooling_exponent},
      {.kind = "viscoelastic_steady_temperature",
       .observable = "Ts",
       .estimator = "time average of T over the tau window (white noise)",
       .prediction = "Ts of the fixed point of the viscoelastic moment equations (both rates vanish; "
                     "theory/viscoelastic, `viscoelastic_steady_state`); `production.rule = \"viscoelastic\"` with b > "
                     "0 only; computed term `finite_n` as for `steady_temperature`; skipped on synthetic results",
       .parameters = {"tau_from", "tau_to", "model"},
       .parameter_notes = "",
       .run = viscoelastic_steady_temperature},
      {.kind = "viscoelastic_a2",
       .observable = "a2",
       .estimator = "time average of a2 over the tau window",
       .prediction = "white noise: the fixed point's a2; free cooling: the mean of a2(t) of the moment equations "
                     "(CVODE, a2 = 0 at the start of production) at the ensemble-mean times of the window's samples; "
                     "both plus the snapshot's finite-N bias −2/(d(N−1) + 2); skipped on synthetic results",
       .parameters = {"tau_from", "tau_to"},
       .parameter_notes = "",
       .run = viscoelastic_a2},
  };
}

}  // namespace haff::validation::checks
