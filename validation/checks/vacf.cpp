// Check kinds of the velocity autocorrelation C(tau_w, tau): decay rates in the tau and t clocks,
// time-translation invariance, and the free-cooling identity Cbar = (T/T_w)^x.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "theory/collision_frequency.hpp"
#include "theory/vacf.hpp"
#include "validation/checks/helpers.hpp"
#include "validation/checks/kinds.hpp"

namespace haff::validation::checks {

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// Per realisation r, the mean of f(r, k) over the indices k whose value is finite (NaN when none
// is): rates or differences at several waiting times or lags reduced to one number per realisation.
template <class F>
std::vector<double> finite_mean_per_realisation(std::size_t realisations, const std::vector<std::size_t>& indices,
                                                F&& f) {
  std::vector<double> means;
  for (std::size_t r = 0; r < realisations; ++r) {
    double sum = 0;
    std::size_t n = 0;
    for (auto k : indices) {
      const double v = f(r, k);
      if (std::isfinite(v)) {
        sum += v;
        ++n;
      }
    }
    means.push_back(n ? sum / static_cast<double>(n) : nan);
  }
  return means;
}

// The a2 and temperature that predictions at a waiting time use.
struct AtWaiting {
  double a2 = 0.0;
  double T = 1.0;
};

struct VacfSetup {
  TheoryInputs in;
  GasState state;
  theory::SonineApproximation approx;
  theory::VacfModel model;
  bool a2_from_ode = false;
};

VacfSetup setup(const CheckContext& ctx, Params& p) {
  VacfSetup s{theory_inputs(ctx.config), {}, {}, {}, false};
  s.state = parse_gas_state(p.text("state", std::string(to_string(s.in.state))));
  s.approx = parse_approximation(p.text("approximation", "linear"));
  s.model = parse_vacf_model(p.text("model_kind", "hard_spheres"));
  const std::string a2 = p.text("a2", "state");
  if (a2 != "state" && a2 != "ode")
    throw std::invalid_argument(
        fmt::format("{}: a2 = \"{}\": use \"state\" (the stationary a2) or \"ode\" (a2 relaxing "
                    "from a Maxwellian along the temperature ODE)",
                    p.where(), a2));
  s.a2_from_ode = a2 == "ode";
  return s;
}

// a2 and T at each waiting time for a given Sonine approximation.
std::vector<AtWaiting> at_waiting(const VacfSetup& s, const std::vector<double>& taus, theory::SonineApproximation a) {
  std::vector<AtWaiting> out;
  if (s.state == GasState::elastic && !s.in.heated()) {
    for (std::size_t i = 0; i < taus.size(); ++i) out.push_back({0.0, s.in.T0});
    return out;
  }
  const auto h = temperature_history(s.in, s.state, a, taus, s.a2_from_ode);
  for (std::size_t i = 0; i < taus.size(); ++i)
    out.push_back({s.a2_from_ode ? h.a2[i] : state_a2(s.in, s.state, a), h.T[i]});
  return out;
}

std::string closure_text(theory::VacfSonineClosure c) {
  switch (c) {
    case theory::VacfSonineClosure::none:
      return "no Sonine factor";
    case theory::VacfSonineClosure::standard:
      return "standard first-Sonine closure (Maxwellian weight)";
    case theory::VacfSonineClosure::modified:
      return "modified closure, the exact initial slope zeta/(1 - r)";
  }
  return "";
}

Figure vacf_figure(const CheckContext& ctx, const TwoTimeCurves& C, const std::vector<std::size_t>& ws,
                   const std::vector<double>& gamma, double lag_to) {
  Figure f;
  f.title = fmt::format("{}: normalised autocorrelation", ctx.variant.name);
  f.xlabel = "tau - tau_w (collisions per particle)";
  f.ylabel = "Cbar(tau_w, tau)";
  f.yscale = "log";
  for (std::size_t k = 0; k < ws.size(); ++k) {
    const auto w = ws[k];
    const auto mean = C.mean(w), err = C.error(w);
    std::vector<double> x, y, e, ty;
    for (std::size_t l = 0; l < C.lag.size(); ++l)
      if (std::isfinite(mean[l]) && mean[l] > 0) {
        x.push_back(C.lag[l]);
        y.push_back(mean[l]);
        e.push_back(err[l]);
        ty.push_back(std::exp(-gamma[k] * C.lag[l]));
      }
    f.series.push_back(points(fmt::format("tau_w = {:g}", C.waiting[w]), x, y, e));
    // One theory line per distinct rate (in a steady state they are all the same).
    const bool repeated = k > 0 && std::abs(gamma[k] - gamma[k - 1]) <= 1e-6 * std::abs(gamma[k]);
    if (std::isfinite(gamma[k]) && !repeated)
      f.series.push_back(
          line(fmt::format("exp(-{:.4g} lag)", gamma[k]), x, ty, k == 0 ? PlotStyle::line : PlotStyle::dashed));
  }
  f.vlines = {lag_to};
  return f;
}
}  // namespace

