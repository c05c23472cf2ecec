#pragma once
// The solver instances the contract tests run on, generated from the rule and thermostat lists
// (md/rules/rule_list.hpp, md/thermostats/thermostat_list.hpp, and the DSMC rules of
// md/dsmc/instances.hpp), so that a new member is covered without a change here: every rule on
// both engine schemes in 3D and in 2D, every DSMC rule in 3D and in 2D, every thermostat on both
// engine schemes and on DSMC. Each instance is built from a small configuration through the
// run driver's SolverOps (md/run/solvers.hpp), exactly as `haff run` builds it.

#include <gtest/gtest.h>

#include <string>

#include "md/common/scheme_stats.hpp"
#include "md/config/load.hpp"
#include "md/dsmc/instances.hpp"
#include "md/edmd/instances.hpp"
#include "md/edmd/windows/instances.hpp"
#include "md/run/solvers.hpp"
#include "md/run/windows_solver.hpp"

namespace haff::md::contracts {

// Keys a rule needs; a rule with required keys adds them here. The viscoelastic rule has no
// constant r: b = 0.3 gives r = 0.72 at the thermal impact speed.
inline std::string rule_keys(const std::string& rule) {
  if (rule == "viscoelastic") return "viscoelastic_b = 0.3\n";
  std::string keys = "r = 0.85\n";
  if (rule == "tc") keys += "t_c = 0.001\n";
  if (rule == "rough") keys += "beta = 0.4\n";
  return keys;
}

inline std::string case_toml(int d, const std::string& solver, const std::string& scheme, const std::string& rule,
                             const std::string& thermostat) {
  std::string t = "[system]\nd = " + std::to_string(d) + "\nN = 400\nn = " + (d == 3 ? "0.05" : "0.1") +
                  "\nseed = 5\nsolver = \"" + solver + "\"\n[equilibration]\ntau = 2.0\n";
  t += "[production]\ntau_max = 6.0\nrule = \"" + rule + "\"\n" + rule_keys(rule);
  t += "[thermostat]\nkind = \"" + thermostat + "\"\n";
  if (thermostat != "none") t += "A = 0.01\n";
  if (thermostat != "none" && rule == "viscoelastic") t += "dt = 0.05\n";  // its default needs a constant r
  if (solver == "dsmc") t += "[dsmc]\nkernel = \"hard-sphere\"\n";
  if (solver == "edmd") t += "[engine]\nscheme = \"" + scheme + "\"\n";
  t += "[sampling]\ntau_w = []\n[ensemble]\nrealisations = 2\n";
  return t;
}

template <class S>
struct Case {
  using Sim = S;
  static constexpr int dimension = run::SolverOps<S>::dimension;
  static config::RunConfig config() {
    const std::string thermostat = S::thermostat_type::name;
    std::string toml;
    if constexpr (scheme_name<S> == "dsmc")
      toml = case_toml(dimension, "dsmc", "cells", S::rule_type::name, thermostat);
    else
      toml = case_toml(dimension, "edmd", std::string(scheme_name<S>), S::rule_type::name, thermostat);
    return config::load_string(toml, "contract.toml").config;
  }
};

// The cases: every rule on the cell engine in 3D and 2D and on the windowed engine in 3D; every
// DSMC rule in 3D (free) and 2D (white noise); every thermostat on both engine schemes and on DSMC. Joined into one
// ::testing::Types.
template <class... Lists>
struct Join;
template <class... Ts>
struct Join<TypeList<Ts...>> {
  using type = TypeList<Ts...>;
};
template <class... As, class... Bs, class... Rest>
struct Join<TypeList<As...>, TypeList<Bs...>, Rest...> : Join<TypeList<As..., Bs...>, Rest...> {};

template <template <int> class Thermostat>
using ThermostatCases = TypeList<Case<Engine<3, ConstantRestitution, Thermostat<3>>>,
                                 Case<windows::Engine<2, ConstantRestitution, Thermostat<2>>>,
                                 Case<dsmc::Simulation<3, dsmc::HardSphereKernel<3>, Thermostat<3>>>,
                                 Case<dsmc::Simulation<2, dsmc::HardSphereKernel<2>, Thermostat<2>>>>;

#define HAFF_TEST_RULE_CASES_3D(R, D, ...) \
  , Case<Engine<3, R, NoThermostat<3>>>, Case<windows::Engine<3, R, WhiteNoise<3>>>
#define HAFF_TEST_RULE_CASES_2D(R, D, ...) , Case<Engine<2, R, WhiteNoise<2>>>
#define HAFF_TEST_DSMC_RULE_CASES(R, D, T) , Case<dsmc::Simulation<D, dsmc::HardSphereKernel<D>, T<D>, R>>
#define HAFF_TEST_THERMOSTAT_CASES(T, ...) , ThermostatCases<T>
using AllCases = Join<DropLeadingVoid<
    TypeList<void HAFF_MD_RULES(HAFF_TEST_RULE_CASES_3D, 3) HAFF_MD_RULES(HAFF_TEST_RULE_CASES_2D, 2) HAFF_DSMC_RULES(
        HAFF_TEST_DSMC_RULE_CASES, 3, NoThermostat) HAFF_DSMC_RULES(HAFF_TEST_DSMC_RULE_CASES, 2, WhiteNoise)>>::type
                          HAFF_MD_THERMOSTATS(HAFF_TEST_THERMOSTAT_CASES)>::type;
#undef HAFF_TEST_DSMC_RULE_CASES
#undef HAFF_TEST_RULE_CASES_3D
#undef HAFF_TEST_RULE_CASES_2D
#undef HAFF_TEST_THERMOSTAT_CASES

template <class List>
struct AsGoogleTestTypes;
template <class... Ts>
struct AsGoogleTestTypes<TypeList<Ts...>> {
  using type = ::testing::Types<Ts...>;
};
using Cases = AsGoogleTestTypes<AllCases>::type;

}  // namespace haff::md::contracts
