#include "validation/solver_comparison.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <string>

#include <fmt/format.h>

#include "validation/simulator.hpp"

namespace haff::validation {

std::string solver_label(const std::vector<std::string>& requires_) {
  for (const auto& r : requires_) {
    if (r == capability::edmd) return "EDMD";
    if (r == capability::dsmc) return "DSMC";
  }
  return "solver";
}

namespace {

std::string num_text(double x) {
  return fmt::format("{:.6g}", x);
}

std::string lower(std::string s) {
  for (auto& ch : s) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return s;
}

const VariantOutcome* find_variant(const SuiteResult& r, const std::string& scenario, const std::string& label) {
  for (const auto& v : r.variants)
    if (v.scenario == scenario && v.label == label && v.state == VariantState::ran) return &v;
  return nullptr;
}

const Check* find_check(const SuiteResult& r, const VariantOutcome& v, const std::string& id) {
  const std::string name = v.variant + "/" + id;
  for (auto i : v.checks)
    if (r.checks[i].name == name && !r.checks[i].skipped && std::isfinite(r.checks[i].measured)) return &r.checks[i];
  return nullptr;
}

// The swept value of a label, NaN when the sweep is not numeric.
double sweep_value(const Scenario& s, const std::string& label) {
  if (!s.sweep) return NAN;
  const auto it = std::find(s.sweep->labels.begin(), s.sweep->labels.end(), label);
  if (it == s.sweep->labels.end()) return NAN;
  try {
    return std::stod(s.sweep->values[static_cast<std::size_t>(it - s.sweep->labels.begin())]);
  } catch (const std::exception&) {
    return NAN;
  }
}

}  // namespace

void compare_solvers(const std::vector<Scenario>& scenarios, SuiteResult& result) {
  for (const auto& sb : scenarios) {
    if (!sb.compare) continue;
    const auto ita = std::find_if(scenarios.begin(), scenarios.end(),
                                  [&](const Scenario& s) { return s.name == sb.compare->scenario; });
    if (ita == scenarios.end())
      throw ScenarioError(fmt::format("{}: validation.compare.scenario = \"{}\" is no scenario", sb.file.string(),
                                      sb.compare->scenario));
    const Scenario& sa = *ita;
    const std::string solver_a = solver_label(sa.requires_), solver_b = solver_label(sb.requires_);
    for (const auto& id : sb.compare->checks) {
      std::vector<double> x, ya, ea, pa, yb, eb, pb;
      std::string observable;
      std::int64_t Na = 0, Nb = 0;
      // Snapshot of the variant list: adding checks below does not add variants.
      const auto variants = result.variants;
      for (const auto& vb : variants) {
        if (vb.scenario != sb.name || vb.state != VariantState::ran) continue;
        const auto* va = find_variant(result, sa.name, vb.label);
        if (!va) continue;
        const auto* found_a = find_check(result, *va, id);
        const auto* found_b = find_check(result, vb, id);
        if (!found_a || !found_b) continue;
        // Copies: the difference check is appended to result.checks below, which may reallocate it.
        const Check check_a = *found_a, check_b = *found_b;
        const Check* ca = &check_a;
        const Check* cb = &check_b;
        SolverComparison row;
        row.check_id = id;
        row.observable = cb->observable;
        row.label = vb.label;
        row.solver_a = solver_a;
        row.solver_b = solver_b;
        row.variant_a = va->variant;
        row.variant_b = vb.variant;
        row.N_a = va->N;
        row.N_b = vb.N;
        row.predicted_a = ca->predicted;
        row.predicted_b = cb->predicted;
        row.measured_a = ca->measured;
        row.stderr_a = ca->stderr_;
        row.measured_b = cb->measured;
        row.stderr_b = cb->stderr_;

        Check d;
        d.name = fmt::format("{}/{}_minus_{}_{}", vb.variant, lower(solver_a), lower(solver_b), id);
        d.scenario = vb.variant;
        d.observable = fmt::format("{} - {}: {}", solver_a, solver_b, cb->observable);
        d.estimator = fmt::format(
            "{} ({}, N = {}) minus {} ({}, N = {}); standard error sqrt(se_a^2 + se_b^2) of "
            "independent runs",
            ca->name, solver_a, va->N, cb->name, solver_b, vb.N);
        d.prediction = fmt::format(
            "difference of the two predictions ({} - {}), i.e. the known finite-N terms only: molecular chaos makes "
            "both solvers obey the same Boltzmann-Enskog equation",
            num_text(ca->predicted), num_text(cb->predicted));
        d.measured = ca->measured - cb->measured;
        d.stderr_ = std::hypot(ca->stderr_, cb->stderr_);
        d.predicted = ca->predicted - cb->predicted;
        d.expect_agreement = false;
        d.note = fmt::format(
            "{} = {} +- {:.2g}, {} = {} +- {:.2g}: the residual is the effect of velocity correlations and "
            "clustering (absent from DSMC by construction), measured with its uncertainty",
            solver_a, num_text(ca->measured), ca->stderr_, solver_b, num_text(cb->measured), cb->stderr_);
        row.check = result.checks.size();
        result.checks.push_back(std::move(d));
        for (auto& v : result.variants)
          if (v.variant == vb.variant) v.checks.push_back(row.check);
        result.comparisons.push_back(row);

        const double xv = sweep_value(sb, vb.label);
        if (std::isfinite(xv)) {
          x.push_back(xv);
          ya.push_back(ca->measured);
          ea.push_back(ca->stderr_);
          pa.push_back(ca->predicted);
          yb.push_back(cb->measured);
          eb.push_back(cb->stderr_);
          pb.push_back(cb->predicted);
          observable = cb->observable;
          Na = va->N;
          Nb = vb.N;
        }
      }
      if (x.size() < 2) continue;
      Figure f;
      f.id = safe_name(fmt::format("{}_vs_{}_{}", sb.name, sa.name, id));
      f.title = fmt::format("{}: theory, {} and {}", id, solver_b, solver_a);
      f.xlabel = sb.sweep->key;
      f.ylabel = observable;
      f.series.push_back(PlotSeries{fmt::format("{} (N = {})", solver_a, Na), PlotStyle::points, x, ya, ea});
      f.series.push_back(PlotSeries{fmt::format("{} (N = {})", solver_b, Nb), PlotStyle::points, x, yb, eb});
      f.series.push_back(PlotSeries{fmt::format("theory at N = {}", Nb), PlotStyle::line, x, pb, {}});
      if (pa != pb) f.series.push_back(PlotSeries{fmt::format("theory at N = {}", Na), PlotStyle::dashed, x, pa, {}});
      f.caption = fmt::format(
          "The same observable from {} ({}) and {} ({}) at the same d, n, r and thermostat, with its first-Sonine "
          "prediction at each run's N; the difference is the effect of velocity correlations.",
          solver_a, sa.name, solver_b, sb.name);
      result.summary_figures.push_back(std::move(f));
    }
  }
}

}  // namespace haff::validation