// The slope of ln Cbar at lag 0: exactly zeta/((1 - r) omega) per collision under molecular chaos,
// for any isotropic velocity distribution (docs/theory.md, section 6) -- the modified closure.
// With clock = "t" the rate per unit time, the tau-clock slope times each realisation's collision
// rate at tau_w.
void vacf_initial_rate(const CheckContext& ctx, Params& p, CheckOutput& out) {
  const VacfSetup s = setup(ctx, p);
  const TwoTimeCurves C = normalised_vacf(ctx.results);
  if (C.clock != md::io::Clock::tau)
    throw std::invalid_argument("vacf_initial_rate needs the autocorrelation in the tau clock");
  const double lag_to = p.number("lag_to", 0.5);
  const double min_cbar = p.number("min_cbar", 0.05);
  const Window ww = window(p, "tau_w", C.waiting.front(), C.waiting.back() + 1.0);
  const bool per_waiting = p.flag("per_waiting_time", false);
  const std::string clock = p.text("clock", "tau");
  if (clock != "tau" && clock != "t") throw std::invalid_argument(p.where() + ": clock must be \"tau\" or \"t\"");
  const auto closure = parse_closure(p.text("closure", "modified"));
  const auto terms = requested_terms(p, {"sonine", "nonlinear", "closure"});
  const auto ws = waiting_indices(C, ww.from, ww.to);
  auto rates = vacf_rates(C, RateFit::initial, 0.0, lag_to, min_cbar);
  std::vector<double> taus;
  for (auto w : ws) taus.push_back(C.waiting[w]);
  if (clock == "t") {
    const Curves T = one_time(ctx.results, series::temperature);
    for (std::size_t k = 0; k < ws.size(); ++k) {
      const auto omega = collision_rate_at(T, C.waiting[ws[k]], s.in.N);
      for (std::size_t r = 0; r < C.count(); ++r) rates[r][ws[k]] *= omega.at(r);
    }
  }
  // Prediction at each waiting time.
  auto predict_at = [&](std::size_t k, theory::SonineApproximation a, theory::VacfSonineClosure cl) {
    const auto aw = at_waiting(s, {taus[k]}, a).front();
    double gamma = theory::vacf_decay_rate(s.model, s.in.gas.d, s.in.r, aw.a2, cl, a);
    if (clock == "t") gamma *= theory::collision_frequency(s.in.gas, aw.T, aw.a2, a);
    return gamma;
  };
  const std::string unit = clock == "t" ? "per unit time" : "per collision";
  auto describe = [&](Check& c, std::size_t k_or_all) {
    c.observable = fmt::format("initial decay rate of Cbar {}", unit);
    c.estimator = fmt::format(
        "per realisation: -b1 of the WLS fit ln Cbar = b1 lag + b2 lag^2 over 0 < lag <= {} (lags "
        "with mean Cbar >= {}, weights Cbar^2/(1 - Cbar^2)){}{}",
        lag_to, min_cbar, clock == "t" ? ", times its collision rate at tau_w (derivative of t(tau) at tau_w)" : "",
        k_or_all == ws.size() ? fmt::format(", averaged over {} waiting times", ws.size()) : "");
    c.prediction = fmt::format(
        "{} model, {}{}", s.model == theory::VacfModel::maxwell_molecules ? "inelastic Maxwell" : "hard-sphere",
        s.model == theory::VacfModel::maxwell_molecules ? "(1 + r)/(2d) exactly (Ben-Naim & Krapivsky 2002)"
                                                        : closure_text(closure),
        clock == "t" ? ", times the Enskog collision frequency at T(tau_w) of the temperature ODE" : "");
  };
  if (per_waiting) {
    for (std::size_t k = 0; k < ws.size(); ++k) {
      std::vector<double> values;
      for (std::size_t r = 0; r < C.count(); ++r) values.push_back(rates[r][ws[k]]);
      Check c;
      c.name = ctx.name(fmt::format("tau_w={:g}", taus[k]));
      describe(c, k);
      fill(c, mean_over_realisations(values));
      c.predicted = predict_at(k, s.approx, closure);
      add_computed_terms(
          c, terms, [&](auto a, auto cl) { return predict_at(k, a, cl); }, s.approx, closure);
      out.checks.push_back(std::move(c));
    }
  } else {
    const auto values =
        finite_mean_per_realisation(C.count(), ws, [&](std::size_t r, std::size_t w) { return rates[r][w]; });
    auto predict_all = [&](theory::SonineApproximation a, theory::VacfSonineClosure cl) {
      double sum = 0;
      for (std::size_t k = 0; k < ws.size(); ++k) sum += predict_at(k, a, cl);
      return sum / static_cast<double>(ws.size());
    };
    Check c;
    c.name = ctx.name();
    describe(c, ws.size());
    fill(c, mean_over_realisations(values));
    c.predicted = predict_all(s.approx, closure);
    add_computed_terms(c, terms, predict_all, s.approx, closure);
    out.checks.push_back(std::move(c));
  }
  // Figure in the tau clock (rates per collision), or against real time.
  std::vector<double> gamma_tau;
  for (std::size_t k = 0; k < ws.size(); ++k) {
    const auto aw = at_waiting(s, {taus[k]}, s.approx).front();
    gamma_tau.push_back(theory::vacf_decay_rate(s.model, s.in.gas.d, s.in.r, aw.a2, closure, s.approx));
  }
  if (clock == "tau") {
    Figure f = vacf_figure(ctx, C, ws, gamma_tau, lag_to);
    f.caption =
        "Ensemble mean of Cbar per waiting time; lines: exp(-gamma lag) with the predicted initial rate; the "
        "marker ends the fit window.";
    out.figures.push_back(std::move(f));
  } else {
    const Curves T = one_time(ctx.results, series::temperature);
    const auto tmean = T.other_mean();
    auto t_of = [&](double tau) {  // ensemble mean t at tau, linear interpolation on the tau grid
      const auto it = std::lower_bound(T.grid.begin(), T.grid.end(), tau);
      if (it == T.grid.end()) return nan;
      const auto i = static_cast<std::size_t>(it - T.grid.begin());
      if (i == 0 || *it == tau) return tmean[i];
      const double f = (tau - T.grid[i - 1]) / (T.grid[i] - T.grid[i - 1]);
      return tmean[i - 1] + f * (tmean[i] - tmean[i - 1]);
    };
    Figure f;
    f.title = fmt::format("{}: normalised autocorrelation in real time", ctx.variant.name);
    f.xlabel = "t - t_w";
    f.ylabel = "Cbar(t_w, t)";
    f.yscale = "log";
    std::vector<double> lags_theory;
    for (std::size_t k = 0; k < ws.size(); ++k) {
      const auto w = ws[k];
      const auto mean = C.mean(w), err = C.error(w);
      const double tw = t_of(C.waiting[w]);
      std::vector<double> x, y, e;
      for (std::size_t l = 0; l < C.lag.size(); ++l)
        if (std::isfinite(mean[l]) && mean[l] > 0 && std::isfinite(t_of(C.waiting[w] + C.lag[l]))) {
          x.push_back(t_of(C.waiting[w] + C.lag[l]) - tw);
          y.push_back(mean[l]);
          e.push_back(err[l]);
        }
      f.series.push_back(points(fmt::format("tau_w = {:g}", C.waiting[w]), x, y, e));
      // Theory: Cbar = exp(-gamma (tau - tau_w)) against the ODE's t(tau) - t(tau_w).
      std::vector<double> taus_line;
      for (double lag : C.lag) taus_line.push_back(C.waiting[w] + lag);
      taus_line.insert(taus_line.begin(), C.waiting[w]);
      const auto h = s.state == GasState::elastic && !s.in.heated()
                         ? temperature_history(s.in, s.state, s.approx, taus_line, false)
                         : temperature_history(s.in, s.state, s.approx, taus_line, s.a2_from_ode);
      std::vector<double> tx, ty;
      for (std::size_t l = 0; l < C.lag.size(); ++l) {
        const double v = std::exp(-gamma_tau[k] * C.lag[l]);
        if (v < 1e-4) break;
        tx.push_back(h.t[l + 1] - h.t[0]);
        ty.push_back(v);
      }
      f.series.push_back(line(fmt::format("theory, tau_w = {:g}", C.waiting[w]), tx, ty, PlotStyle::dashed));
    }
    f.xscale = "log";
    f.caption =
        "Cbar against the real time since t_w (ensemble mean times); dashed: exp(-gamma (tau - tau_w)) with the "
        "temperature ODE's t(tau). In this clock the decay depends on tau_w: the collision rate changes.";
    out.figures.push_back(std::move(f));
  }
}

