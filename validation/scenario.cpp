#include "validation/scenario.hpp"

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace haff::validation {

namespace {

constexpr const char* allowed_validation_keys[] = {"title", "rationale", "requires", "tiers",
                                                   "sweep", "checks",    "compare"};

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& what) {
  throw ScenarioError(fmt::format("{}: {}", file.string(), what));
}

std::string required_string(const toml::table& t, std::string_view key, const std::filesystem::path& file,
                            std::string_view where) {
  const auto* n = t.get(key);
  if (!n) fail(file, fmt::format("{}.{} is required", where, key));
  if (!n->is_string()) fail(file, fmt::format("{}.{} must be a string", where, key));
  return std::string(*n->value<std::string>());
}

// Leaves of a table as "dotted.key=value" overrides.
void flatten(const toml::table& t, const std::string& prefix, std::vector<std::string>& out) {
  for (const auto& [k, v] : t) {
    const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (const auto* sub = v.as_table())
      flatten(*sub, key, out);
    else
      out.push_back(key + "=" + toml_value_text(v));
  }
}

std::string key_of(const std::string& override_text) {
  return override_text.substr(0, override_text.find('='));
}

// The file's text with every [validation...] section blanked out line by line, so that the
// run-configuration part keeps the file's line numbers in error messages. Returns nullopt when
// the textual cut is not exactly the table minus "validation" (e.g. dotted validation.* keys at
// the root), and the caller falls back to serialising the table.
std::optional<std::string> blank_validation_sections(std::string_view text, const toml::table& expected) {
  std::istringstream in{std::string(text)};
  std::ostringstream out;
  std::string line;
  bool inside = false;
  while (std::getline(in, line)) {
    const auto b = line.find_first_not_of(" \t");
    if (b != std::string::npos && line[b] == '[') {
      std::string header = line.substr(b);
      header.erase(0, header.find_first_not_of("[ \t"));
      inside = header.rfind("validation", 0) == 0 &&
               (header.size() == 10 || header[10] == ']' || header[10] == '.' || header[10] == ' ');
    }
    out << (inside ? "" : line) << '\n';
  }
  try {
    const toml::table stripped = toml::parse(out.str());
    if (stripped == expected) return out.str();
  } catch (const toml::parse_error&) {
  }
  return std::nullopt;
}

std::string serialise(const toml::table& t) {
  std::vector<std::string> lines;
  flatten(t, "", lines);
  std::string text;
  for (const auto& l : lines) {
    const auto eq = l.find('=');
    text += l.substr(0, eq) + " = " + l.substr(eq + 1) + "\n";
  }
  return text;
}

}  // namespace

const char* to_string(Tier t) {
  switch (t) {
    case Tier::quick:
      return "quick";
    case Tier::standard:
      return "standard";
    case Tier::full:
      return "full";
  }
  return "unknown";
}

Tier parse_tier(const std::string& text) {
  if (text == "quick") return Tier::quick;
  if (text == "standard") return Tier::standard;
  if (text == "full") return Tier::full;
  throw std::invalid_argument(fmt::format("unknown tier \"{}\": the tiers are quick, standard and full", text));
}

std::string toml_value_text(const toml::node& node) {
  if (const auto* s = node.as_string()) return nlohmann::json(s->get()).dump();
  if (const auto* i = node.as_integer()) return fmt::format("{}", i->get());
  if (const auto* f = node.as_floating_point()) {
    const double x = f->get();
    if (std::isnan(x)) return "nan";
    if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
    std::string s = fmt::format("{}", x);
    if (s.find_first_of(".eE") == std::string::npos) s += ".0";
    return s;
  }
  if (const auto* b = node.as_boolean()) return b->get() ? "true" : "false";
  if (const auto* a = node.as_array()) {
    std::string s = "[";
    for (std::size_t k = 0; k < a->size(); ++k) s += (k ? ", " : "") + toml_value_text(*a->get(k));
    return s + "]";
  }
  if (const auto* t = node.as_table()) {
    std::string s = "{";
    bool first = true;
    for (const auto& [k, v] : *t) {
      s += (first ? "" : ", ") + std::string(k.str()) + " = " + toml_value_text(v);
      first = false;
    }
    return s + "}";
  }
  throw std::invalid_argument("unsupported TOML value (dates and times are not used in configurations)");
}

