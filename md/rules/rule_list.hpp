#pragma once
// The collision rules a run configuration can choose (`production.rule`, by each rule's `name`).
// This list drives the configuration's names (md/config/config.hpp), the dispatch from a
// configuration to the solver's types (md/run/engine_types.hpp) and the explicit engine instances
// (md/edmd/instances.hpp). A new rule is its header, one line here, and its test (docs/engine.md,
// "Adding a collision rule or a thermostat").

#include "md/common/type_list.hpp"
#include "md/rules/constant_restitution.hpp"
#include "md/rules/rule.hpp"
#include "md/rules/tc_model.hpp"
#include "md/rules/viscoelastic.hpp"

namespace haff::md {

// X(Rule, ...) for every rule; the extra arguments are passed through.
#define HAFF_MD_RULES(X, ...)         \
  X(ConstantRestitution, __VA_ARGS__) \
  X(TCModel, __VA_ARGS__)             \
  X(ViscoelasticRestitution, __VA_ARGS__)

#define HAFF_MD_LIST_ITEM(T, ...) , T
using Rules = DropLeadingVoid<TypeList<void HAFF_MD_RULES(HAFF_MD_LIST_ITEM)>>::type;
#undef HAFF_MD_LIST_ITEM

// A rule chosen at run time (the configuration's `production.rule`).
using RuleId = TypeId<Rules>;

}  // namespace haff::md
