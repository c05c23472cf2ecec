// Check kinds of rough spheres (production.rule = "rough"): the ratio T_rot / T_tr of the
// homogeneous cooling state, of the white-noise steady state (kicks on the translational
// velocities only) and of elastic rough spheres (equipartition), the cooling rate per collision,
// and the conservation of translational plus rotational energy at r = beta = 1. Theory:
// theory/rough_spheres.hpp (Huthmann & Zippelius, PRE 56, R6275 (1997); Luding et al., PRE 58,
// 3416 (1998)), at the level of Maxwellian translational and rotational velocities.
#include <cmath>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "theory/heating.hpp"
#include "theory/rough_spheres.hpp"
#include "validation/checks/helpers.hpp"
#include "validation/checks/kinds.hpp"

namespace haff::validation::checks {

namespace {

theory::RoughParameters rough_parameters(const md::config::RunConfig& c, const char* kind) {
  if (c.production.rule != md::config::CollisionRule::named("rough") || !c.production.beta)
    throw std::invalid_argument(fmt::format("{} applies to production.rule = \"rough\"", kind));
  theory::RoughParameters p;
  p.d = static_cast<int>(c.system.d);
  p.r = c.production.r;
  p.beta = *c.production.beta;
  p.q = c.system.inertia_q.value_or(0.4);
  return p;
}

bool heated(const md::config::RunConfig& c) {
  return c.thermostat.kind != md::config::ThermostatKind::named("none");
}

// T_tr and T_rot per realisation on the same grid.
struct RoughCurves {
  Curves T_tr, T_rot;
};
RoughCurves rough_curves(const CheckContext& ctx) {
  RoughCurves c{one_time(ctx.results, series::temperature), one_time(ctx.results, series::rotational_temperature)};
  if (c.T_tr.grid != c.T_rot.grid || c.T_tr.count() != c.T_rot.count())
    throw MissingData("temperature and rotational_temperature are not sampled at the same points");
  return c;
}

// The theory's T_tr(tau), T_rot(tau) from the state production starts in (the smooth elastic
// equilibration leaves T0 and no spin).
theory::RoughHistory theory_history(const CheckContext& ctx, const theory::RoughParameters& p,
                                    const std::vector<double>& taus) {
  const TheoryInputs in = theory_inputs(ctx.config);
  const double H = heated(ctx.config) ? theory::heating_rate(in.heating, in.gas.mass) : 0.0;
  return theory::integrate_rough(p, in.gas, in.T0, 0.0, taus, H);
}

Figure temperatures_figure(const CheckContext& ctx, const RoughCurves& c, const theory::RoughParameters& p,
                           double from) {
  Figure f;
  f.title = fmt::format("{}: T_tr and T_rot of rough particles", ctx.variant.name);
  f.xlabel = "tau (collisions per particle)";
  f.ylabel = "T";
  f.xscale = "symlog";
  f.yscale = "log";
  f.series.push_back(points("T_tr", c.T_tr.grid, c.T_tr.mean(), c.T_tr.error()));
  f.series.push_back(points("T_rot", c.T_rot.grid, c.T_rot.mean(), c.T_rot.error()));
  std::vector<double> taus;
  for (double t : c.T_tr.grid)
    if (t >= 0.0 && (taus.empty() || t > taus.back())) taus.push_back(t);
  if (!taus.empty()) {
    const auto h = theory_history(ctx, p, taus);
    f.series.push_back(line("T_tr, theory (CVODE)", h.tau, h.T_tr));
    std::vector<double> tau_rot, T_rot;
    for (std::size_t k = 0; k < h.tau.size(); ++k)
      if (h.T_rot[k] > 0.0) tau_rot.push_back(h.tau[k]), T_rot.push_back(h.T_rot[k]);
    f.series.push_back(line("T_rot, theory (CVODE)", tau_rot, T_rot, PlotStyle::dashed));
  }
  f.vlines = {from};
  f.caption = fmt::format(
      "Ensemble means with their standard errors against the energy balances at the Maxwellian level (r = {}, beta "
      "= {}, q = {}); the marker starts the window of the checks.",
      p.r, p.beta, p.q);
  return f;
}

}  // namespace

// Per realisation: the mean of T_rot/T_tr over the samples of a tau window; predicted: the
// homogeneous cooling state's ratio (free cooling), q (1 + beta)/(1 + 2q - beta) (white noise on
// the translational velocities), or 1 (r = beta = 1: equipartition).
void rough_temperature_ratio(const CheckContext& ctx, Params& p, CheckOutput& out) {
  const theory::RoughParameters rp = rough_parameters(ctx.config, "rough_temperature_ratio");
  const bool elastic = rp.r == 1.0 && rp.beta == 1.0 && !heated(ctx.config);
  const Window w = window(p, "tau", p.number("tau_from"), tau_end(ctx.config));
  if (ctx.synthetic) {
    out.checks.push_back(skipped_check(ctx.name(), ctx.variant.name, "T_rot / T_tr",
                                       "synthetic results have no rotational temperature"));
    return;
  }
  const RoughCurves c = rough_curves(ctx);
  const auto idx = window_indices(c.T_tr.grid, w.from, w.to);
  if (idx.empty()) throw MissingData("rough_temperature_ratio: no sample in the window");
  std::vector<double> values;
  for (std::size_t r = 0; r < c.T_tr.count(); ++r) {
    double s = 0.0;
    for (std::size_t i : idx) s += c.T_rot.value[r][i] / c.T_tr.value[r][i];
    values.push_back(s / static_cast<double>(idx.size()));
  }
  Check k;
  k.name = ctx.name();
  k.observable = "T_rot / T_tr";
  k.estimator = fmt::format("per realisation: mean of T_rot/T_tr over the {} samples with tau in [{}, {}]", idx.size(),
                            w.from, w.to);
  fill(k, mean_over_realisations(values));
  if (elastic) {
    k.predicted = 1.0;
    k.prediction = "1: r = beta = 1 conserves energy, and equilibrium shares it equally among the degrees of freedom";
  } else if (heated(ctx.config)) {
    k.predicted = theory::rough_heated_ratio(rp);
    k.prediction = fmt::format(
        "q (1 + beta)/(1 + 2q - beta) = {:.6g}: the spins' energy balance under white noise on the translational "
        "velocities (theory/rough_spheres, Maxwellian level; independent of r and d)",
        k.predicted);
  } else {
    k.predicted = theory::rough_cooling_state(rp).ratio;
    k.prediction = fmt::format(
        "{:.6g}: the homogeneous cooling state's ratio, the slow eigenvector of the energy balances at the "
        "Maxwellian level (Huthmann & Zippelius 1997; Luding et al. 1998; theory/rough_spheres)",
        k.predicted);
  }
  out.figures.push_back(temperatures_figure(ctx, c, rp, w.from));
  out.checks.push_back(std::move(k));
}

// Per realisation: the least-squares slope of ln T_tr against tau over a window; predicted: minus
// the cooling rate per collision of the homogeneous cooling state.
void rough_cooling_rate(const CheckContext& ctx, Params& p, CheckOutput& out) {
  const theory::RoughParameters rp = rough_parameters(ctx.config, "rough_cooling_rate");
  if (heated(ctx.config) || rp.r == 1.0)
    throw std::invalid_argument("rough_cooling_rate applies to free cooling with r < 1");
  const Window w = window(p, "tau", p.number("tau_from"), tau_end(ctx.config));
  const Curves T = one_time(ctx.results, series::temperature);
  const auto idx = window_indices(T.grid, w.from, w.to);
  if (idx.size() < 3) throw MissingData("rough_cooling_rate: fewer than 3 samples in the window");
  std::vector<std::vector<double>> x(T.count(), T.grid), y = T.value;
  for (auto& row : y)
    for (auto& v : row) v = v > 0 ? std::log(v) : std::numeric_limits<double>::quiet_NaN();
  const auto slopes = per_realisation_slopes(x, y, idx, uniform_weights(idx.size()));
  Check k;
  k.name = ctx.name();
  k.observable = "d ln T_tr / d tau";
  k.estimator = fmt::format("per realisation: least-squares slope of ln T_tr against tau over [{}, {}] ({} points)",
                            w.from, w.to, idx.size());
  fill(k, mean_over_realisations(slopes));
  k.predicted = -theory::rough_cooling_state(rp).cooling_rate;
  k.prediction =
      "minus the cooling rate per collision of the homogeneous cooling state (slow eigenvalue of the energy "
      "balances at the Maxwellian level; theory/rough_spheres)";
  out.checks.push_back(std::move(k));
}

// The largest relative change of the total kinetic energy per particle, (d T_tr + d_rot T_rot)/2,
// of elastic rough particles (r = beta = 1) without a thermostat; predicted 0.
void rough_energy_conservation(const CheckContext& ctx, Params&, CheckOutput& out) {
  const theory::RoughParameters rp = rough_parameters(ctx.config, "rough_energy_conservation");
  if (rp.r != 1.0 || rp.beta != 1.0 || heated(ctx.config))
    throw std::invalid_argument("rough_energy_conservation applies to r = beta = 1 without a thermostat");
  if (ctx.synthetic) {
    out.checks.push_back(skipped_check(ctx.name(), ctx.variant.name, "max |E(tau)/E(0) - 1|",
                                       "synthetic results have no rotational temperature"));
    return;
  }
  const RoughCurves c = rough_curves(ctx);
  const double d = rp.d, d_rot = rp.d == 3 ? 3.0 : 1.0;
  double worst = 0.0;
  for (std::size_t r = 0; r < c.T_tr.count(); ++r) {
    const double e0 = d * c.T_tr.value[r].front() + d_rot * c.T_rot.value[r].front();
    for (std::size_t i = 0; i < c.T_tr.grid.size(); ++i) {
      const double e = d * c.T_tr.value[r][i] + d_rot * c.T_rot.value[r][i];
      if (std::isfinite(e)) worst = std::max(worst, std::abs(e / e0 - 1.0));
    }
  }
  Check k;
  k.name = ctx.name();
  k.observable = "max |E(tau)/E(0) - 1|, E = (d T_tr + d_rot T_rot)/2";
  k.estimator =
      fmt::format("largest relative change over {} samples in each of {} realisations (exact, no statistical error)",
                  c.T_tr.grid.size(), c.T_tr.count());
  k.prediction = "0: r = beta = 1 conserves translational plus rotational energy in every collision";
  k.measured = worst;
  k.stderr_ = 0.0;
  k.predicted = 0.0;
  out.checks.push_back(std::move(k));
}

// The kinds of this file, in the order of the reference (docs/validation.md, `haff validate --check-reference`).
std::vector<CheckKind> rough_kinds() {
  return {
      {.kind = "rough_temperature_ratio",
       .observable = "T_rot / T_tr",
       .estimator = "per-realisation mean of T_rot/T_tr over the samples of a tau window (needs the "
                    "`rotational_temperature` observable)",
       .prediction = "the homogeneous cooling state's ratio (free cooling), q(1 + β)/(1 + 2q − β) (white noise on the "
                     "translations), 1 (r = β = 1); theory/rough_spheres at the Maxwellian level; `production.rule = "
                     "\"rough\"` only; skipped on synthetic results",
       .parameters = {"tau_from", "tau_to"},
       .parameter_notes = "",
       .run = rough_temperature_ratio},
      {.kind = "rough_cooling_rate",
       .observable = "d ln T_tr / d tau",
       .estimator = "per-realisation LS slope of ln T_tr against tau",
       .prediction = "minus the rough cooling state's rate per collision (slow eigenvalue of the energy balances)",
       .parameters = {"tau_from", "tau_to"},
       .parameter_notes = "",
       .run = rough_cooling_rate},
      {.kind = "rough_energy_conservation",
       .observable = "max |E(tau)/E(0) - 1|",
       .estimator = "max |E(tau)/E(0) − 1|, E = (d T_tr + d_rot T_rot)/2, over samples and realisations (exact)",
       .prediction = "0 (r = β = 1, no thermostat)",
       .parameters = {},
       .parameter_notes = "",
       .run = rough_energy_conservation},
  };
}

}  // namespace haff::validation::checks
