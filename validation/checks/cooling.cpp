// Check kinds of free cooling: Haff's law in the collision clock and in real time.
#include <cmath>

#include <fmt/format.h>

#include "theory/haff_law.hpp"
#include "validation/checks/helpers.hpp"
#include "validation/checks/kinds.hpp"

namespace haff::validation::checks {

namespace {
void require_free_cooling(const TheoryInputs& in, const char* kind) {
  if (in.heated() || in.r >= 1.0)
    throw std::invalid_argument(fmt::format("{} applies to free cooling (r < 1, thermostat.kind = \"none\")", kind));
}

// ln T per realisation.
std::vector<std::vector<double>> log_rows(const Curves& c) {
  auto rows = c.value;
  for (auto& row : rows)
    for (auto& x : row) x = x > 0 ? std::log(x) : std::numeric_limits<double>::quiet_NaN();
  return rows;
}

Figure temperature_figure(const CheckContext& ctx, const Curves& T, const TheoryInputs& in, double eps_tau_over_d,
                          const std::string& theory_label) {
  Figure f;
  f.title = fmt::format("{}: T(tau)", ctx.variant.name);
  f.xlabel = "tau (collisions per particle)";
  f.ylabel = "T / T0";
  f.yscale = "log";
  auto mean = T.mean(), err = T.error();
  for (std::size_t i = 0; i < mean.size(); ++i) {
    mean[i] /= in.T0;
    err[i] /= in.T0;
  }
  f.series.push_back(points("simulation", T.grid, mean, err));
  std::vector<double> y;
  for (double tau : T.grid) y.push_back(std::exp(-eps_tau_over_d * tau));
  f.series.push_back(line(theory_label, T.grid, y));
  return f;
}
}  // namespace

// d ln T/d tau in free cooling: -eps_tau/d (hard spheres) or -eps/(2d) (inelastic Maxwell model).
void haff_rate_tau(const CheckContext& ctx, Params& p, CheckOutput& out) {
  const TheoryInputs in = theory_inputs(ctx.config);
  require_free_cooling(in, "haff_rate_tau");
  const Curves T = one_time(ctx.results, series::temperature);
  const Window w = window(p, "tau", 10.0, tau_end(ctx.config));
  const auto model = parse_vacf_model(p.text("model_kind", "hard_spheres"));
  const auto approx = parse_approximation(p.text("approximation", "linear"));
  const auto terms = requested_terms(p, {"sonine", "nonlinear"});
  const auto idx = window_indices(T.grid, w.from, w.to);
  std::vector<std::vector<double>> x(T.count(), T.grid);
  const auto slopes = per_realisation_slopes(x, log_rows(T), idx, uniform_weights(idx.size()));
  const Prediction predict = [&](theory::SonineApproximation a, theory::VacfSonineClosure) {
    if (model == theory::VacfModel::maxwell_molecules) return -(1.0 - in.r * in.r) / (2.0 * in.gas.d);
    return -temperature_model(in, GasState::cooling, a).eps_tau() / in.gas.d;
  };
  Check c =
      predicted_check(ctx, "d ln T / d tau",
                      fmt::format("per realisation: least-squares slope of ln T against tau over [{}, {}] ({} points)",
                                  w.from, w.to, idx.size()),
                      mean_over_realisations(slopes), predict, approx, terms);
  if (model == theory::VacfModel::maxwell_molecules)
    c.prediction =
        "-(1 - r^2)/(2d): the inelastic Maxwell model cools exactly exponentially in tau (Ben-Naim & "
        "Krapivsky, PRE 66, 011309 (2002))";
  else
    c.prediction = fmt::format(
        "Haff's law in tau, -eps_tau/d with eps_tau = (1 - r^2)(1 + 3a2/16)/(1 - a2/16), a2 = "
        "{:.6g} of the HCS (Haff, J. Fluid Mech. 134, 401 (1983); van Noije & Ernst 1998)",
        state_a2(in, GasState::cooling, approx));
  Figure f =
      temperature_figure(ctx, T, in, -c.predicted,
                         model == theory::VacfModel::maxwell_molecules ? "exp(-eps tau/2d)" : "Haff's law in tau");
  f.vlines = {w.from, w.to};
  f.caption =
      "Ensemble mean temperature with its standard error; the line is the prediction, the markers the fit window.";
  out.figures.push_back(std::move(f));
  out.checks.push_back(std::move(c));
}

// Haff's law in real time: T^(-1/2) grows linearly in t with slope c/2, c = (eps/d)(1 + 3a2/16) omega_1.
void haff_rate_t(const CheckContext& ctx, Params& p, CheckOutput& out) {
  const TheoryInputs in = theory_inputs(ctx.config);
  require_free_cooling(in, "haff_rate_t");
  const Curves T = one_time(ctx.results, series::temperature);
  const Window w = window(p, "tau", 10.0, tau_end(ctx.config));
  const auto approx = parse_approximation(p.text("approximation", "linear"));
  const auto terms = requested_terms(p, {"sonine", "nonlinear"});
  const auto idx = window_indices(T.grid, w.from, w.to);
  auto y = T.value;
  for (auto& row : y)
    for (auto& v : row) v = 1.0 / std::sqrt(v);
  std::vector<double> ymean(T.grid.size());
  {
    const auto m = T.mean();
    for (std::size_t i = 0; i < m.size(); ++i) ymean[i] = 1.0 / std::sqrt(m[i]);
  }
  const auto slopes = per_realisation_slopes(T.other, y, idx, relative_weights(ymean, idx));
  const Prediction predict = [&](theory::SonineApproximation a, theory::VacfSonineClosure) {
    return 0.5 * temperature_model(in, GasState::cooling, a).cooling_coefficient();
  };
  Check c = predicted_check(ctx, "d T^(-1/2) / dt",
                            fmt::format("per realisation: WLS slope (weights 1/mean^2: constant relative noise) of "
                                        "T^(-1/2) against its own t over tau in [{}, {}]",
                                        w.from, w.to),
                            mean_over_realisations(slopes), predict, approx, terms);
  c.prediction = fmt::format(
      "Haff's law T = T0/(1 + t/t0)^2 in real time: slope c/2 with c = ((1 - r^2)/d)(1 + 3a2/16) "
      "omega_1, Enskog omega_1 = {:.6g} (Haff 1983)",
      temperature_model(in, GasState::cooling, approx).omega_1);
  // Figure: T(t) with Haff's law.
  const auto model = temperature_model(in, GasState::cooling, approx);
  Figure f;
  f.title = fmt::format("{}: T(t)", ctx.variant.name);
  f.xlabel = "t";
  f.ylabel = "T / T0";
  f.xscale = "log";
  f.yscale = "log";
  auto mean = T.mean(), err = T.error(), tm = T.other_mean();
  std::vector<double> xs, ys, es, hy;
  for (std::size_t i = 0; i < mean.size(); ++i)
    if (tm[i] > 0) {
      xs.push_back(tm[i]);
      ys.push_back(mean[i] / in.T0);
      es.push_back(err[i] / in.T0);
      hy.push_back(theory::haff_temperature_at_time(model, in.T0, tm[i]) / in.T0);
    }
  f.series.push_back(points("simulation", xs, ys, es));
  f.series.push_back(line("Haff's law in t", xs, hy));
  f.caption = "Ensemble mean T against the ensemble mean time at each tau sample; the line is Haff's law in real time.";
  out.figures.push_back(std::move(f));
  out.checks.push_back(std::move(c));
}

// The kinds of this file, in the order of the reference (docs/validation.md, `haff validate --check-reference`).
std::vector<CheckKind> cooling_kinds() {
  return {
      {.kind = "haff_rate_tau",
       .observable = "d ln T/d tau",
       .estimator = "per-realisation LS slope of ln T against tau",
       .prediction = "−eps_tau/d (hard spheres), −eps/(2d) (`model_kind = \"maxwell\"`)",
       .parameters = {"tau_from", "tau_to", "model_kind", "approximation", "model"},
       .parameter_notes = "",
       .run = haff_rate_tau},
      {.kind = "haff_rate_t",
       .observable = "d T^(-1/2)/dt",
       .estimator = "per-realisation WLS slope of T^−1/2 against its own t",
       .prediction = "Haff's c/2 = (eps/2d)(1 + 3a2/16) omega_1",
       .parameters = {"tau_from", "tau_to", "approximation", "model"},
       .parameter_notes = "",
       .run = haff_rate_t},
  };
}

}  // namespace haff::validation::checks