// The mean decay rate of ln Cbar over a lag window: the exponential of the first-Sonine closure.
// Hard spheres: C is not exactly exponential beyond first Sonine order, so scenarios report this
// as a deviation; the inelastic Maxwell model's C is exactly exponential.
void vacf_mean_rate(const CheckContext& ctx, Params& p, CheckOutput& out) {
  const VacfSetup s = setup(ctx, p);
  const TwoTimeCurves C = normalised_vacf(ctx.results);
  const double lag_from = p.number("lag_from", 0.0);
  const double lag_to = p.number("lag_to");
  const double min_cbar = p.number("min_cbar", 0.05);
  const Window ww = window(p, "tau_w", C.waiting.front(), C.waiting.back() + 1.0);
  const auto closure = parse_closure(p.text("closure", "standard"));
  const auto terms = requested_terms(p, {"sonine", "nonlinear", "closure"});
  const auto ws = waiting_indices(C, ww.from, ww.to);
  const auto rates = vacf_rates(C, RateFit::mean, lag_from, lag_to, min_cbar);
  std::vector<double> taus;
  for (auto w : ws) taus.push_back(C.waiting[w]);
  const auto values =
      finite_mean_per_realisation(C.count(), ws, [&](std::size_t r, std::size_t w) { return rates[r][w]; });
  auto predict = [&](theory::SonineApproximation a, theory::VacfSonineClosure cl) {
    const auto aw = at_waiting(s, taus, a);
    double sum = 0;
    for (const auto& x : aw) sum += theory::vacf_decay_rate(s.model, s.in.gas.d, s.in.r, x.a2, cl, a);
    return sum / static_cast<double>(aw.size());
  };
  Check c;
  c.name = ctx.name();
  c.observable = "mean decay rate of Cbar per collision";
  c.estimator = fmt::format(
      "per realisation: -slope of the WLS line through ln Cbar over {} <= lag <= {}, averaged over "
      "{} waiting times",
      lag_from, lag_to, ws.size());
  fill(c, mean_over_realisations(values));
  c.predicted = predict(s.approx, closure);
  c.prediction =
      s.model == theory::VacfModel::maxwell_molecules
          ? "(1 + r)/(2d): the inelastic Maxwell model's C is exactly exponential (Ben-Naim & Krapivsky 2002)"
          : fmt::format("hard spheres, {}: gamma = (1 + r)/d x Sonine factor", closure_text(closure));
  add_computed_terms(c, terms, predict, s.approx, closure);
  std::vector<double> gamma(ws.size(), c.predicted);
  Figure f = vacf_figure(ctx, C, ws, gamma, lag_to);
  f.caption = "Ensemble mean of Cbar per waiting time; line: exp(-gamma lag) with the predicted mean rate.";
  out.figures.push_back(std::move(f));
  out.checks.push_back(std::move(c));
}

