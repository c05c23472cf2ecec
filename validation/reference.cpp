#include "validation/reference.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <stdexcept>

#include <fmt/format.h>

#include "haff/git_commit.hpp"
#include "haff/version.hpp"
#include "md/io/provenance.hpp"
#include "validation/tolerance.hpp"

namespace haff::validation {

namespace {
nlohmann::json number(double x) {
  return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
}
double read_number(const nlohmann::json& j, const char* key) {
  if (!j.contains(key) || j[key].is_null()) return std::numeric_limits<double>::quiet_NaN();
  return j[key].get<double>();
}
}  // namespace

std::vector<ReferenceEntry> measurements_of(const SuiteResult& suite) {
  std::vector<ReferenceEntry> out;
  for (const auto& c : suite.checks)
    out.push_back(ReferenceEntry{c.name, c.observable, c.measured, c.stderr_, c.dof, c.skipped});
  return out;
}

std::vector<ReferenceEntry> measurements_of(const nlohmann::json& summary) {
  if (!summary.contains("checks") || !summary["checks"].is_array())
    throw std::invalid_argument("not a validation summary: no list \"checks\"");
  // The degrees of freedom are in the parallel `details` list; skipped checks in `skipped`.
  std::map<std::string, double> dof;
  if (summary.contains("details") && summary["details"].is_array())
    for (const auto& d : summary["details"]) dof[d.at("name").get<std::string>()] = read_number(d, "dof");
  std::vector<ReferenceEntry> out;
  for (const auto& c : summary["checks"]) {
    const auto name = c.at("name").get<std::string>();
    const auto it = dof.find(name);
    out.push_back(ReferenceEntry{name, c.value("observable", ""), read_number(c, "measured"), read_number(c, "stderr"),
                                 it == dof.end() ? std::numeric_limits<double>::quiet_NaN() : it->second,
                                 c.value("status", "") == "skipped"});
  }
  if (summary.contains("skipped") && summary["skipped"].is_array())
    for (const auto& c : summary["skipped"])
      out.push_back(ReferenceEntry{c.at("name").get<std::string>(), c.value("observable", ""),
                                   std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN(),
                                   std::numeric_limits<double>::quiet_NaN(), true});
  return out;
}

Reference make_reference(const SuiteResult& suite, const std::string& command, bool allow_synthetic) {
  if (suite.synthetic && !allow_synthetic)
    throw std::invalid_argument(
        "refusing to write a reference from synthetic data: references must come from simulations");
  Reference r;
  r.tier = to_string(suite.tier);
  r.command = command;
  r.git_commit = haff::git_commit;
  r.haff_version = haff::version;
  r.created = md::io::utc_now();
  r.simulator = suite.simulator;
  r.synthetic = suite.synthetic;
  for (const auto& e : measurements_of(suite))
    if (!e.skipped && std::isfinite(e.measured) && std::isfinite(e.stderr_) && e.stderr_ > 0) r.entries.push_back(e);
  return r;
}

nlohmann::json to_json(const Reference& r) {
  nlohmann::json entries = nlohmann::json::array();
  for (const auto& e : r.entries)
    entries.push_back({{"name", e.name},
                       {"observable", e.observable},
                       {"measured", number(e.measured)},
                       {"stderr", number(e.stderr_)},
                       {"dof", number(e.dof)}});
  return {{"format", "haff validation reference"},
          {"format_version", 1},
          {"tier", r.tier},
          {"command", r.command},
          {"git_commit", r.git_commit},
          {"haff_version", r.haff_version},
          {"created", r.created},
          {"simulator", r.simulator},
          {"synthetic", r.synthetic},
          {"entries", entries}};
}

Reference reference_from_json(const nlohmann::json& j) {
  if (j.value("format", "") != "haff validation reference")
    throw std::invalid_argument("not a haff validation reference (format key missing)");
  Reference r;
  r.tier = j.value("tier", "");
  r.command = j.value("command", "");
  r.git_commit = j.value("git_commit", "");
  r.haff_version = j.value("haff_version", "");
  r.created = j.value("created", "");
  r.simulator = j.value("simulator", "");
  r.synthetic = j.value("synthetic", false);
  for (const auto& e : j.at("entries"))
    r.entries.push_back(ReferenceEntry{e.at("name").get<std::string>(), e.value("observable", ""),
                                       read_number(e, "measured"), read_number(e, "stderr"), read_number(e, "dof"),
                                       false});
  return r;
}

void write_reference(const Reference& r, const std::filesystem::path& file) {
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
  std::ofstream out(file);
  if (!out) throw std::runtime_error("cannot write " + file.string());
  out << to_json(r).dump(2) << '\n';
}

Reference read_reference(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read the reference " + file.string());
  try {
    return reference_from_json(nlohmann::json::parse(in));
  } catch (const std::exception& e) {
    throw std::runtime_error(fmt::format("{}: {}", file.string(), e.what()));
  }
}

std::vector<Check> compare_with_reference(const std::vector<ReferenceEntry>& current, const Reference& reference,
                                          double suite_false_alarm) {
  std::map<std::string, const ReferenceEntry*> now;
  for (const auto& e : current) now[e.name] = &e;
  std::vector<Check> out;
  for (const auto& ref : reference.entries) {
    Check c;
    c.name = "regression/" + ref.name;
    c.scenario = "regression";
    c.observable = ref.observable;
    c.predicted = ref.measured;
    c.prediction = fmt::format("the reference value {} +- {} ({} tier, commit {}, {})", ref.measured, ref.stderr_,
                               reference.tier, reference.git_commit, reference.created);
    const auto it = now.find(ref.name);
    if (it == now.end()) {
      c.note = "the reference has this check but this run does not";
      out.push_back(std::move(c));
      continue;
    }
    const auto& cur = *it->second;
    if (cur.skipped) {
      c.skipped = true;
      c.note = "skipped in this run";
      out.push_back(std::move(c));
      continue;
    }
    c.measured = cur.measured;
    const double v1 = cur.stderr_ * cur.stderr_, v2 = ref.stderr_ * ref.stderr_;
    c.stderr_ = std::sqrt(v1 + v2);
    c.distribution = Distribution::student_t;
    // Welch-Satterthwaite degrees of freedom of the difference of two means.
    const double d1 = std::isfinite(cur.dof) && cur.dof > 0 ? cur.dof : 1e9;
    const double d2 = std::isfinite(ref.dof) && ref.dof > 0 ? ref.dof : 1e9;
    c.dof = (v1 + v2) * (v1 + v2) / (v1 * v1 / d1 + v2 * v2 / d2);
    if (!std::isfinite(c.dof)) c.dof = std::min(d1, d2);
    c.estimator = "this run's measurement; stderr = sqrt(se_now^2 + se_ref^2), Welch-Satterthwaite dof";
    out.push_back(std::move(c));
  }
  assign_tolerances(out, suite_false_alarm);
  return out;
}

}  // namespace haff::validation
