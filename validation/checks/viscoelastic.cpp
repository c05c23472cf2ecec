// Check kind of viscoelastic spheres: the cooling exponent d ln T/d ln t of free cooling against
// the Brilliantov-Poeschel moment equations (theory/viscoelastic.hpp, CVODE), with Haff's -2 and
// the asymptotic -5/3 for reference.
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "theory/viscoelastic.hpp"
#include "validation/checks/helpers.hpp"
#include "validation/checks/kinds.hpp"

namespace haff::validation::checks {

namespace {
// Least-squares slope of y against x.
double slope(const std::vector<double>& x, const std::vector<double>& y) {
  double mx = 0.0, my = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) mx += x[i], my += y[i];
  mx /= static_cast<double>(x.size());
  my /= static_cast<double>(x.size());
  double sxy = 0.0, sxx = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) sxy += (x[i] - mx) * (y[i] - my), sxx += (x[i] - mx) * (x[i] - mx);
  return sxy / sxx;
}
}  // namespace

// Per realisation: the least-squares slope of ln T against ln t over the tau window; predicted: the
// same fit to the theory's T at the ensemble-mean times of the window's samples (T0 the
// equilibrated temperature, a2 = 0 at the start of production).
void viscoelastic_cooling_exponent(const CheckContext& ctx, Params& p, CheckOutput& out) {
  const auto& config = ctx.config;
  if (config.production.rule != md::config::CollisionRule::named("viscoelastic") || !config.production.viscoelastic_b ||
      config.thermostat.kind != md::config::ThermostatKind::named("none"))
    throw std::invalid_argument(
        "viscoelastic_cooling_exponent applies to free cooling with production.rule = \"viscoelastic\"");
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

  theory::ViscoelasticModel model;
  model.gas = in.gas;
  model.b = *config.production.viscoelastic_b;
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
  c.predicted = slope(lt, lT);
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

}  // namespace haff::validation::checks