// Time-translation invariance in a steady state: Cbar(w_last, w_last + lag) - Cbar(w_first,
// w_first + lag), averaged over a lag window, per realisation.
void vacf_time_translation(const CheckContext& ctx, Params& p, CheckOutput& out) {
  const TwoTimeCurves C = normalised_vacf(ctx.results);
  const double lag_from = p.number("lag_from", 0.0);
  const double lag_to = p.number("lag_to");
  const Window ww = window(p, "tau_w", C.waiting.front(), C.waiting.back() + 1.0);
  const auto ws = waiting_indices(C, ww.from, ww.to);
  if (ws.size() < 2) throw MissingData("vacf_time_translation needs at least two waiting times in the window");
  const auto lags = window_indices(C.lag, lag_from, lag_to);
  const auto first = ws.front(), last = ws.back();
  const auto values = finite_mean_per_realisation(
      C.count(), lags, [&](std::size_t r, std::size_t l) { return C.value[r][last][l] - C.value[r][first][l]; });
  Check c;
  c.name = ctx.name();
  c.observable =
      fmt::format("Cbar(tau_w = {:g}) - Cbar(tau_w = {:g}), mean over lags", C.waiting[last], C.waiting[first]);
  c.estimator =
      fmt::format("per realisation: mean over {} lags in [{}, {}] of the difference", lags.size(), lag_from, lag_to);
  fill(c, mean_over_realisations(values));
  c.predicted = 0.0;
  c.prediction = "0: in a steady state C depends only on the lag (time-translation invariance)";
  std::vector<double> none(ws.size(), nan);
  Figure f = vacf_figure(ctx, C, ws, none, lag_to);
  f.caption = "Cbar for every waiting time in the steady state; time-translation invariance makes the curves coincide.";
  out.figures.push_back(std::move(f));
  out.checks.push_back(std::move(c));
}

