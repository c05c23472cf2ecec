#pragma once
// The solver instances the contract tests run on: a cartesian product of the solvers (the cell and
// the windowed engine, DSMC with the hard-sphere kernel), the dimensions and the lists of rules and
// thermostats (md/rules/rule_list.hpp, md/thermostats/thermostat_list.hpp), less the combinations a
// solver does not have (DSMC's rules, md/dsmc/instances.hpp). A new member is covered without a
// change here. Each instance is built from a small configuration through the run driver's
// SolverOps (md/run/solvers.hpp), exactly as `haff run` builds it; the rule's and the thermostat's
// keys take the examples they declare (md/common/parameter_key.hpp).

#include <gtest/gtest.h>

#include <map>
#include <string>

#include "md/config/load.hpp"
#include "md/dsmc/instances.hpp"
#include "md/edmd/instances.hpp"
#include "md/edmd/windows/instances.hpp"
#include "md/run/solvers.hpp"
#include "md/run/windows_solver.hpp"

namespace haff::md::contracts {

// The solvers, each as the configuration names it and with the rules it has.
struct CellEngine {
  template <int D, class Rule, class Thermostat>
  using type = Engine<D, Rule, Thermostat>;
  template <int D, class Rule>
  static constexpr bool has = true;
  static constexpr const char *solver = "edmd", *section = "engine", *keys = "scheme = \"cells\"\n";
};
struct WindowedEngine {
  template <int D, class Rule, class Thermostat>
  using type = windows::Engine<D, Rule, Thermostat>;
  template <int D, class Rule>
  static constexpr bool has = true;
  static constexpr const char *solver = "edmd", *section = "engine", *keys = "scheme = \"windows\"\n";
};
struct Dsmc {
  template <int D, class Rule, class Thermostat>
  using type = dsmc::Simulation<D, dsmc::HardSphereKernel<D>, Thermostat, Rule>;
  template <int D, class Rule>
  static constexpr bool has = dsmc::has_rule<Rule, D>;
  static constexpr const char *solver = "dsmc", *section = "dsmc", *keys = "kernel = \"hard-sphere\"\n";
};

// The configuration of a case: a small gas (N particles), the solver's keys, and every key of the
// rule and the thermostat that has an example, in its section.
template <int D, class Solver, class Rule, class Thermostat>
std::string case_toml(std::size_t N = 400) {
  std::map<std::string, std::string> sections;
  sections["system"] = "d = " + std::to_string(D) + "\nN = " + std::to_string(N) +
                       "\nn = " + (D == 3 ? "0.05" : "0.1") + "\nseed = 5\nsolver = \"" + Solver::solver + "\"\n";
  sections[Solver::section] = Solver::keys;
  sections["equilibration"] = "tau = 2.0\n";
  sections["production"] = std::string("tau_max = 6.0\nrule = \"") + Rule::name + "\"\n";
  sections["thermostat"] = std::string("kind = \"") + Thermostat::name + "\"\n";
  sections["sampling"] = "tau_w = []\n";
  sections["ensemble"] = "realisations = 2\n";
  auto add = [&](const ParameterKey& key) {
    if (key.example.empty()) return;
    const auto dot = key.path.rfind('.');
    sections[std::string(key.path.substr(0, dot))] +=
        std::string(key.path.substr(dot + 1)) + " = " + std::string(key.example) + "\n";
  };
  for (const auto& key : Rule::keys) add(key);
  for (const auto& key : Thermostat::keys) add(key);
  std::string t;
  for (const auto& [name, keys] : sections) t += "[" + name + "]\n" + keys;
  return t;
}

template <int D, class Solver, class Rule, class Thermostat>
struct Case {
  using Sim = typename Solver::template type<D, Rule, Thermostat>;
  static constexpr int dimension = D;
  static config::RunConfig config() {
    return config::load_string(case_toml<D, Solver, Rule, Thermostat>(), "contract.toml").config;
  }
};

template <class... Lists>
struct Join;
template <class... Ts>
struct Join<TypeList<Ts...>> {
  using type = TypeList<Ts...>;
};
template <class... As, class... Bs, class... Rest>
struct Join<TypeList<As...>, TypeList<Bs...>, Rest...> : Join<TypeList<As..., Bs...>, Rest...> {};

// Item<D, Solver, Rule, Thermostat> (a Case, by default) for every rule of RuleList the solver has
// and every thermostat of ThermostatList.
template <int D, class Solver, class RuleList, class ThermostatList,
          template <int, class, class, class> class Item = Case>
struct Product;
template <int D, class Solver, class... Rules, class... Thermostats, template <int, class, class, class> class Item>
struct Product<D, Solver, TypeList<Rules...>, TypeList<Thermostats...>, Item> {
  template <class Rule>
  using Row =
      std::conditional_t<Solver::template has<D, Rule>, TypeList<Item<D, Solver, Rule, Thermostats>...>, TypeList<>>;
  using type = typename Join<TypeList<>, Row<Rules>...>::type;
};

template <int D, class Solver>
using SolverCases = typename Product<D, Solver, Rules<D>, Thermostats<D>>::type;

// Every rule with every thermostat on each solver, in 3D and in 2D.
using AllCases = Join<SolverCases<3, CellEngine>, SolverCases<3, WindowedEngine>, SolverCases<3, Dsmc>,
                      SolverCases<2, CellEngine>, SolverCases<2, WindowedEngine>, SolverCases<2, Dsmc>>::type;

template <class List>
struct AsGoogleTestTypes;
template <class... Ts>
struct AsGoogleTestTypes<TypeList<Ts...>> {
  using type = ::testing::Types<Ts...>;
};
using Cases = AsGoogleTestTypes<AllCases>::type;

}  // namespace haff::md::contracts