std::vector<Variant> Scenario::variants(Tier t) const {
  std::vector<Variant> out;
  const auto tier = tier_overrides.find(t);
  if (tier == tier_overrides.end()) return out;
  if (!sweep) {
    out.push_back(Variant{name, "", tier->second});
    return out;
  }
  std::vector<std::size_t> indices;
  if (const auto s = sweep->subsets.find(t); s != sweep->subsets.end())
    indices = s->second;
  else
    for (std::size_t i = 0; i < sweep->values.size(); ++i) indices.push_back(i);
  for (auto i : indices) {
    Variant v;
    v.label = sweep->labels[i];
    v.name = name + "[" + v.label + "]";
    v.overrides.push_back(sweep->key + "=" + sweep->values[i]);
    v.overrides.insert(v.overrides.end(), tier->second.begin(), tier->second.end());
    out.push_back(std::move(v));
  }
  return out;
}

md::config::Loaded Scenario::configuration(const Variant& v, const std::vector<std::string>& extra) const {
  std::vector<std::string> overrides = v.overrides;
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  return md::config::load_string(run_toml, file.string(), overrides);
}

Scenario parse_scenario(std::string_view text, const std::filesystem::path& file) {
  toml::table root;
  try {
    root = toml::parse(text, file.string());
  } catch (const toml::parse_error& e) {
    fail(file, fmt::format("line {}: TOML syntax error: {}", e.source().begin.line, e.description()));
  }
  Scenario s;
  s.file = file;
  s.name = file.stem().string();
  const auto* vnode = root.get("validation");
  if (!vnode || !vnode->is_table())
    fail(file, "a scenario needs a [validation] table (title, rationale, tiers, checks)");
  const toml::table v = *vnode->as_table();
  for (const auto& [k, _] : v)
    if (std::find(std::begin(allowed_validation_keys), std::end(allowed_validation_keys), k.str()) ==
        std::end(allowed_validation_keys))
      fail(file,
           fmt::format("unknown key validation.{}; [validation] allows: title, rationale, requires, tiers, sweep, "
                       "checks, compare",
                       k.str()));
  s.title = required_string(v, "title", file, "validation");
  s.rationale = required_string(v, "rationale", file, "validation");
  if (const auto* req = v.get("requires")) {
    const auto* a = req->as_array();
    if (!a) fail(file, "validation.requires must be an array of capability names");
    for (const auto& e : *a) {
      if (!e.is_string()) fail(file, "validation.requires must be an array of strings");
      s.requires_.emplace_back(*e.value<std::string>());
    }
  }

  if (const auto* cmp = v.get("compare")) {
    const auto* t = cmp->as_table();
    if (!t) fail(file, "validation.compare must be a table with scenario and checks");
    for (const auto& [k, node] : *t)
      if (k.str() != "scenario" && k.str() != "checks")
        fail(file, fmt::format("unknown key validation.compare.{}; allowed: scenario, checks", k.str()));
    Comparison c;
    c.scenario = required_string(*t, "scenario", file, "validation.compare");
    const auto* ids = t->get("checks");
    if (!ids || !ids->is_array() || ids->as_array()->empty())
      fail(file, "validation.compare.checks must be a non-empty array of check ids");
    for (const auto& e : *ids->as_array()) {
      if (!e.is_string()) fail(file, "validation.compare.checks must be an array of strings");
      c.checks.emplace_back(*e.value<std::string>());
    }
    s.compare = std::move(c);
  }

  const auto* tiers = v.get("tiers");
  if (!tiers || !tiers->is_table())
    fail(file, "validation.tiers must have a table for at least one tier (quick, standard, full)");
  for (const auto& [k, node] : *tiers->as_table()) {
    Tier t;
    try {
      t = parse_tier(std::string(k.str()));
    } catch (const std::invalid_argument& e) {
      fail(file, fmt::format("validation.tiers: {}", e.what()));
    }
    if (!node.is_table()) fail(file, fmt::format("validation.tiers.{} must be a table of configuration keys", k.str()));
    std::vector<std::string> overrides;
    flatten(*node.as_table(), "", overrides);
    std::set<std::string> keys;
    for (const auto& o : overrides)
      if (!keys.insert(key_of(o)).second)
        fail(file, fmt::format("validation.tiers.{} sets {} twice", k.str(), key_of(o)));
    s.tier_overrides[t] = std::move(overrides);
  }

  if (const auto* sw = v.get("sweep")) {
    const auto* t = sw->as_table();
    if (!t) fail(file, "validation.sweep must be a table (key, values, labels)");
    Sweep sweep;
    sweep.key = required_string(*t, "key", file, "validation.sweep");
    const auto* values = t->get("values");
    if (!values || !values->is_array() || values->as_array()->empty())
      fail(file, "validation.sweep.values must be a non-empty array");
    for (const auto& e : *values->as_array()) sweep.values.push_back(toml_value_text(e));
    if (const auto* labels = t->get("labels")) {
      const auto* a = labels->as_array();
      if (!a || a->size() != sweep.values.size())
        fail(file, "validation.sweep.labels must be an array with one string per value");
      for (const auto& e : *a) {
        if (!e.is_string()) fail(file, "validation.sweep.labels must be strings");
        sweep.labels.emplace_back(*e.value<std::string>());
      }
    } else {
      const std::string short_key = sweep.key.substr(sweep.key.rfind('.') + 1);
      for (const auto& val : sweep.values) sweep.labels.push_back(short_key + "=" + val);
    }
    if (std::set<std::string>(sweep.labels.begin(), sweep.labels.end()).size() != sweep.labels.size())
      fail(file, "validation.sweep.labels must be distinct");
    for (const auto& [k, node] : *t) {
      const std::string key(k.str());
      if (key == "key" || key == "values" || key == "labels") continue;
      Tier tier;
      try {
        tier = parse_tier(key);
      } catch (const std::invalid_argument&) {
        fail(file, fmt::format("unknown key validation.sweep.{}; allowed: key, values, labels and a subset of the "
                               "values per tier (quick, standard, full)",
                               key));
      }
      const auto* a = node.as_array();
      if (!a) fail(file, fmt::format("validation.sweep.{} must be an array of values", key));
      std::vector<std::size_t> subset;
      for (const auto& e : *a) {
        const auto value_text = toml_value_text(e);
        const auto it = std::find(sweep.values.begin(), sweep.values.end(), value_text);
        if (it == sweep.values.end())
          fail(file, fmt::format("validation.sweep.{}: {} is not one of validation.sweep.values", key, value_text));
        subset.push_back(static_cast<std::size_t>(it - sweep.values.begin()));
      }
      sweep.subsets[tier] = std::move(subset);
    }
    for (const auto& [tier, overrides] : s.tier_overrides)
      for (const auto& o : overrides)
        if (key_of(o) == sweep.key)
          fail(file, fmt::format("validation.tiers.{} overrides the swept key {}", to_string(tier), sweep.key));
    s.sweep = std::move(sweep);
  }

  const auto* checks = v.get("checks");
  if (!checks || !checks->is_array_of_tables() || checks->as_array()->empty())
    fail(file, "a scenario needs at least one [[validation.checks]] entry");
  std::set<std::string> ids;
  std::size_t index = 0;
  for (const auto& e : *checks->as_array()) {
    const auto& t = *e.as_table();
    CheckSpec spec;
    spec.index = index++;
    spec.kind = required_string(t, "kind", file, fmt::format("validation.checks[{}]", spec.index));
    spec.id =
        t.contains("id") ? required_string(t, "id", file, fmt::format("validation.checks[{}]", spec.index)) : spec.kind;
    if (!ids.insert(spec.id).second)
      fail(file, fmt::format("two checks are called \"{}\": give one of them an id", spec.id));
    spec.params = t;
    spec.params.erase("kind");
    spec.params.erase("id");
    s.checks.push_back(std::move(spec));
  }

  toml::table run = root;
  run.erase("validation");
  if (auto blanked = blank_validation_sections(text, run))
    s.run_toml = std::move(*blanked);
  else
    s.run_toml = serialise(run);
  return s;
}

Scenario load_scenario(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ScenarioError(fmt::format("cannot read the scenario file {}", file.string()));
  std::ostringstream text;
  text << in.rdbuf();
  return parse_scenario(text.str(), file);
}

std::vector<Scenario> load_scenarios(const std::filesystem::path& directory) {
  if (!std::filesystem::is_directory(directory))
    throw ScenarioError(fmt::format("the scenario directory {} does not exist", directory.string()));
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(directory))
    if (e.is_regular_file() && e.path().extension() == ".toml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  std::vector<Scenario> out;
  for (const auto& f : files) out.push_back(load_scenario(f));
  return out;
}

}  // namespace haff::validation