// The free-cooling identity Cbar(tau_w, tau) = (T(tau)/T(tau_w))^x: the ratio of the decay rate of
// ln Cbar to the cooling rate of ln T, per realisation. For the initial slope x = 1/(1 - r)
// exactly (any distribution, molecular chaos); for the standard closure x carries
// (1 - a2/32)/(1 + 3a2/16).
void vacf_identity(const CheckContext& ctx, Params& p, CheckOutput& out) {
  const VacfSetup s = setup(ctx, p);
  if (s.in.heated() || s.in.r >= 1.0) throw std::invalid_argument("vacf_identity applies to free cooling");
  const TwoTimeCurves C = normalised_vacf(ctx.results);
  const Curves T = one_time(ctx.results, series::temperature);
  const std::string fit_name = p.text("fit", "initial");
  if (fit_name != "initial" && fit_name != "mean")
    throw std::invalid_argument(p.where() + ": fit must be initial or mean");
  const RateFit fit = fit_name == "initial" ? RateFit::initial : RateFit::mean;
  const double lag_from = p.number("lag_from", 0.0);
  const double lag_to = p.number("lag_to", 0.5);
  const double min_cbar = p.number("min_cbar", 0.05);
  const Window ww = window(p, "tau_w", C.waiting.front(), C.waiting.back() + 1.0);
  const Window tw = window(p, "tau", std::max(10.0, ww.from), tau_end(ctx.config));
  const auto closure = parse_closure(p.text("closure", fit == RateFit::initial ? "modified" : "standard"));
  const auto terms = requested_terms(p, {"sonine", "nonlinear", "closure"});
  const auto ws = waiting_indices(C, ww.from, ww.to);
  const auto rates = vacf_rates(C, fit, lag_from, lag_to, min_cbar);
  const auto idx = window_indices(T.grid, tw.from, tw.to);
  auto logs = T.value;
  for (auto& row : logs)
    for (auto& x : row) x = std::log(x);
  std::vector<std::vector<double>> x(T.count(), T.grid);
  const auto cooling = per_realisation_slopes(x, logs, idx, uniform_weights(idx.size()));
  if (T.realisations != C.realisations)
    throw MissingData("temperature and autocorrelation come from different realisations");
  auto values = finite_mean_per_realisation(C.count(), ws, [&](std::size_t r, std::size_t w) { return rates[r][w]; });
  for (std::size_t r = 0; r < values.size(); ++r) values[r] /= -cooling[r];
  auto predict = [&](theory::SonineApproximation a, theory::VacfSonineClosure cl) {
    return theory::free_cooling_identity_exponent(s.model, s.in.gas.d, s.in.r, state_a2(s.in, GasState::cooling, a), cl,
                                                  a);
  };
  Check c;
  c.name = ctx.name();
  c.observable = "exponent x of Cbar = (T(tau)/T(tau_w))^x";
  c.estimator = fmt::format(
      "per realisation: the {} decay rate of ln Cbar (lags up to {}, {} waiting times) over the "
      "WLS cooling rate -d ln T/d tau on [{}, {}]",
      fit_name, lag_to, ws.size(), tw.from, tw.to);
  fill(c, mean_over_realisations(values));
  c.predicted = predict(s.approx, closure);
  c.prediction =
      fmt::format("x = gamma d/eps_tau; {}: {}", closure_text(closure),
                  closure == theory::VacfSonineClosure::modified || s.model == theory::VacfModel::maxwell_molecules
                      ? "1/(1 - r) exactly"
                      : "(1/(1 - r))(1 - a2/32)/(1 + 3a2/16)");
  add_computed_terms(c, terms, predict, s.approx, closure);
  // Figure: Cbar against T(tau)/T(tau_w), log-log, with the power law.
  const auto tmean = T.mean();
  auto T_of = [&](double tau) {  // log-linear interpolation of the mean T on the tau grid
    const auto it = std::lower_bound(T.grid.begin(), T.grid.end(), tau);
    if (it == T.grid.end()) return nan;
    const auto i = static_cast<std::size_t>(it - T.grid.begin());
    if (i == 0 || *it == tau) return tmean[i];
    const double f = (tau - T.grid[i - 1]) / (T.grid[i] - T.grid[i - 1]);
    return std::exp(std::log(tmean[i - 1]) + f * (std::log(tmean[i]) - std::log(tmean[i - 1])));
  };
  Figure f;
  f.title = fmt::format("{}: Cbar against T/T_w", ctx.variant.name);
  f.xlabel = "T(tau) / T(tau_w)";
  f.ylabel = "Cbar(tau_w, tau)";
  f.xscale = "log";
  f.yscale = "log";
  double lo = 1.0;
  for (auto w : ws) {
    const auto mean = C.mean(w), err = C.error(w);
    std::vector<double> xs, ys, es;
    const double Tw = T_of(C.waiting[w]);
    for (std::size_t l = 0; l < C.lag.size(); ++l) {
      const double ratio = T_of(C.waiting[w] + C.lag[l]) / Tw;
      if (std::isfinite(mean[l]) && mean[l] > 0 && std::isfinite(ratio) && ratio > 0) {
        xs.push_back(ratio);
        ys.push_back(mean[l]);
        es.push_back(err[l]);
        lo = std::min(lo, ratio);
      }
    }
    f.series.push_back(points(fmt::format("tau_w = {:g}", C.waiting[w]), xs, ys, es));
  }
  std::vector<double> lx, ly;
  for (int k = 0; k <= 20; ++k) {
    const double ratio = std::exp(std::log(lo) * k / 20.0);
    lx.push_back(ratio);
    ly.push_back(std::pow(ratio, c.predicted));
  }
  f.series.push_back(line(fmt::format("(T/T_w)^{:.4g}", c.predicted), lx, ly));
  f.caption = "Free-cooling identity: Cbar against the temperature ratio; the line is the predicted power law.";
  out.figures.push_back(std::move(f));
  out.checks.push_back(std::move(c));
}

