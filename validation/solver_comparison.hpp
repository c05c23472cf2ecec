#pragma once
// Two solvers, one physical system: a scenario's [validation.compare] names another scenario
// (run by another solver with the same d, n, r and thermostat) and the check ids both measure.
// For every pair of variants with the same sweep label whose checks were both evaluated, the
// difference a - b of the compared scenario's measurement and this scenario's is reported as a
// measured deviation (never pass or fail): its standard error is sqrt(se_a^2 + se_b^2) (the
// runs are independent), and its "predicted" value is the difference of the two predictions,
// which carries the known finite-N terms of runs of different sizes, so z measures what theory
// does not account for. EDMD minus DSMC is the effect of velocity correlations and clustering,
// which DSMC (molecular chaos by construction) does not have (Bird, Molecular Gas Dynamics and
// the Direct Simulation of Gas Flows, Oxford 1994; Montanero & Santos, Granular Matter 2, 53
// (2000) for the heated granular gas).

#include <vector>

#include "validation/scenario.hpp"
#include "validation/suite.hpp"

namespace haff::validation {

// Appends the difference checks, the side-by-side rows and one figure per compared check id
// (both solvers and theory against the swept parameter) to `result`.
void compare_solvers(const std::vector<Scenario>& scenarios, SuiteResult& result);

// "EDMD" or "DSMC" from a scenario's required capabilities ("solver" if it names neither).
std::string solver_label(const std::vector<std::string>& requires_);

}  // namespace haff::validation
