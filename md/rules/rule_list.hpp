#pragma once
// The collision rules a run configuration can choose (`production.rule`, by each rule's `name`).
// This list drives the configuration's names (md/config/config.hpp), the dispatch from a
// configuration to the solver's types (md/run/engine_types.hpp), the explicit engine instances
// (md/edmd/instances.hpp) and the contract tests. A new rule is its header, one line here, and its
// test (docs/engine.md, "Adding a collision rule or a thermostat").

#include "md/common/type_list.hpp"
#include "md/rules/constant_restitution.hpp"
#include "md/rules/rough_spheres.hpp"
#include "md/rules/rule.hpp"
#include "md/rules/tc_model.hpp"
#include "md/rules/viscoelastic.hpp"

namespace haff::md {

// X(Rule, D, ...) for every rule in dimension D (a rule may depend on D, as rough spheres' spins
// do); the extra arguments are passed through.
#define HAFF_MD_RULES(X, D, ...)         \
  X(ConstantRestitution, D, __VA_ARGS__) \
  X(TCModel, D, __VA_ARGS__)             \
  X(RoughSpheres<D>, D, __VA_ARGS__)     \
  X(ViscoelasticRestitution, D, __VA_ARGS__)

#define HAFF_MD_LIST_ITEM(R, D, ...) , R
template <int D>
using Rules = DropLeadingVoid<TypeList<void HAFF_MD_RULES(HAFF_MD_LIST_ITEM, D)>>::type;
#undef HAFF_MD_LIST_ITEM

// A rule chosen at run time (the configuration's `production.rule`); the names do not depend on
// the dimension.
using RuleId = TypeId<Rules<3>>;

}  // namespace haff::md
