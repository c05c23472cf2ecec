// TOML -> RunConfig: overrides, key and type checks, bounds, resolution of derived defaults and the
// checks that involve several keys (md/config/validate.cpp). Errors are collected, not thrown one
// by one, so a user sees every problem of a file in one go.
#include "md/config/load.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <system_error>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "md/config/schema.hpp"
#include "md/config/validate.hpp"
#include "md/config/work_estimate.hpp"

namespace haff::md::config {

namespace {

std::string join_lines(const std::vector<std::string>& errors) {
  std::string out =
      errors.size() == 1 ? "configuration error:" : fmt::format("{} configuration errors:", errors.size());
  for (const auto& e : errors) out += "\n  " + e;
  return out;
}

// " (file.toml:12)" or " (--set)": where a value came from.
std::string where(const toml::node& node) {
  const auto& src = node.source();
  if (!src.path) return "";
  if (*src.path == "--set") return " (--set)";
  return fmt::format(" ({}:{})", *src.path, src.begin.line);
}

std::string type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a float";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::date:
      return "a date";
    case toml::node_type::time:
      return "a time";
    case toml::node_type::date_time:
      return "a date-time";
    default:
      return "nothing";
  }
}

std::string expected_name(Kind k) {
  switch (k) {
    case Kind::boolean:
      return "a boolean (true or false)";
    case Kind::integer:
      return "an integer";
    case Kind::real:
      return "a float";
    case Kind::string:
      return "a string";
    case Kind::real_list:
      return "an array of floats";
    case Kind::string_list:
      return "an array of strings";
  }
  return "?";
}

