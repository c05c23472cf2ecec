// Check kinds of the velocity field: the structure factors of the smallest |k| shells against
// linear fluctuating hydrodynamics (theory/structure.hpp), and their growth in free cooling from
// the shear mode.
#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "theory/structure.hpp"
#include "validation/checks/helpers.hpp"
#include "validation/checks/kinds.hpp"

namespace haff::validation::checks {

namespace {

struct Quantity {
  std::size_t component;
  const char* label;
};

Quantity quantity_param(Params& p) {
  const std::string q = p.text("quantity", "S_perp");
  if (q == "S_perp") return {series::structure_S_perp_over_T, "m S_perp / T"};
  if (q == "S_par") return {series::structure_S_par_over_T, "m S_par / T"};
  if (q == "S") return {series::structure_S, "S"};
  throw std::invalid_argument(p.where() + ": quantity must be \"S_perp\", \"S_par\" or \"S\", not \"" + q + "\"");
}

std::vector<std::size_t> shells_param(Params& p, std::size_t available) {
  std::vector<std::size_t> out;
  for (double s : p.numbers("shells", std::vector<double>{0, 1, 2})) {
    if (!(s >= 0.0) || s != std::floor(s) || s >= static_cast<double>(available))
      throw std::invalid_argument(
          fmt::format("{}: shells must be indices below the {} shells of the run, got {}", p.where(), available, s));
    out.push_back(static_cast<std::size_t>(s));
  }
  return out;
}

// Synthetic results (validation/synthetic.cpp) draw no velocity field: a structure check on them is
// skipped, not failed. True when it was.
bool skipped_without_field(const CheckContext& ctx, CheckOutput& out) {
  const bool has_field = std::any_of(ctx.results.observables.begin(), ctx.results.observables.end(),
                                     [](const auto& s) { return s.name == series::structure_factor; });
  if (!ctx.synthetic || has_field) return false;
  out.checks.push_back(skipped_check(ctx.name(), ctx.variant.name, std::string(series::structure_factor),
                                     "synthetic results carry no velocity field"));
  return true;
}

}  // namespace

// The time average of S, m S_par/T or m S_perp/T at chosen shells in a steady state, one check
// per shell, against the heated gas's fluctuating hydrodynamics (elastic: exactly 1, or S_eq).
void velocity_structure(const CheckContext& ctx, Params& p, CheckOutput& out) {
  if (skipped_without_field(ctx, out)) {
    // The parameters are read all the same, so that a misspelt one is still reported.
    (void)quantity_param(p);
    (void)shells_param(p, std::numeric_limits<std::size_t>::max());
    (void)window(p, "tau", p.number("tau_from", 0.0), tau_end(ctx.config));
    (void)p.text("approximation", "linear");
    return;
  }
  const TheoryInputs in = theory_inputs(ctx.config);
  if (in.r < 1.0 && !in.heated())
    throw std::invalid_argument("velocity_structure applies to steady states (elastic, or heated with r < 1)");
  const auto k = one_time_constant(ctx.results, series::structure_factor, series::structure_k);
  const Quantity q = quantity_param(p);
  const auto shells = shells_param(p, k.size());
  const Window w = window(p, "tau", p.number("tau_from", 0.0), tau_end(ctx.config));
  const auto approx = parse_approximation(p.text("approximation", "linear"));
  const theory::HeatedStructure theory = theory::heated_structure(in.gas, in.r, in.heating, k, approx);
  const auto& predicted = q.component == series::structure_S_perp_over_T  ? theory.S_perp
                          : q.component == series::structure_S_par_over_T ? theory.S_par
                                                                          : theory.S;
  Figure f;
  f.title = fmt::format("{}: {} against k", ctx.variant.name, q.label);
  f.xlabel = "k (1/sigma)";
  f.ylabel = q.label;
  f.xscale = "log";
  std::vector<double> measured(k.size()), errors(k.size());
  for (std::size_t s = 0; s < k.size(); ++s) {
    const Curves c = one_time(ctx.results, series::structure_factor, s * series::structure_values + q.component);
    const Estimate e = time_average(c, window_indices(c.grid, w.from, w.to));
    measured[s] = e.value;
    errors[s] = e.stderr_;
    if (std::find(shells.begin(), shells.end(), s) == shells.end()) continue;
    Check check;
    check.name = ctx.name(fmt::format("shell={}", s));
    check.observable = fmt::format("{} at k = {:.5g} (shell {})", q.label, k[s], s);
    check.estimator =
        fmt::format("time average over tau in [{}, {}] of the shell's mean over its wave vectors", w.from, w.to);
    fill(check, e);
    check.predicted = predicted[s];
    check.prediction =
        in.r < 1.0
            ? fmt::format(
                  "linear fluctuating hydrodynamics of the white-noise-heated gas (van Noije, Ernst, Trizac & "
                  "Pagonabarraga 1999), xi_perp = {:.4g}, xi_par = {:.4g}; Enskog-level kinetic transport (Garzo & "
                  "Montanero 2002); docs/theory.md section 11",
                  theory.xi_perp, theory.xi_par)
            : (q.component == series::structure_S ? std::string("equilibrium S(k) to first order in density")
                                                  : std::string("1: in equilibrium velocities are independent of "
                                                                "positions and of each other"));
    out.checks.push_back(std::move(check));
  }
  f.series.push_back(points("simulation", k, measured, errors));
  f.series.push_back(line("fluctuating hydrodynamics", k, predicted));
  f.caption = "Time-averaged structure factor per shell with its standard error over realisations.";
  out.figures.push_back(std::move(f));
}

// Free cooling below L_c: the ensemble mean m S_perp/T at chosen tau for one shell against the
// shear mode's X(tau) = X_inf + (1 - X_inf) exp(2 lambda_perp tau / c), one check per tau.
void cooling_structure(const CheckContext& ctx, Params& p, CheckOutput& out) {
  if (skipped_without_field(ctx, out)) {
    (void)shells_param(p, std::numeric_limits<std::size_t>::max());
    (void)p.numbers("taus");
    (void)p.text("approximation", "linear");
    return;
  }
  const TheoryInputs in = theory_inputs(ctx.config);
  if (in.heated() || in.r >= 1.0) throw std::invalid_argument("cooling_structure applies to free cooling (r < 1)");
  const auto k = one_time_constant(ctx.results, series::structure_factor, series::structure_k);
  const auto shells = shells_param(p, k.size());
  const auto taus = p.numbers("taus");
  const auto approx = parse_approximation(p.text("approximation", "linear"));
  for (std::size_t s : shells) {
    const Curves c =
        one_time(ctx.results, series::structure_factor, s * series::structure_values + series::structure_S_perp_over_T);
    const auto X = theory::cooling_transverse_structure(in.gas, in.r, k[s], taus, approx);
    for (std::size_t t = 0; t < taus.size(); ++t) {
      const std::size_t i = c.index_of(taus[t]);
      std::vector<double> values;
      for (const auto& row : c.value) values.push_back(row[i]);
      Check check;
      check.name = ctx.name(fmt::format("shell={}/tau={:g}", s, taus[t]));
      check.observable = fmt::format("m S_perp / T at k = {:.5g} (shell {}), tau = {:g}", k[s], s, taus[t]);
      check.estimator = "ensemble mean at the sample";
      fill(check, mean_over_realisations(values));
      check.predicted = X[t];
      check.prediction = fmt::format(
          "linear shear mode of the HCS with internal noise (van Noije, Ernst, Brito & Orza 1997): growth rate {:+.4g} "
          "per collision from theory/stability",
          theory::cooling_transverse_rate(in.gas, in.r, k[s], approx));
      out.checks.push_back(std::move(check));
    }
    Figure f;
    f.title = fmt::format("{}: m S_perp/T at k = {:.4g} in free cooling", ctx.variant.name, k[s]);
    f.xlabel = "tau (collisions per particle)";
    f.ylabel = "m S_perp / T";
    f.series.push_back(points("simulation", c.grid, c.mean(), c.error()));
    f.series.push_back(
        line("shear mode", c.grid, theory::cooling_transverse_structure(in.gas, in.r, k[s], c.grid, approx)));
    f.vlines = taus;
    f.caption = "Ensemble mean with its standard error; markers at the checked tau.";
    out.figures.push_back(std::move(f));
  }
}

// The kinds of this file, in the order of the reference (docs/validation.md, `haff validate --check-reference`).
std::vector<CheckKind> structure_kinds() {
  return {
      {.kind = "velocity_structure",
       .observable = "S, m S_par/T or m S_perp/T per |k| shell",
       .estimator = "time average over a tau window of m S_perp/T, m S_par/T or S (`quantity`) at chosen shells of "
                    "`structure_factor` (one check per shell), mean over realisations",
       .prediction = "linear fluctuating hydrodynamics of the heated gas at the shell's |k| (theory/structure); 1 "
                     "(velocities) or the second-virial S_eq(k) when elastic",
       .parameters = {"quantity", "shells", "tau_from", "tau_to", "approximation"},
       .parameter_notes = "",
       .run = velocity_structure},
      {.kind = "cooling_structure",
       .observable = "m S_perp/T(tau) per |k| shell in free cooling",
       .estimator = "ensemble mean m S_perp/T at each of `taus` for chosen shells (one check each)",
       .prediction =
           "X(tau) of the HCS shear mode with internal noise (theory/structure, eigenvalue from theory/stability)",
       .parameters = {"shells", "taus", "approximation"},
       .parameter_notes = "",
       .run = cooling_structure},
  };
}

}  // namespace haff::validation::checks
