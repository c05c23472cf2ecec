#pragma once
// The configuration schema: one entry per key with its type, allowed values, default, meaning and
// the reason for the default. Loading, validation, serialisation (TOML, JSON, HDF5 attributes),
// comparison and docs/config.md all walk this one table, so a key added here is parsed, checked,
// stored and documented everywhere at once.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "md/config/config.hpp"

namespace haff::md::config {

// A key's value in a type-neutral form, as read from TOML and written to TOML, JSON and HDF5.
using Value = std::variant<bool, std::int64_t, double, std::string, std::vector<double>, std::vector<std::string>>;

enum class Kind { boolean, integer, real, string, real_list, string_list };

// When a key may be left out.
enum class Presence {
  defaulted,  // absent: the struct's default (shown in the docs)
  required,   // absent: an error
  optional,   // absent: stays unset (a std::optional field), or is derived from other keys
};

// A condition on the rest of the configuration, with its wording for messages and docs.
struct Condition {
  std::function<bool(const RunConfig&)> holds;
  std::string text;     // e.g. `thermostat.kind` is not "none"
  std::string subject;  // the key it is a condition on, when it is one key's: "thermostat.kind"
};

// A key that may not be given while `when` holds, and why.
struct Refusal {
  Condition when;
  std::string reason;
};

struct KeySpec {
  std::string path;  // dotted, e.g. "production.r"
  Kind kind = Kind::real;
  Presence presence = Presence::defaulted;
  std::string doc;          // what the key means
  std::string default_doc;  // for optional keys: what happens when it is absent
  std::string why;          // why the default is what it is
  // Numeric bounds (for lists: of every element); nullopt = unbounded on that side.
  std::optional<double> min, max;
  bool min_open = false, max_open = false;
  std::vector<std::string> choices;  // allowed strings (string and string_list kinds)
  bool increasing = false;           // real_list: strictly increasing
  bool unique = false;               // string_list: no repeated entries
  // The key only has an effect when this holds; setting it otherwise draws a warning.
  std::optional<Condition> used_when;
  // Presence::optional keys that must nevertheless be given when this holds.
  std::optional<Condition> required_when;
  // Presence::required keys that need not (and may not) be given when this holds.
  std::optional<Condition> required_unless;
  // The conditions above of a key a collision rule or a thermostat declares (md/common/parameter_key.hpp)
  // are derived from those declarations (schema.cpp), not written here.
  //
  // Giving the key when used_when does not hold is an error instead of a warning (a rule's
  // parameter under another rule: a run meant to be rough would otherwise quietly simulate smooth
  // spheres).
  bool refused_when_unused = false;
  // The key may not be given, nor a rule chosen that requires it, while this holds.
  std::optional<Refusal> refused_when;

  std::function<void(RunConfig&, const Value&)> set;
  std::function<std::optional<Value>(const RunConfig&)> get;
  std::function<void(RunConfig&)> reset;  // back to the default (unset for optional keys)

  [[nodiscard]] std::string section() const;        // "production", "sampling.tau", ...
  [[nodiscard]] std::string leaf() const;           // "r"
  [[nodiscard]] std::string type_text() const;      // "float", "array of strings", ...
  [[nodiscard]] std::string allowed_text() const;   // "(0, 1]", "one of ...", "" when unrestricted
  [[nodiscard]] std::string interval_text() const;  // "(0, 1]", "[2, ∞)"
  [[nodiscard]] bool has_bounds() const { return min.has_value() || max.has_value(); }
  [[nodiscard]] bool admits(double x) const;  // within min/max
};

// All keys, in the order they are documented and serialised.
const std::vector<KeySpec>& schema();
// The entry for a dotted path, or nullptr.
const KeySpec* find_key(std::string_view path);
// The table paths ("system", "sampling", "sampling.tau", ...), in schema order.
const std::vector<std::string>& sections();
// One sentence per section for the docs.
std::string section_doc(std::string_view section);

// The value of the numeric key `path` as numbers (a scalar as one number), nullopt when it is not
// set. Rules read their parameters so (md/run/solvers.hpp); throws std::logic_error for a key that
// is not in the schema or not numeric.
std::optional<std::vector<double>> numbers_of(const RunConfig& config, std::string_view path);

// Names the observers are known by (sampling.observables / sampling.two_time), for validation.
const std::vector<std::string>& one_time_observable_names();
const std::vector<std::string>& two_time_observable_names();

// Formatting shared by messages and serialisers.
std::string format_real(double v);             // shortest round-trip text, always with '.', 'e', inf or nan
std::string format_value(const Value& value);  // TOML syntax
std::string quote_toml(std::string_view s);    // a TOML basic string

}  // namespace haff::md::config
