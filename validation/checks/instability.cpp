// Check kinds of the homogeneity of free cooling: the linear stability of the box (theory), and
// where and when a box above the critical length departs from Haff's law (a measured deviation).
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "theory/stability.hpp"
#include "validation/checks/helpers.hpp"
#include "validation/checks/kinds.hpp"

namespace haff::validation::checks {

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
}

// A precondition, not a comparison: the box is (or is not) below the critical length of the
// homogeneous cooling state. A note when it holds; a failed check when the tier's box contradicts
// the scenario's premise.
void box_stability(const CheckContext& ctx, Params& p, CheckOutput& out) {
  const TheoryInputs in = theory_inputs(ctx.config);
  const std::string expect = p.text("expect");
  if (expect != "stable" && expect != "unstable")
    throw std::invalid_argument(p.where() + ": expect must be stable or unstable");
  const auto approx = parse_approximation(p.text("approximation", "linear"));
  const auto hcs = theory::hcs_stability(in.gas, in.r, approx);
  const auto box = theory::box_stability(in.gas, in.r, in.min_edge(), approx);
  const std::string text = fmt::format(
      "box edge L = {:.4g}; critical lengths L_c = {:.4g} (shear), {:.4g} (heat) [dilute Brey-Dufty-Kim-Santos "
      "transport, "
      "about 1% long at phi = 0.01]; growth rates at k = 2 pi/L per collision: shear {:+.4g}, longitudinal {:+.4g}: {}",
      box.L, hcs.L_c_shear, hcs.L_c_heat, box.shear_growth_rate_per_collision,
      box.longitudinal_growth_rate_per_collision, box.unstable() ? "unstable" : "linearly stable");
  out.notes.push_back(text);
  if (box.unstable() != (expect == "unstable")) {
    Check c;
    c.name = ctx.name();
    c.observable = "linear stability of the box";
    c.prediction = text;
    c.note = fmt::format("the scenario needs a {} box in this tier, but theory says the box is {}", expect,
                         box.unstable() ? "unstable" : "stable");
    out.checks.push_back(std::move(c));
  }
}

