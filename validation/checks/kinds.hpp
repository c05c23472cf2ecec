#pragma once
// The check kinds (registered in registry.cpp; docs/validation.md describes each).

#include "validation/checks/check_kind.hpp"

namespace haff::validation::checks {

// equilibrium.cpp
void energy_conservation(const CheckContext&, Params&, CheckOutput&);
void collision_frequency(const CheckContext&, Params&, CheckOutput&);
void pressure(const CheckContext&, Params&, CheckOutput&);
void a2(const CheckContext&, Params&, CheckOutput&);
void velocity_distribution(const CheckContext&, Params&, CheckOutput&);
// cooling.cpp
void haff_rate_tau(const CheckContext&, Params&, CheckOutput&);
void haff_rate_t(const CheckContext&, Params&, CheckOutput&);
// vacf.cpp
void vacf_initial_rate(const CheckContext&, Params&, CheckOutput&);
void vacf_mean_rate(const CheckContext&, Params&, CheckOutput&);
void vacf_time_translation(const CheckContext&, Params&, CheckOutput&);
void vacf_identity(const CheckContext&, Params&, CheckOutput&);
// heated.cpp
void steady_temperature(const CheckContext&, Params&, CheckOutput&);
void temperature_curve(const CheckContext&, Params&, CheckOutput&);
// instability.cpp
void box_stability(const CheckContext&, Params&, CheckOutput&);
void haff_breakdown(const CheckContext&, Params&, CheckOutput&);
// structure.cpp
void velocity_structure(const CheckContext&, Params&, CheckOutput&);
void cooling_structure(const CheckContext&, Params&, CheckOutput&);
// viscoelastic.cpp
void viscoelastic_cooling_exponent(const CheckContext&, Params&, CheckOutput&);
void viscoelastic_steady_temperature(const CheckContext&, Params&, CheckOutput&);
void viscoelastic_a2(const CheckContext&, Params&, CheckOutput&);
// rough.cpp
void rough_temperature_ratio(const CheckContext&, Params&, CheckOutput&);
void rough_cooling_rate(const CheckContext&, Params&, CheckOutput&);
void rough_energy_conservation(const CheckContext&, Params&, CheckOutput&);

}  // namespace haff::validation::checks