// The value as the user wrote it, for messages.
std::string text_of(const toml::node& n) {
  if (auto v = n.as_floating_point()) return format_real(v->get());
  if (auto v = n.as_integer()) return fmt::format("{}", v->get());
  if (auto v = n.as_string()) return quote_toml(v->get());
  if (auto v = n.as_boolean()) return v->get() ? "true" : "false";
  if (auto v = n.as_array()) {
    std::ostringstream os;
    os << toml::toml_formatter(*v, toml::format_flags::none);
    return os.str();
  }
  if (n.is_table()) return "{...}";
  return "<" + type_name(n) + ">";
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

// The closest candidate if it is close enough to be a plausible typo.
std::string suggestion(std::string_view word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  return best;
}

// Names allowed directly inside a table ("" = top level): its keys and sub-tables.
std::vector<std::string> children_of(const std::string& table) {
  std::vector<std::string> out;
  auto add = [&out](std::string s) {
    if (std::find(out.begin(), out.end(), s) == out.end()) out.push_back(std::move(s));
  };
  const std::string prefix = table.empty() ? "" : table + ".";
  for (const auto& k : schema()) {
    if (k.path.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string rest = k.path.substr(prefix.size());
    add(rest.substr(0, rest.find('.')));
  }
  return out;
}

bool is_table_path(const std::string& path) {
  for (const auto& s : sections())
    if (s == path || s.compare(0, path.size() + 1, path + ".") == 0) return true;
  return false;
}

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + items[i];
  return out;
}

class Reader {
 public:
  std::vector<std::string> errors;
  std::set<std::string> bad;    // keys with an error: the checks across keys skip them
  std::set<std::string> given;  // keys present in the file or --set
  std::map<std::string, Value> values;

  // Errors in the order of the lines they refer to (the TOML table itself is sorted by key),
  // with --set overrides after the file.
  [[nodiscard]] std::vector<std::string> errors_by_line() const {
    std::vector<std::size_t> index(errors.size());
    for (std::size_t i = 0; i < index.size(); ++i) index[i] = i;
    std::stable_sort(index.begin(), index.end(), [this](std::size_t a, std::size_t b) { return order[a] < order[b]; });
    std::vector<std::string> out;
    for (std::size_t i : index) out.push_back(errors[i]);
    return out;
  }

  void walk(const toml::table& table, const std::string& prefix) {
    for (auto&& [key, node] : table) {
      walk_one(key, node, prefix);
      const auto& src = node.source();
      const bool from_set = src.path && *src.path == "--set";
      while (order.size() < errors.size()) order.emplace_back(from_set ? 1 : 0, src.begin.line);
    }
  }

 private:
  std::vector<std::pair<int, std::uint32_t>> order;  // (from --set, line) of each error

  void walk_one(const toml::key& key, const toml::node& node, const std::string& prefix) {
    const std::string path = prefix.empty() ? std::string(key.str()) : prefix + "." + std::string(key.str());
    if (path == "system.species" && node.is_array()) {
      read_species(*node.as_array());
    } else if (path == "production.r" && node.is_array()) {
      read_matrix(*find_key("production.r_matrix"), "production.r", *node.as_array());
      given.insert("production.r");
    } else if (const KeySpec* spec = find_key(path)) {
      read_key(*spec, node);
    } else if (!is_table_path(path)) {
      unknown(path, prefix, node);
    } else if (const auto* sub = node.as_table()) {
      walk(*sub, path);
    } else {
      errors.push_back(fmt::format("{} = {} must be a table ([{}] with keys {}), not {}{}", path, text_of(node), path,
                                   join(children_of(path)), type_name(node), where(node)));
    }
  }

  // [[system.species]]: one table per species, read into the columns system.species.<key>
  // (md/config/config.hpp), each entry checked against its column's spec and named by its table:
  // system.species[1].mass. The checks across species (sums, counts, names) are validate.cpp's.
  void read_species(const toml::array& tables) {
    static const std::vector<std::string> keys{"name", "mass", "sigma", "fraction", "N"};
    const std::size_t errors_before = errors.size();
    if (tables.empty()) {
      fail(*find_key("system.species.name"),
           "system.species is empty: give one [[system.species]] table per species, or leave it out for one species");
      return;
    }
    std::map<std::string, std::vector<const toml::node*>> columns;
    for (std::size_t i = 0; i < tables.size(); ++i) {
      const toml::node& item = *tables.get(i);
      const auto* table = item.as_table();
      if (!table) {
        errors.push_back(
            fmt::format("system.species[{}] = {} must be a table ([[system.species]] with keys {}), not "
                        "{}{}",
                        i, text_of(item), join(keys), type_name(item), where(item)));
        bad.insert("system.species.name");
        continue;
      }
      for (auto&& [k, node] : *table) {
        const std::string leaf(k.str());
        if (std::find(keys.begin(), keys.end(), leaf) == keys.end()) {
          const std::string guess = suggestion(leaf, keys);
          errors.push_back(fmt::format("unknown key \"system.species[{}].{}\"{}; [[system.species]] allows: {}{}", i,
                                       leaf, guess.empty() ? "" : " (did you mean \"" + guess + "\"?)", join(keys),
                                       where(node)));
          bad.insert("system.species.name");
          continue;
        }
        auto& column = columns[leaf];
        column.resize(tables.size(), nullptr);
        column[i] = &node;
      }
    }
    for (const auto& leaf : keys) {
      const KeySpec& spec = *find_key("system.species." + leaf);
      const auto found = columns.find(leaf);
      if (found == columns.end()) continue;
      given.insert(spec.path);
      std::vector<double> numbers;
      std::vector<std::string> names;
      for (std::size_t i = 0; i < tables.size(); ++i) {
        const toml::node* n = found->second[i];
        const std::string item = fmt::format("system.species[{}].{}", i, leaf);
        if (!n) {
          fail(spec, fmt::format("{} is missing: give `{}` for every species or for none{}", item, leaf,
                                 where(*tables.get(i))));
          continue;
        }
        if (spec.kind == Kind::string_list) {
          if (const auto s = n->as_string())
            names.push_back(s->get());
          else
            fail(spec, fmt::format("{} = {} has the wrong type: expected a string, got {}{}", item, text_of(*n),
                                   type_name(*n), where(*n)));
          continue;
        }
        double x;
        if (auto f = n->as_floating_point())
          x = f->get();
        else if (auto k = n->as_integer())
          x = static_cast<double>(k->get());
        else {
          fail(spec, fmt::format("{} = {} has the wrong type: expected a number, got {}{}", item, text_of(*n),
                                 type_name(*n), where(*n)));
          continue;
        }
        if (!std::isfinite(x) || !spec.admits(x)) {
          fail(spec, fmt::format("{} = {} is outside {}{}", item, text_of(*n), spec.interval_text(), where(*n)));
          continue;
        }
        if (leaf == "N" && x != std::floor(x)) {
          fail(spec, fmt::format("{} = {} is not a whole number of particles{}", item, text_of(*n), where(*n)));
          continue;
        }
        numbers.push_back(x);
      }
      if (errors.size() != errors_before) continue;
      if (spec.kind == Kind::string_list)
        values[spec.path] = std::move(names);
      else
        values[spec.path] = std::move(numbers);
    }
    if (tables.size() > 0 && !columns.count("name") && errors.size() == errors_before)
      fail(*find_key("system.species.name"), "system.species[0].name is missing: every species needs a name");
    for (const char* leaf : {"mass", "sigma"})
      if (tables.size() > 0 && !columns.count(leaf) && errors.size() == errors_before)
        fail(*find_key(std::string("system.species.") + leaf),
             fmt::format("system.species[0].{} is missing: give every species its {}", leaf, leaf));
  }

  // A symmetric matrix written as an array of rows (`production.r = [[0.9, 0.85], [0.85, 0.8]]`),
  // stored row-major in `spec`; its shape and symmetry are checked against the species in
  // validate.cpp. Entries are named `key`[i][j].
  void read_matrix(const KeySpec& spec, const std::string& key, const toml::array& rows) {
    given.insert(spec.path);
    const std::size_t errors_before = errors.size();
    std::vector<double> out;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const toml::node& row = *rows.get(i);
      const auto* a = row.as_array();
      if (!a) {
        fail(spec, fmt::format("{}[{}] = {} must be a row of numbers: {} is a number or a matrix, one row per "
                               "species, e.g. [[0.9, 0.85], [0.85, 0.8]]{}",
                               key, i, text_of(row), key, where(row)));
        continue;
      }
      if (a->size() != rows.size()) {
        fail(spec, fmt::format("{}[{}] has {} entries but {} has {} rows: the matrix must be square, one row and "
                               "column per species{}",
                               key, i, a->size(), key, rows.size(), where(row)));
        continue;
      }
      for (std::size_t j = 0; j < a->size(); ++j) {
        const toml::node& n = *a->get(j);
        double x;
        if (auto f = n.as_floating_point())
          x = f->get();
        else if (auto k = n.as_integer())
          x = static_cast<double>(k->get());
        else {
          fail(spec, fmt::format("{}[{}][{}] = {} has the wrong type: expected a float, got {}{}", key, i, j,
                                 text_of(n), type_name(n), where(n)));
          continue;
        }
        if (!std::isfinite(x) || !spec.admits(x)) {
          fail(spec,
               fmt::format("{}[{}][{}] = {} is outside {}{}", key, i, j, text_of(n), spec.interval_text(), where(n)));
          continue;
        }
        out.push_back(x);
      }
    }
    if (errors.size() == errors_before) values[spec.path] = std::move(out);
  }

  void unknown(const std::string& path, const std::string& table, const toml::node& node) {
    const auto allowed = children_of(table);
    const std::string leaf = path.substr(table.empty() ? 0 : table.size() + 1);
    const std::string guess = suggestion(leaf, allowed);
    const std::string hint =
        guess.empty() ? "" : fmt::format(" (did you mean \"{}\"?)", table.empty() ? guess : table + "." + guess);
    if (table.empty())
      errors.push_back(
          fmt::format("unknown section \"{}\"{}; the sections are: {}{}", path, hint, join(allowed), where(node)));
    else
      errors.push_back(
          fmt::format("unknown key \"{}\"{}; [{}] allows: {}{}", path, hint, table, join(allowed), where(node)));
    bad.insert(path);
  }

  void fail(const KeySpec& spec, std::string message) {
    errors.push_back(std::move(message));
    bad.insert(spec.path);
  }

  void read_key(const KeySpec& spec, const toml::node& node) {
    given.insert(spec.path);
    auto wrong_type = [&](const std::string& path, const toml::node& n, Kind k) {
      fail(spec, fmt::format("{} = {} has the wrong type: expected {}, got {}{}", path, text_of(n), expected_name(k),
                             type_name(n), where(n)));
    };
    auto read_real = [&](const std::string& path, const toml::node& n) -> std::optional<double> {
      double x;
      if (auto f = n.as_floating_point())
        x = f->get();
      else if (auto i = n.as_integer())
        x = static_cast<double>(i->get());
      else {
        wrong_type(path, n, Kind::real);
        return std::nullopt;
      }
      if (!std::isfinite(x)) {
        fail(spec, fmt::format("{} = {} is not a finite number{}", path, text_of(n), where(n)));
        return std::nullopt;
      }
      if (!spec.admits(x)) {
        fail(spec, fmt::format("{} = {} is outside {}{}", path, text_of(n), spec.interval_text(), where(n)));
        return std::nullopt;
      }
      return x;
    };
    auto read_string = [&](const std::string& path, const toml::node& n) -> std::optional<std::string> {
      const auto s = n.as_string();
      if (!s) {
        wrong_type(path, n, Kind::string);
        return std::nullopt;
      }
      if (!spec.choices.empty() &&
          std::find(spec.choices.begin(), spec.choices.end(), s->get()) == spec.choices.end()) {
        const std::string guess = suggestion(s->get(), spec.choices);
        std::vector<std::string> quoted;
        for (const auto& c : spec.choices) quoted.push_back(quote_toml(c));
        fail(spec,
             fmt::format("{} = {} is not allowed{}; choose one of: {}{}", path, text_of(n),
                         guess.empty() ? "" : " (did you mean " + quote_toml(guess) + "?)", join(quoted), where(n)));
        return std::nullopt;
      }
      return s->get();
    };

    switch (spec.kind) {
      case Kind::boolean:
        if (auto b = node.as_boolean())
          values[spec.path] = b->get();
        else
          wrong_type(spec.path, node, spec.kind);
        return;
      case Kind::integer: {
        std::int64_t v;
        if (auto i = node.as_integer()) {
          v = i->get();
        } else if (auto f = node.as_floating_point();
                   f && std::isfinite(f->get()) && f->get() == std::floor(f->get()) && std::abs(f->get()) <= 9.0e15) {
          v = static_cast<std::int64_t>(f->get());  // 2.5e8 is an integer written as a float
        } else {
          wrong_type(spec.path, node, spec.kind);
          return;
        }
        if (!spec.admits(static_cast<double>(v))) {
          fail(spec,
               fmt::format("{} = {} is outside {}{}", spec.path, text_of(node), spec.interval_text(), where(node)));
          return;
        }
        values[spec.path] = v;
        return;
      }
      case Kind::real:
        if (auto x = read_real(spec.path, node)) values[spec.path] = *x;
        return;
      case Kind::string:
        if (auto s = read_string(spec.path, node)) values[spec.path] = *s;
        return;
      case Kind::real_list:
      case Kind::string_list:
        break;
    }
    const auto* array = node.as_array();
    if (!array) {
      wrong_type(spec.path, node, spec.kind);
      return;
    }
    const std::size_t errors_before = errors.size();
    if (spec.kind == Kind::real_list) {
      std::vector<double> out;
      for (std::size_t i = 0; i < array->size(); ++i) {
        const std::string item = fmt::format("{}[{}]", spec.path, i);
        if (auto x = read_real(item, *array->get(i))) {
          if (spec.increasing && !out.empty() && !(*x > out.back()))
            fail(spec, fmt::format("{} = {} does not exceed {}[{}] = {}: the list must be strictly increasing{}", item,
                                   format_real(*x), spec.path, i - 1, format_real(out.back()), where(*array->get(i))));
          out.push_back(*x);
        }
      }
      if (errors.size() == errors_before) values[spec.path] = std::move(out);
    } else {
      std::vector<std::string> out;
      for (std::size_t i = 0; i < array->size(); ++i) {
        const std::string item = fmt::format("{}[{}]", spec.path, i);
        if (auto s = read_string(item, *array->get(i))) {
          if (spec.unique && std::find(out.begin(), out.end(), *s) != out.end())
            fail(spec,
                 fmt::format("{} = {} appears twice in {}{}", item, quote_toml(*s), spec.path, where(*array->get(i))));
          out.push_back(*s);
        }
      }
      if (errors.size() == errors_before) values[spec.path] = std::move(out);
    }
  }
};

