#pragma once
// How a collision rule or a thermostat names the configuration keys it reads, as HOOMD's
// evaluators own their param_type. Each rule and thermostat lists its keys in `keys`
// (md/rules/rule.hpp, md/thermostats/thermostat.hpp); from those declarations
//  - md/config/schema.cpp derives when each key has an effect (`used_when`), when it must be given
//    (`required_when`, `required_unless`) and the words docs/config.md prints for both;
//  - md/run/solvers.hpp fills a rule's parameters (rule_parameters);
//  - the contract tests (tests/md/contracts/solver_cases.hpp) build each member's configuration
//    from the examples.
// The key itself (type, bounds, meaning) is declared once, in md/config/schema.cpp.

#include <optional>
#include <string_view>

namespace haff::md {

enum class Need {
  required,  // the configuration must give the key with this rule or thermostat
  optional,  // read when given
};

struct ParameterKey {
  std::string_view path;       // dotted, as in the configuration: "production.t_c"
  Need need = Need::required;  // with the member that declares it
  std::string_view example;    // a valid value in TOML syntax that the contract cases set (empty: left out)
  // Rules only: the value read when the key is not given (the elastic, smooth or TC-free value),
  // and the value of the elastic equilibration (nullopt: the configured one, as for the TC
  // duration or the moment of inertia, which do not dissipate).
  double absent = 0.0;
  std::optional<double> elastic = std::nullopt;
};

// The same key, read when given (a rule that takes the TC model as an option, for example); the
// contract cases leave it out, since what suits the member that requires it need not suit this one.
[[nodiscard]] constexpr ParameterKey optional_key(ParameterKey key) {
  key.need = Need::optional;
  key.example = {};
  return key;
}

}  // namespace haff::md
