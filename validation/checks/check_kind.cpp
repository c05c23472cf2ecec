#include "validation/checks/check_kind.hpp"

#include <algorithm>
#include <cmath>
#include <exception>

#include <fmt/format.h>

#include "validation/series.hpp"

namespace haff::validation {

Params::Params(const toml::table& table, std::string where) : table_(table), where_(std::move(where)) {}

bool Params::has(std::string_view key) const {
  return table_.contains(key);
}

const toml::node* Params::get(std::string_view key) {
  used_.insert(std::string(key));
  return table_.get(key);
}

double Params::number(std::string_view key, std::optional<double> fallback) {
  const auto* n = get(key);
  if (!n) {
    if (fallback) return *fallback;
    throw std::invalid_argument(fmt::format("{}: parameter {} is required", where_, key));
  }
  if (auto v = n->value<double>()) return *v;
  throw std::invalid_argument(fmt::format("{}: parameter {} must be a number", where_, key));
}

std::optional<double> Params::optional_number(std::string_view key) {
  if (!has(key)) {
    used_.insert(std::string(key));
    return std::nullopt;
  }
  return number(key);
}

long long Params::integer(std::string_view key, std::optional<long long> fallback) {
  const auto* n = get(key);
  if (!n) {
    if (fallback) return *fallback;
    throw std::invalid_argument(fmt::format("{}: parameter {} is required", where_, key));
  }
  if (const auto* i = n->as_integer()) return i->get();
  throw std::invalid_argument(fmt::format("{}: parameter {} must be an integer", where_, key));
}

std::string Params::text(std::string_view key, std::optional<std::string> fallback) {
  const auto* n = get(key);
  if (!n) {
    if (fallback) return *fallback;
    throw std::invalid_argument(fmt::format("{}: parameter {} is required", where_, key));
  }
  if (const auto* s = n->as_string()) return s->get();
  throw std::invalid_argument(fmt::format("{}: parameter {} must be a string", where_, key));
}

bool Params::flag(std::string_view key, std::optional<bool> fallback) {
  const auto* n = get(key);
  if (!n) {
    if (fallback) return *fallback;
    throw std::invalid_argument(fmt::format("{}: parameter {} is required", where_, key));
  }
  if (const auto* b = n->as_boolean()) return b->get();
  throw std::invalid_argument(fmt::format("{}: parameter {} must be true or false", where_, key));
}

std::vector<double> Params::numbers(std::string_view key, std::optional<std::vector<double>> fallback) {
  const auto* n = get(key);
  if (!n) {
    if (fallback) return *fallback;
    throw std::invalid_argument(fmt::format("{}: parameter {} is required", where_, key));
  }
  const auto* a = n->as_array();
  if (!a) throw std::invalid_argument(fmt::format("{}: parameter {} must be an array of numbers", where_, key));
  std::vector<double> out;
  for (const auto& e : *a) {
    auto v = e.value<double>();
    if (!v) throw std::invalid_argument(fmt::format("{}: parameter {} must be an array of numbers", where_, key));
    out.push_back(*v);
  }
  return out;
}

std::vector<std::string> Params::texts(std::string_view key, std::optional<std::vector<std::string>> fallback) {
  const auto* n = get(key);
  if (!n) {
    if (fallback) return *fallback;
    throw std::invalid_argument(fmt::format("{}: parameter {} is required", where_, key));
  }
  const auto* a = n->as_array();
  if (!a) throw std::invalid_argument(fmt::format("{}: parameter {} must be an array of strings", where_, key));
  std::vector<std::string> out;
  for (const auto& e : *a) {
    const auto* s = e.as_string();
    if (!s) throw std::invalid_argument(fmt::format("{}: parameter {} must be an array of strings", where_, key));
    out.push_back(s->get());
  }
  return out;
}

void Params::finish() const {
  std::string unknown;
  for (const auto& [k, _] : table_)
    if (!used_.count(std::string(k.str()))) unknown += (unknown.empty() ? "" : ", ") + std::string(k.str());
  if (!unknown.empty()) throw std::invalid_argument(fmt::format("{}: unknown parameter(s) {}", where_, unknown));
}

std::string CheckContext::name(const std::string& suffix) const {
  return variant.name + "/" + spec.id + (suffix.empty() ? "" : "/" + suffix);
}

const std::vector<std::string>& common_parameters() {
  static const std::vector<std::string> names{"model_relative", "model_absolute", "model_source", "deviation",
                                              "deviation_reason"};
  return names;
}

const CheckKind& find_check_kind(std::string_view kind) {
  for (const auto& k : check_kinds())
    if (k.kind == kind) return k;
  std::string list;
  for (const auto& k : check_kinds()) list += (list.empty() ? "" : ", ") + k.kind;
  throw std::invalid_argument(fmt::format("unknown check kind \"{}\"; the kinds are: {}", kind, list));
}

void validate_check_specs(const Scenario& scenario) {
  for (const auto& spec : scenario.checks) {
    const std::string where = fmt::format("{}: check \"{}\"", scenario.file.string(), spec.id);
    const CheckKind* kind = nullptr;
    try {
      kind = &find_check_kind(spec.kind);
    } catch (const std::invalid_argument& e) {
      throw ScenarioError(fmt::format("{}: {}", where, e.what()));
    }
    for (const auto& [k, v] : spec.params) {
      const std::string key(k.str());
      const auto& own = kind->parameters;
      const auto& common = common_parameters();
      if (std::find(own.begin(), own.end(), key) == own.end() &&
          std::find(common.begin(), common.end(), key) == common.end()) {
        std::string list;
        for (const auto& p : own) list += (list.empty() ? "" : ", ") + p;
        throw ScenarioError(
            fmt::format("{}: unknown parameter {} for kind {} (its parameters: {}; and for every kind: "
                        "model_relative, model_absolute, model_source, deviation, deviation_reason)",
                        where, key, spec.kind, list));
      }
    }
    const bool declares_model = spec.params.contains("model_relative") || spec.params.contains("model_absolute");
    if (declares_model != spec.params.contains("model_source"))
      throw ScenarioError(
          fmt::format("{}: model_relative/model_absolute and model_source go together: every model term "
                      "states its source",
                      where));
    if (spec.params.contains("deviation") != spec.params.contains("deviation_reason"))
      throw ScenarioError(
          fmt::format("{}: deviation = true needs deviation_reason (why the theory is not expected to hold)", where));
  }
}

CheckOutput run_check(const CheckContext& ctx) {
  CheckOutput out;
  const std::string where = fmt::format("{} check \"{}\"", ctx.variant.name, ctx.spec.id);
  Params p(ctx.spec.params, where);
  const CheckKind* kind = nullptr;
  try {
    kind = &find_check_kind(ctx.spec.kind);
    // The common parameters first, so that the kind's finish() sees them as used.
    const double model_relative = p.number("model_relative", 0.0);
    const double model_absolute = p.number("model_absolute", 0.0);
    const std::string model_source = p.text("model_source", "");
    const bool deviation = p.flag("deviation", false);
    const std::string deviation_reason = p.text("deviation_reason", "");
    if (model_relative < 0 || model_absolute < 0)
      throw std::invalid_argument(where + ": model_relative and model_absolute must be >= 0");
    kind->run(ctx, p, out);
    p.finish();
    for (auto& c : out.checks) {
      if (c.scenario.empty()) c.scenario = ctx.variant.name;
      if (model_relative > 0 || model_absolute > 0)
        c.model.push_back(ModelTerm{model_relative * std::abs(c.predicted) + model_absolute, model_source});
      if (deviation) {
        c.expect_agreement = false;
        c.note = c.note.empty() ? deviation_reason : deviation_reason + " " + c.note;
      }
    }
  } catch (const std::exception& e) {
    // Keep what was produced before the failure, and record the failure itself as a failed check.
    Check failed;
    failed.name = ctx.name();
    failed.scenario = ctx.variant.name;
    failed.observable = kind ? kind->observable : ctx.spec.kind;
    failed.note = std::string("could not be evaluated: ") + e.what();
    out.checks.push_back(std::move(failed));
  }
  return out;
}

}  // namespace haff::validation
