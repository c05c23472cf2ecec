#include "validation/suite.hpp"

#include "validation/solver_comparison.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>

#include <fmt/format.h>

#include "md/config/load.hpp"
#include "md/config/serialise.hpp"
#include "md/io/h5md.hpp"
#include "md/io/provenance.hpp"
#include "validation/checks/check_kind.hpp"

namespace haff::validation {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

bool selected(const std::vector<std::string>& only, const Scenario& s, const Variant& v) {
  if (only.empty()) return true;
  return std::find(only.begin(), only.end(), s.name) != only.end() ||
         std::find(only.begin(), only.end(), v.name) != only.end();
}

void log(const SuiteOptions& o, const std::string& line) {
  if (o.log) o.log(line);
}

void save(const md::config::RunConfig& c, const md::io::EnsembleResults& results, double wall_s) {
  md::io::Provenance prov = md::io::Provenance::now("haff validate");
  prov.seed = c.system.seed;
  prov.first_realisation = c.ensemble.first;
  prov.realisations = c.ensemble.realisations;
  prov.notes["written_by"] = "haff validate --save-results";
  md::io::H5mdWriter writer(c, std::move(prov), /*force=*/true);
  writer.write_results(results);
  writer.commit(wall_s);
}

// Figures of measured against predicted over a sweep, one per check id that every variant has.
std::vector<Figure> sweep_figures(const Scenario& s, const std::vector<VariantOutcome>& variants,
                                  const std::vector<Check>& checks, std::size_t first_variant) {
  std::vector<Figure> out;
  if (!s.sweep) return out;
  std::vector<double> xs;
  std::vector<const VariantOutcome*> vs;
  for (std::size_t i = first_variant; i < variants.size(); ++i) {
    if (variants[i].scenario != s.name || variants[i].state != VariantState::ran) continue;
    const auto it = std::find(s.sweep->labels.begin(), s.sweep->labels.end(), variants[i].label);
    const auto value = s.sweep->values[static_cast<std::size_t>(it - s.sweep->labels.begin())];
    try {
      xs.push_back(std::stod(value));
    } catch (const std::exception&) {
      return out;  // not a numeric sweep
    }
    vs.push_back(&variants[i]);
  }
  if (vs.size() < 2) return out;
  for (const auto& spec : s.checks) {
    std::vector<double> x, m, e, pr;
    std::string observable;
    for (std::size_t k = 0; k < vs.size(); ++k) {
      const std::string name = vs[k]->variant + "/" + spec.id;
      for (auto ci : vs[k]->checks)
        if (checks[ci].name == name && std::isfinite(checks[ci].measured)) {
          x.push_back(xs[k]);
          m.push_back(checks[ci].measured);
          e.push_back(checks[ci].stderr_);
          pr.push_back(checks[ci].predicted);
          observable = checks[ci].observable;
        }
    }
    if (x.size() < 2) continue;
    bool statistical = false;
    for (double err : e) statistical = statistical || err > 0;
    if (!statistical) continue;  // exact measurements (energy conservation): the table says it all
    Figure f;
    f.id = s.name + "_sweep_" + spec.id;
    f.title = fmt::format("{}: {} against {}", s.name, spec.id, s.sweep->key);
    f.xlabel = s.sweep->key;
    f.ylabel = observable;
    f.series.push_back(PlotSeries{"simulation", PlotStyle::points, x, m, e});
    bool any_prediction = false;
    for (double p : pr) any_prediction = any_prediction || std::isfinite(p);
    if (any_prediction) f.series.push_back(PlotSeries{"theory", PlotStyle::line, x, pr, {}});
    f.caption = "Measured value and standard error of each variant of the sweep, with the prediction.";
    out.push_back(std::move(f));
  }
  return out;
}

}  // namespace

const char* to_string(VariantState s) {
  switch (s) {
    case VariantState::ran:
      return "ran";
    case VariantState::skipped:
      return "skipped";
    case VariantState::error:
      return "error";
  }
  return "unknown";
}

std::map<Status, std::size_t> SuiteResult::counts() const {
  std::map<Status, std::size_t> out{{Status::pass, 0}, {Status::fail, 0}, {Status::deviation, 0}, {Status::skipped, 0}};
  for (const auto& c : checks) ++out[c.status()];
  return out;
}

bool SuiteResult::failed() const {
  return std::any_of(checks.begin(), checks.end(), [](const Check& c) { return c.status() == Status::fail; });
}

double estimated_collisions(const md::config::RunConfig& c) {
  if (!c.production.tau_max) return std::numeric_limits<double>::quiet_NaN();
  return static_cast<double>(c.ensemble.realisations) * static_cast<double>(c.system.N) *
         (c.equilibration.tau + *c.production.tau_max) / 2.0;
}

std::string safe_name(const std::string& name) {
  std::string out;
  for (char ch : name)
    out += (std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '.' || ch == '_') ? ch : '_';
  return out;
}

