// Check kinds of the temperature: the heated steady state, and T(tau) along a transient against
// the temperature ODE.
#include <cmath>

#include <fmt/format.h>

#include "theory/steady_state.hpp"
#include "validation/checks/helpers.hpp"
#include "validation/checks/kinds.hpp"

namespace haff::validation::checks {

// Time-averaged T in the white-noise steady state against Ts of the energy balance H = zeta(Ts) Ts.
void steady_temperature(const CheckContext& ctx, Params& p, CheckOutput& out) {
  const TheoryInputs in = theory_inputs(ctx.config);
  if (!in.heated() || in.r >= 1.0) throw std::invalid_argument("steady_temperature needs a thermostat and r < 1");
  const Curves T = one_time(ctx.results, series::temperature);
  const Window w = window(p, "tau", p.number("tau_from"), tau_end(ctx.config));
  const auto approx = parse_approximation(p.text("approximation", "linear"));
  const auto terms = requested_terms(p, {"sonine", "nonlinear", "finite_n"});
  const auto idx = window_indices(T.grid, w.from, w.to);
  const Prediction predict = [&](theory::SonineApproximation a, theory::VacfSonineClosure) {
    return theory::steady_state(in.gas, in.r, in.heating, a).Ts;
  };
  const auto ss = theory::steady_state(in.gas, in.r, in.heating, approx);
  Check c;
  c.name = ctx.name();
  c.observable = "steady temperature Ts";
  c.estimator = fmt::format("T averaged over the tau samples in [{}, {}]", w.from, w.to);
  fill(c, time_average(T, idx));
  c.predicted = ss.Ts;
  c.prediction = fmt::format(
      "H = zeta(Ts) Ts with H = m A s^2 (1 - 1/N) = {:.6g}, a2 = {:.6g} of the white-noise state "
      "(GSL Brent root; van Noije & Ernst 1998; Williams & MacKintosh 1996)",
      ss.heating_rate, ss.a2);
  add_computed_terms(
      c,
      [&] {
        std::vector<std::string> sonine_terms;
        for (const auto& t : terms)
          if (t != "finite_n") sonine_terms.push_back(t);
        return sonine_terms;
      }(),
      predict, approx, theory::VacfSonineClosure::standard);
  for (const auto& t : terms)
    if (t == "finite_n") c.model.push_back(finite_n_temperature_term(ss.Ts, in.gas.d, in.N));
  Figure f = steady_temperature_figure(fmt::format("{}: T(tau)", ctx.variant.name), T, w.from);
  const auto h = temperature_history(in, GasState::white_noise, approx, T.grid, true);
  f.series.push_back(line("temperature ODE (a2 relaxing)", T.grid, h.T, PlotStyle::dashed));
  f.series.push_back(line("Ts", {T.grid.front(), T.grid.back()}, {ss.Ts, ss.Ts}));
  out.figures.push_back(std::move(f));
  out.checks.push_back(std::move(c));
}

// The ensemble-mean T at chosen tau against the temperature ODE (CVODE), one check per tau.
void temperature_curve(const CheckContext& ctx, Params& p, CheckOutput& out) {
  const TheoryInputs in = theory_inputs(ctx.config);
  const Curves T = one_time(ctx.results, series::temperature);
  const auto taus = p.numbers("taus");
  const std::string a2 = p.text("a2", "ode");
  if (a2 != "ode" && a2 != "state") throw std::invalid_argument(p.where() + ": a2 must be \"ode\" or \"state\"");
  const bool relaxing = a2 == "ode";
  const auto approx = parse_approximation(p.text("approximation", "linear"));
  const auto terms = requested_terms(p, {"sonine", "nonlinear"});
  const GasState state = in.state;
  const auto err = T.error();
  const auto mean = T.mean();
  for (double tau : taus) {
    const auto i = T.index_of(tau);
    const Prediction predict = [&](theory::SonineApproximation a, theory::VacfSonineClosure) {
      return temperature_history(in, state, a, {tau}, relaxing).T.front();
    };
    std::vector<double> values;
    for (const auto& row : T.value) values.push_back(row[i]);
    Check c;
    c.name = ctx.name(fmt::format("tau={:g}", tau));
    c.observable = fmt::format("T(tau = {:g})", tau);
    c.estimator = "ensemble mean at the sample";
    fill(c, mean_over_realisations(values));
    c.predicted = predict(approx, theory::VacfSonineClosure::standard);
    c.prediction = fmt::format(
        "temperature ODE dT/dt = -c(a2) T^(3/2) + H, dtau/dt = w(a2) sqrt(T) (CVODE) from T0 = {}, "
        "a2 {}",
        in.T0, relaxing ? "relaxing from 0 by its moment equation" : "of the stationary state");
    add_computed_terms(c, terms, predict, approx, theory::VacfSonineClosure::standard);
    out.checks.push_back(std::move(c));
  }
  Figure f;
  f.title = fmt::format("{}: T(tau) against the temperature ODE", ctx.variant.name);
  f.xlabel = "tau (collisions per particle)";
  f.ylabel = "T";
  f.xscale = "symlog";
  f.yscale = "log";
  f.series.push_back(points("simulation", T.grid, mean, err));
  const auto h = temperature_history(in, state, approx, T.grid, relaxing);
  f.series.push_back(line("ODE", T.grid, h.T));
  const auto h0 = temperature_history(in, state, theory::SonineApproximation::maxwellian, T.grid, false);
  f.series.push_back(line("ODE, a2 = 0", T.grid, h0.T, PlotStyle::dashed));
  f.vlines = taus;
  f.caption = "Ensemble mean T with its standard error; markers at the checked tau.";
  out.figures.push_back(std::move(f));
}

// The kinds of this file, in the order of the reference (docs/validation.md, `haff validate --check-reference`).
std::vector<CheckKind> heated_kinds() {
  return {
      {.kind = "steady_temperature",
       .observable = "Ts",
       .estimator = "time average of T after `tau_from`",
       .prediction = "Ts of H = zeta(Ts) Ts (GSL Brent)",
       .parameters = {"tau_from", "tau_to", "approximation", "model"},
       .parameter_notes = "`model` offers `finite_n` too",
       .run = steady_temperature},
      {.kind = "temperature_history",
       .observable = "T(tau)",
       .estimator = "ensemble mean T at each of `taus` (one check each)",
       .prediction = "the temperature ODE (CVODE), a2 relaxing from 0 (`a2 = \"ode\"`)",
       .parameters = {"taus", "a2", "approximation", "model"},
       .parameter_notes = "",
       .run = temperature_curve},
  };
}

}  // namespace haff::validation::checks