// The kinds of this file, in the order of the reference (docs/validation.md, `haff validate --check-reference`).
std::vector<CheckKind> vacf_kinds() {
  return {
      {.kind = "vacf_initial_rate",
       .observable = "initial decay rate of Cbar",
       .estimator = "per-realisation −b1 of ln Cbar = b1 lag + b2 lag² on 0 < lag ≤ lag_to, averaged over tau_w (or "
                    "one check per tau_w); with `clock = \"t\"` times the realisation's dtau/dt at tau_w",
       .prediction = "zeta/((1 − r) omega), exact initial slope under molecular chaos (modified closure); per unit "
                     "time times omega(T(tau_w)) of the ODE",
       .parameters = {"lag_to", "min_cbar", "tau_w_from", "tau_w_to", "per_waiting_time", "clock", "closure", "state",
                      "approximation", "a2", "model_kind", "model"},
       .parameter_notes = "`a2`: `state` or `ode`",
       .run = vacf_initial_rate},
      {.kind = "vacf_mean_rate",
       .observable = "mean decay rate of Cbar",
       .estimator = "per-realisation −slope of the line through ln Cbar on a lag window",
       .prediction = "gamma of a closure (standard by default); Maxwell model exact",
       .parameters = {"lag_from", "lag_to", "min_cbar", "tau_w_from", "tau_w_to", "closure", "state", "approximation",
                      "a2", "model_kind", "model"},
       .parameter_notes = "`a2`: `state` or `ode`",
       .run = vacf_mean_rate},
      {.kind = "vacf_time_translation",
       .observable = "Cbar(last tau_w) - Cbar(first tau_w)",
       .estimator = "per-realisation mean over lags of Cbar(last tau_w) − Cbar(first tau_w)",
       .prediction = "0",
       .parameters = {"lag_from", "lag_to", "tau_w_from", "tau_w_to"},
       .parameter_notes = "",
       .run = vacf_time_translation},
      {.kind = "vacf_identity",
       .observable = "x in Cbar = (T/T_w)^x",
       .estimator = "per-realisation ratio of the decay rate of ln Cbar to −d ln T/d tau",
       .prediction = "x = 1/(1 − r) (initial slope, any a2); standard closure (1/(1−r))(1 − a2/32)/(1 + 3a2/16)",
       .parameters = {"fit", "lag_from", "lag_to", "min_cbar", "tau_w_from", "tau_w_to", "tau_from", "tau_to",
                      "closure", "state", "approximation", "a2", "model_kind", "model"},
       .parameter_notes = "`fit`: `initial` or `mean`",
       .run = vacf_identity},
  };
}

}  // namespace haff::validation::checks