SuiteResult run_suite(const std::vector<Scenario>& scenarios, const Simulator& simulator, const SuiteOptions& options) {
  const auto t_suite = std::chrono::steady_clock::now();
  for (const auto& s : scenarios) validate_check_specs(s);
  SuiteResult result;
  result.tier = options.tier;
  result.simulator = simulator.name;
  result.simulator_description = simulator.description;
  result.synthetic = simulator.synthetic;
  std::set<std::string> figure_ids;
  auto unique_id = [&](std::string id) {
    id = safe_name(id);
    std::string candidate = id;
    for (int k = 2; figure_ids.count(candidate); ++k) candidate = fmt::format("{}_{}", id, k);
    figure_ids.insert(candidate);
    return candidate;
  };

  for (const auto& scenario : scenarios) {
    const std::size_t first_variant = result.variants.size();
    for (const auto& variant : scenario.variants(options.tier)) {
      if (!selected(options.only, scenario, variant)) continue;
      const auto t0 = std::chrono::steady_clock::now();
      VariantOutcome v;
      v.scenario = scenario.name;
      v.variant = variant.name;
      v.label = variant.label;
      v.title = scenario.title;
      v.rationale = scenario.rationale;
      v.requires_ = scenario.requires_;

      std::vector<std::string> extra = options.extra_overrides;
      extra.push_back("output.path=" + (options.results_directory / (safe_name(variant.name) + ".h5")).string());
      extra.push_back("checkpoint.interval=0");
      std::optional<md::config::RunConfig> config;
      std::string load_error;
      try {
        config = scenario.configuration(variant, extra).config;
      } catch (const md::config::ConfigError& e) {
        for (const auto& line : e.errors()) load_error += (load_error.empty() ? "" : "; ") + line;
      } catch (const std::exception& e) {
        load_error = e.what();
      }
      const auto missing = simulator.missing(scenario.requires_);
      std::string skip;
      if (!missing.empty()) {
        std::string list;
        for (const auto& m : missing) list += (list.empty() ? "" : ", ") + m;
        skip = fmt::format("skipped: not in this build (needs {})", list);
        if (!load_error.empty()) skip += "; this build does not know its configuration either: " + load_error;
      } else if (!simulator.simulate) {
        skip = "skipped: not in this build (" + simulator.description + ")";
      } else if (config && simulator.unavailable) {
        if (auto why = simulator.unavailable(*config)) skip = "skipped: not in this build (" + *why + ")";
      }

      if (config) {
        v.config_toml = md::config::to_toml(*config);
        v.d = config->system.d;
        v.N = config->system.N;
        v.realisations = config->ensemble.realisations;
        v.r = config->production.r;
        v.n = config->system.number_density();
        v.tau_max = config->production.tau_max.value_or(std::numeric_limits<double>::quiet_NaN());
        v.estimated_collisions = estimated_collisions(*config);
      }

      auto fail_all = [&](const std::string& why) {
        for (const auto& spec : scenario.checks) {
          Check c;
          c.name = variant.name + "/" + spec.id;
          c.scenario = variant.name;
          c.observable = find_check_kind(spec.kind).observable;
          c.note = why;
          v.checks.push_back(result.checks.size());
          result.checks.push_back(std::move(c));
        }
      };

      if (!skip.empty()) {
        v.state = VariantState::skipped;
        v.note = skip;
        for (const auto& spec : scenario.checks) {
          v.checks.push_back(result.checks.size());
          result.checks.push_back(
              skipped_check(variant.name + "/" + spec.id, variant.name, find_check_kind(spec.kind).observable, skip));
        }
        log(options, fmt::format("{:<40} {}", variant.name, skip));
      } else if (!config) {
        v.state = VariantState::error;
        v.note = "configuration error: " + load_error;
        fail_all(v.note);
        log(options, fmt::format("{:<40} error: {}", variant.name, v.note));
      } else {
        log(options, fmt::format("{:<40} running: N = {}, {} realisations, tau_max = {}, ~{:.3g} collisions",
                                 variant.name, v.N, v.realisations, v.tau_max, v.estimated_collisions));
        std::optional<md::io::EnsembleResults> results;
        try {
          results = simulator.simulate(*config);
        } catch (const std::exception& e) {
          v.state = VariantState::error;
          v.note = std::string("simulation failed: ") + e.what();
          fail_all(v.note);
        }
        if (results) {
          v.state = VariantState::ran;
          if (options.save_results) {
            try {
              std::filesystem::create_directories(options.results_directory);
              save(*config, *results, seconds_since(t0));
            } catch (const std::exception& e) {
              v.notes.push_back(std::string("could not save the results: ") + e.what());
            }
          }
          for (const auto& spec : scenario.checks) {
            CheckContext ctx{scenario, variant, *config, *results, spec, simulator.synthetic};
            CheckOutput out = run_check(ctx);
            for (auto& c : out.checks) {
              v.checks.push_back(result.checks.size());
              result.checks.push_back(std::move(c));
            }
            for (auto& f : out.figures) {
              f.id = unique_id(variant.name + "_" + spec.id);
              v.figures.push_back(std::move(f));
            }
            v.notes.insert(v.notes.end(), out.notes.begin(), out.notes.end());
          }
        }
        v.wall_s = seconds_since(t0);
        log(options, fmt::format("{:<40} {} in {:.1f} s", variant.name, to_string(v.state), v.wall_s));
      }
      result.variants.push_back(std::move(v));
    }
    for (auto& f : sweep_figures(scenario, result.variants, result.checks, first_variant)) {
      f.id = unique_id(f.id);
      result.summary_figures.push_back(std::move(f));
    }
  }
  // A name in `only` that selects nothing is a typo, not an empty suite.
  for (const auto& name : options.only) {
    bool found = false;
    for (const auto& s : scenarios)
      for (const auto& v : s.variants(options.tier)) found = found || s.name == name || v.name == name;
    if (!found)
      throw ScenarioError(fmt::format("no scenario or variant called \"{}\" in the {} tier (haff validate --list)",
                                      name, to_string(options.tier)));
  }
  compare_solvers(scenarios, result);
  result.tolerances = assign_tolerances(result.checks, options.suite_false_alarm);
  result.wall_s = seconds_since(t_suite);
  return result;
}

}  // namespace haff::validation
