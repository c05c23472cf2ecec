// The conditions of the keys the collision rules and thermostats declare (md/common/parameter_key.hpp)
// follow from the declarations: a key has an effect exactly under the members that read it, is
// required exactly under those that require it, and each member's configuration with its declared
// examples loads. The observables' needs (md/observers/registry.hpp) decide the same way which
// runs may sample them and when [sampling.structure] has an effect.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "md/config/load.hpp"
#include "md/config/schema.hpp"
#include "md/observers/registry.hpp"
#include "tests/md/config/test_helpers.hpp"

namespace haff::md::config {
namespace {

using test::errors_of;
using test::joined;

// Every key some member of List declares.
template <class List>
std::vector<std::string> declared_keys() {
  std::vector<std::string> out;
  for_each_type<List>([&]<std::size_t, class T>() {
    for (const ParameterKey& key : T::keys)
      if (std::find(out.begin(), out.end(), key.path) == out.end()) out.emplace_back(key.path);
  });
  return out;
}

template <class T>
const ParameterKey* declaration(const std::string& path) {
  for (const ParameterKey& key : T::keys)
    if (key.path == path) return &key;
  return nullptr;
}

// With `choose(c)` selecting member T: used_when holds iff T reads the key, required_when iff T
// requires it, required_unless iff T does not.
template <class List, class Choose>
void expect_conditions_follow_the_declarations(Choose choose) {
  const auto keys = declared_keys<List>();
  ASSERT_FALSE(keys.empty());
  for_each_type<List>([&]<std::size_t, class T>() {
    RunConfig c;
    choose(c, TypeId<List>::template of<T>());
    for (const auto& path : keys) {
      SCOPED_TRACE(std::string(T::name) + ": " + path);
      const KeySpec* spec = find_key(path);
      ASSERT_NE(spec, nullptr) << "declared but not in the schema";
      const ParameterKey* key = declaration<T>(path);
      EXPECT_EQ(!spec->used_when || spec->used_when->holds(c), key != nullptr);
      const bool required = key && key->need == Need::required;
      if (spec->required_when) {
        EXPECT_EQ(spec->required_when->holds(c), required);
      }
      if (spec->required_unless) {
        EXPECT_EQ(spec->required_unless->holds(c), !required);
      }
      if (spec->presence != Presence::defaulted && required) {
        EXPECT_TRUE(spec->required_when || spec->presence == Presence::required);
      }
    }
  });
}

TEST(DeclaredKeys, RuleKeysHaveAnEffectExactlyUnderTheRulesThatReadThem) {
  expect_conditions_follow_the_declarations<Rules<3>>([](RunConfig& c, RuleId id) { c.production.rule = id; });
}

TEST(DeclaredKeys, ThermostatKeysHaveAnEffectExactlyUnderTheThermostatsThatReadThem) {
  expect_conditions_follow_the_declarations<Thermostats<3>>(
      [](RunConfig& c, ThermostatId id) { c.thermostat.kind = id; });
}

// The words docs/config.md prints, the shorter way round.
TEST(DeclaredKeys, ConditionsAreWordedFromTheDeclarations) {
  EXPECT_EQ(find_key("production.beta")->used_when->text, "`production.rule` = \"rough\"");
  EXPECT_EQ(find_key("production.r")->used_when->text, "`production.rule` is not \"viscoelastic\"");
  EXPECT_EQ(find_key("production.r")->required_unless->text, "`production.rule` = \"viscoelastic\"");
  EXPECT_EQ(find_key("production.t_c")->used_when->text, "`production.rule` is \"tc\" or \"viscoelastic\"");
  EXPECT_EQ(find_key("production.t_c")->required_when->text, "`production.rule` = \"tc\"");
  EXPECT_EQ(find_key("thermostat.dt")->required_when->text, "`thermostat.kind` is not \"none\"");
}

// Each rule with the examples of its keys loads without warnings,
// and leaving out a required key is an error naming it.
TEST(DeclaredKeys, EveryRuleLoadsWithItsExamplesAndNeedsItsRequiredKeys) {
  for_each_type<Rules<3>>([&]<std::size_t, class Rule>() {
    SCOPED_TRACE(Rule::name);
    std::vector<std::string> sets{std::string("production.rule=\"") + Rule::name + "\""};
    std::vector<std::string> required;
    for (const ParameterKey& key : Rule::keys)
      if (!key.example.empty()) sets.push_back(std::string(key.path) + "=" + std::string(key.example));
    for (const ParameterKey& key : Rule::keys)
      if (key.need == Need::required) required.emplace_back(key.path);
    const std::string toml = "[system]\nN = 100\n[production]\ntau_max = 10.0\n";
    const auto loaded = test::load(toml, sets);
    EXPECT_TRUE(loaded.warnings.empty()) << joined(loaded.warnings);
    for (const auto& path : required) {
      auto without = sets;
      std::erase_if(without, [&](const std::string& s) { return s.starts_with(path + "="); });
      EXPECT_NE(joined(errors_of(toml, without)).find(path + " is required"), std::string::npos) << path;
    }
  });
}

// The example some rule declares for `path`.
std::string example_of(const std::string& path) {
  std::string out;
  for_each_type<Rules<3>>([&]<std::size_t, class Rule>() {
    if (const ParameterKey* key = declaration<Rule>(path); key && out.empty()) out = key->example;
  });
  return out;
}

// A key refused when unused (a rule's parameter under another rule) is an error naming it and the
// rule under every rule that does not read it.
TEST(DeclaredKeys, ParametersGivenToAnotherRuleAreRefused) {
  int refused = 0;
  for (const auto& spec : schema()) {
    // Rule parameters (the keys whose effect the rule decides); a mixture's keys are refused
    // without species (tests/md/config/test_species.cpp).
    if (!spec.refused_when_unused || !spec.used_when || spec.used_when->subject != "production.rule") continue;
    ++refused;
    ASSERT_FALSE(example_of(spec.path).empty()) << spec.path;
    for_each_type<Rules<3>>([&]<std::size_t, class Rule>() {
      if (declaration<Rule>(spec.path)) return;
      SCOPED_TRACE(std::string(Rule::name) + ": " + spec.path);
      std::vector<std::string> sets{std::string("production.rule=\"") + Rule::name + "\"",
                                    spec.path + "=" + example_of(spec.path)};
      for (const ParameterKey& key : Rule::keys)
        if (!key.example.empty()) sets.push_back(std::string(key.path) + "=" + std::string(key.example));
      const std::string errors = joined(errors_of("[system]\nN = 100\n[production]\ntau_max = 10.0\n", sets));
      EXPECT_NE(errors.find(spec.path + " does not apply with production.rule = \"" + Rule::name + "\""),
                std::string::npos)
          << errors;
    });
  }
  EXPECT_GE(refused, 4);
}

// An observable that needs spins, positions, a sheared run or the structure options: refused without them,
// accepted with them; [sampling.structure] has an effect exactly when one needing it is sampled.
TEST(DeclaredKeys, ObservablesGetWhatTheyNeed) {
  const std::string base = "[system]\nN = 100\n[production]\nr = 0.9\ntau_max = 10.0\n";
  int spins = 0, positions = 0, structure = 0, shear = 0;
  for (const auto& e : observable_registry()) {
    if (e.kind == ObservableKind::histogram) continue;
    SCOPED_TRACE(e.name);
    const std::string list = e.kind == ObservableKind::one_time ? "sampling.observables" : "sampling.two_time";
    const std::string sampled = list + "=[\"" + e.name + "\"]";
    if (e.needs.spins) {
      ++spins;
      EXPECT_NE(joined(errors_of(base, {sampled})).find("needs particle spins"), std::string::npos);
      EXPECT_TRUE(errors_of(base, {sampled, "production.rule=\"rough\"", "production.beta=0.5"}).empty());
    }
    if (e.needs.positions) {
      ++positions;
      EXPECT_NE(joined(errors_of(base, {sampled, "system.solver=\"dsmc\""})).find("needs particle positions"),
                std::string::npos);
      EXPECT_TRUE(errors_of(base, {sampled, "system.solver=\"dsmc\"", "dsmc.track_positions=true"}).empty());
    }
    if (e.needs.shear) {
      ++shear;
      EXPECT_NE(joined(errors_of(base, {sampled, "system.solver=\"dsmc\""})).find("needs a sheared run"),
                std::string::npos);
      EXPECT_TRUE(errors_of(base, {sampled, "system.solver=\"dsmc\"", "system.boundary=\"lees-edwards\"",
                                   "system.shear_rate=0.1"})
                      .empty());
    }
    if (!e.needs.spins && !e.needs.positions && !e.needs.shear) {
      EXPECT_TRUE(errors_of(base, {sampled, "system.solver=\"dsmc\""}).empty());
    }
    RunConfig c;
    c.sampling.observables = {"temperature"};
    c.sampling.two_time = {"velocity_autocorrelation"};
    (e.kind == ObservableKind::one_time ? c.sampling.observables : c.sampling.two_time).push_back(e.name);
    EXPECT_EQ(find_key("sampling.structure.mesh")->used_when->holds(c), e.needs.structure);
    structure += e.needs.structure;
  }
  EXPECT_GE(spins, 3);
  EXPECT_GE(positions, 4);
  EXPECT_GE(structure, 3);
  EXPECT_GE(shear, 1);
}

}  // namespace
}  // namespace haff::md::config