// Parses "key=value" into the table, creating intermediate tables.
void apply_override(toml::table& root, const std::string& text, std::vector<std::string>& errors) {
  const auto eq = text.find('=');
  auto trim = [](std::string s) {
    const auto b = s.find_first_not_of(" \t");
    const auto e = s.find_last_not_of(" \t");
    return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
  };
  if (eq == std::string::npos) {
    errors.push_back(fmt::format("--set \"{}\": expected key=value, e.g. --set production.r=0.9", text));
    return;
  }
  const std::string key = trim(text.substr(0, eq));
  const std::string raw = trim(text.substr(eq + 1));
  std::vector<std::string> parts;
  for (std::size_t start = 0;;) {
    const auto dot = key.find('.', start);
    parts.push_back(key.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  for (const auto& p : parts) {
    if (p.empty() ||
        p.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-") != std::string::npos) {
      errors.push_back(fmt::format("--set \"{}\": \"{}\" is not a dotted key such as production.r", text, key));
      return;
    }
  }
  // A string-valued key takes the text as it stands unless it is quoted, so that
  // --set thermostat.kind=white_noise and --set output.path=out/run.h5 need no shell-proof quotes.
  const KeySpec* spec = find_key(key);
  const bool quoted = !raw.empty() && (raw.front() == '"' || raw.front() == '\'');
  std::string snippet = "v = " + ((spec && spec->kind == Kind::string && !quoted) ? quote_toml(raw) : raw);
  toml::table parsed;
  try {
    parsed = toml::parse(snippet, std::string_view("--set"));
  } catch (const toml::parse_error&) {
    if (spec && spec->kind != Kind::string && spec->kind != Kind::string_list) {
      errors.push_back(
          fmt::format("{} = {} is not a valid value: expected {} (--set)", key, raw, expected_name(spec->kind)));
      return;
    }
    try {
      parsed = toml::parse("v = " + quote_toml(raw), std::string_view("--set"));  // a bare word: a string
    } catch (const toml::parse_error& e) {
      // Not even a string: bytes that are not UTF-8 (e.g. a file name in another encoding).
      errors.push_back(
          fmt::format("--set {}: the value is not UTF-8 text ({}); configuration values, and the "
                      "paths of -o, must be UTF-8",
                      key, e.description()));
      return;
    }
  }
  toml::table* table = &root;
  std::string so_far;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    so_far += (i ? "." : "") + parts[i];
    toml::node* n = table->get(parts[i]);
    if (!n) n = table->insert(parts[i], toml::table{}).first->second.as_table();
    if (!n->is_table()) {
      errors.push_back(fmt::format("--set {}: {} is {} in the configuration, not a table", key, so_far, type_name(*n)));
      return;
    }
    table = n->as_table();
  }
  table->insert_or_assign(parts.back(), std::move(*parsed.get("v")));
}

}  // namespace