// Where and when free cooling leaves Haff's law. The excess e(tau) = T/T_base - 1 against a
// baseline T_base: the per-realisation exponential fitted in the early, homogeneous window
// (baseline = "early_fit", free of the theory's Sonine error), or Haff's law itself ("theory").
// Reported as deviations (the linear theory does not predict the nonlinear clustering regime):
//   onset:        the first tau after the early window from which the ensemble mean excess stays
//                 above k_onset standard errors (three consecutive samples) -- descriptive;
//   final_excess: e at the end of the run, mean +- stderr over realisations;
//   growth_rate:  half the slope of ln e over the growth window (the energy of a shear flow
//                 grows as its amplitude squared), jackknifed over realisations, next to the
//                 predicted shear growth rate per collision at k = 2 pi/L (theory/stability).
void haff_breakdown(const CheckContext& ctx, Params& p, CheckOutput& out) {
  const TheoryInputs in = theory_inputs(ctx.config);
  if (in.heated() || in.r >= 1.0) throw std::invalid_argument("haff_breakdown applies to free cooling");
  const Curves T = one_time(ctx.results, series::temperature);
  const std::string baseline = p.text("baseline", "early_fit");
  if (baseline != "early_fit" && baseline != "theory")
    throw std::invalid_argument(p.where() + ": baseline must be early_fit or theory");
  const Window early = window(p, "early", 5.0, p.number("early_to"));
  const double k_onset = p.number("k_onset", 3.0);
  const auto approx = parse_approximation(p.text("approximation", "linear"));
  const double growth_max = p.number("growth_max_excess", 1.0);
  const auto box = theory::box_stability(in.gas, in.r, in.min_edge(), approx);
  const double lambda = box.shear_growth_rate_per_collision;
  const double eps_tau_d = temperature_model(in, GasState::cooling, approx).eps_tau() / in.gas.d;
  const std::size_t R = T.count(), n = T.grid.size();
  if (R < 2) throw MissingData("haff_breakdown needs at least two realisations");

  // Baseline ln T per realisation.
  const auto early_idx = window_indices(T.grid, early.from, early.to);
  auto logs = T.value;
  for (auto& row : logs)
    for (auto& x : row) x = std::log(x);
  const auto weights = uniform_weights(early_idx.size());
  std::vector<std::vector<double>> excess(R, std::vector<double>(n, nan));
  std::vector<double> early_rates;
  for (std::size_t r = 0; r < R; ++r) {
    LineFit fit;
    if (baseline == "early_fit") {
      std::vector<double> x, y;
      for (auto i : early_idx) {
        x.push_back(T.grid[i]);
        y.push_back(logs[r][i]);
      }
      fit = fit_line(x, y, weights);
    } else {
      fit.intercept = std::log(in.T0);
      fit.slope = -eps_tau_d;
    }
    early_rates.push_back(fit.slope);
    for (std::size_t i = 0; i < n; ++i)
      excess[r][i] = std::exp(logs[r][i] - fit.intercept - fit.slope * T.grid[i]) - 1.0;
  }
  auto mean_excess = [&](const std::vector<bool>& keep, std::size_t i) {
    double sum = 0;
    std::size_t m = 0;
    for (std::size_t r = 0; r < R; ++r)
      if (keep[r] && std::isfinite(excess[r][i])) {
        sum += excess[r][i];
        ++m;
      }
    return m ? sum / static_cast<double>(m) : nan;
  };
  std::vector<double> e_mean(n), e_err(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<double> col;
    for (std::size_t r = 0; r < R; ++r) col.push_back(excess[r][i]);
    const auto est = mean_over_realisations(col);
    e_mean[i] = est.value;
    e_err[i] = est.stderr_;
  }
  // Onset: three consecutive samples above k_onset errors.
  std::size_t onset = n;
  for (std::size_t i = 0; i + 2 < n; ++i) {
    if (T.grid[i] <= early.to) continue;
    bool above = true;
    for (std::size_t j = i; j < i + 3; ++j) above = above && e_mean[j] > k_onset * e_err[j];
    if (above) {
      onset = i;
      break;
    }
  }
  const auto tmean = T.other_mean();
  const std::string premise = fmt::format(
      "theory: L = {:.4g} holds k = 2 pi/L, where the shear mode of the homogeneous cooling state grows at {:+.4g} per "
      "collision (linear Navier-Stokes, dilute BDKS transport)",
      box.L, lambda);
  {
    Check c;
    c.name = ctx.name("onset");
    c.observable = "tau at which T leaves the homogeneous cooling (onset of the deviation from Haff's law)";
    c.estimator = fmt::format(
        "first tau after {} from which the mean excess T/T_base - 1 exceeds {} standard errors at 3 "
        "consecutive samples (baseline: {})",
        early.to, k_onset, baseline == "early_fit" ? "exponential fitted on the early window" : "Haff's law");
    c.measured = onset < n ? T.grid[onset] : nan;
    c.stderr_ = nan;
    c.predicted = nan;
    c.prediction = premise;
    c.expect_agreement = false;
    c.note = onset < n ? fmt::format("Haff's law fails from tau = {:.4g} (t = {:.4g}) on", T.grid[onset], tmean[onset])
                       : "no significant departure from the early cooling rate within the run";
    out.checks.push_back(std::move(c));
  }
  {
    Check c;
    c.name = ctx.name("final_excess");
    c.observable = fmt::format("T/T_base - 1 at tau = {:g}", T.grid.back());
    c.estimator = "mean +- standard error over realisations";
    std::vector<double> col;
    for (std::size_t r = 0; r < R; ++r) col.push_back(excess[r][n - 1]);
    fill(c, mean_over_realisations(col));
    c.predicted = 0.0;
    c.prediction = "0 for a homogeneous cooling state (Haff's law); " + premise;
    c.expect_agreement = false;
    c.note = "clustering and vortices above the critical length: the homogeneous theory does not apply";
    out.checks.push_back(std::move(c));
  }
  // Growth window: from the onset to where the mean excess first exceeds growth_max.
  std::vector<std::size_t> growth;
  if (onset < n)
    for (std::size_t i = onset; i < n && e_mean[i] <= growth_max; ++i) growth.push_back(i);
  {
    Check c;
    c.name = ctx.name("growth_rate");
    c.observable = "growth rate of the excess energy per collision, (1/2) d ln(T/T_base - 1)/d tau";
    c.predicted = lambda;
    c.prediction = premise;
    c.expect_agreement = false;
    if (growth.size() >= 3) {
      auto statistic = [&](const std::vector<bool>& keep) {
        std::vector<double> x, y, w;
        for (auto i : growth) {
          const double e = mean_excess(keep, i);
          x.push_back(T.grid[i]);
          y.push_back(e > 0 ? std::log(e) : nan);
          w.push_back(1.0);
        }
        return 0.5 * fit_line(x, y, w).slope;
      };
      c.estimator = fmt::format("half the slope of ln(mean excess) over tau in [{:.4g}, {:.4g}] ({} samples)",
                                T.grid[growth.front()], T.grid[growth.back()], growth.size());
      fill(c, jackknife(R, statistic));
      c.note =
          "the linear rate describes the early growth of a mode from thermal noise; mode coupling and the heat mode "
          "change it once the excess is large";
    } else {
      c.note = "no growth window (no onset within the run, or the excess jumps past the limit)";
    }
    out.checks.push_back(std::move(c));
  }
  out.notes.push_back(premise);
  Figure f;
  f.title = fmt::format("{}: departure from Haff's law", ctx.variant.name);
  f.xlabel = "tau (collisions per particle)";
  f.ylabel = "T/T_base - 1";
  f.yscale = "log";
  std::vector<double> x, y, e;
  for (std::size_t i = 0; i < n; ++i)
    if (e_mean[i] > 0 && T.grid[i] > 0) {
      x.push_back(T.grid[i]);
      y.push_back(e_mean[i]);
      e.push_back(e_err[i]);
    }
  f.series.push_back(points("simulation", x, y, e));
  if (onset < n) {
    std::vector<double> lx, ly;
    for (std::size_t i = onset; i < n; ++i) {
      lx.push_back(T.grid[i]);
      ly.push_back(e_mean[onset] * std::exp(2.0 * lambda * (T.grid[i] - T.grid[onset])));
      if (ly.back() > 10.0) break;
    }
    f.series.push_back(line("linear shear growth exp(2 lambda tau)", lx, ly, PlotStyle::dashed));
    f.vlines = {T.grid[onset]};
  }
  f.caption =
      "Excess of the temperature over the early exponential cooling (baseline), with the growth the linear "
      "theory predicts for the box's longest shear mode, anchored at the onset (marker).";
  out.figures.push_back(std::move(f));
}

// The kinds of this file, in the order of the reference (docs/validation.md, `haff validate --check-reference`).
std::vector<CheckKind> instability_kinds() {
  return {
      {.kind = "box_stability",
       .observable = "linear stability of the box",
       .estimator = "precondition: the box is (un)stable by theory/stability; a note, or a failed check if not",
       .prediction = "",
       .parameters = {"expect", "approximation"},
       .parameter_notes = "",
       .run = box_stability},
      {.kind = "haff_breakdown",
       .observable = "departure from Haff's law",
       .estimator = "deviations: onset tau (first of 3 samples with the mean excess T/T_base − 1 above `k_onset` "
                    "errors), final excess, growth rate (1/2) d ln(excess)/d tau (jackknife)",
       .prediction = "the box's shear growth rate per collision (linear hydrodynamics)",
       .parameters = {"baseline", "early_from", "early_to", "k_onset", "approximation", "growth_max_excess"},
       .parameter_notes = "`baseline`: `early_fit` or `theory`",
       .run = haff_breakdown},
  };
}

}  // namespace haff::validation::checks