ConfigError::ConfigError(std::vector<std::string> errors)
    : std::runtime_error(join_lines(errors)), errors_(std::move(errors)) {}

Loaded load_string(std::string_view text, std::string_view source_name, const std::vector<std::string>& overrides) {
  toml::table root;
  try {
    root = toml::parse(text, source_name);
  } catch (const toml::parse_error& e) {
    throw ConfigError({fmt::format("{}:{}:{}: TOML syntax error: {}", source_name, e.source().begin.line,
                                   e.source().begin.column, e.description())});
  }
  std::vector<std::string> errors;
  for (const auto& o : overrides) apply_override(root, o, errors);

  Reader reader;
  reader.walk(root, "");
  const auto located = reader.errors_by_line();
  errors.insert(errors.end(), located.begin(), located.end());

  Loaded out;
  for (const auto& [path, value] : reader.values) find_key(path)->set(out.config, value);
  auto missing = [&](const KeySpec& spec) {
    return spec.presence == Presence::required && !reader.given.count(spec.path) &&
           !(spec.required_unless && spec.required_unless->holds(out.config));
  };
  for (const auto& spec : schema())
    if (missing(spec))
      errors.push_back(fmt::format("{} is required ({}{}): {}", spec.path, spec.type_text(),
                                   spec.allowed_text().empty() ? "" : " in " + spec.allowed_text(), spec.doc));

  std::set<std::string> bad = reader.bad;
  for (const auto& spec : schema())
    if (missing(spec)) bad.insert(spec.path);
  out.warnings = ignored_keys(out.config, reader.given);
  canonicalise(out.config);
  resolve(out.config);
  const auto semantic = check(out.config, reader.given, bad);
  errors.insert(errors.end(), semantic.begin(), semantic.end());
  if (!errors.empty()) throw ConfigError(std::move(errors));
  if (const auto warning = long_run_warning(out.config); !warning.empty()) out.warnings.push_back(warning);
  return out;
}

Loaded load_file(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec))
    throw ConfigError(
        {fmt::format("cannot read the configuration file {}: not a file (it is a directory)", file.string())});
  errno = 0;
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw ConfigError({fmt::format("cannot read the configuration file {}: {}", file.string(),
                                   std::error_code(errno != 0 ? errno : EIO, std::generic_category()).message())});
  std::ostringstream text;
  text << in.rdbuf();
  return load_string(text.str(), file.string(), overrides);
}

}  // namespace haff::md::config
