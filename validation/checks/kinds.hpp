#pragma once
// The check kinds, one list per file of validation/checks/: each kind is declared next to its
// function, with what it measures, what it predicts and its parameters. registry.cpp joins the
// lists; docs/validation.md's table of kinds is generated from them (`haff validate
// --check-reference`).

#include <vector>

#include "validation/checks/check_kind.hpp"

namespace haff::validation::checks {

std::vector<CheckKind> equilibrium_kinds();   // equilibrium.cpp: time averages of homogeneous states
std::vector<CheckKind> cooling_kinds();       // cooling.cpp: Haff's law
std::vector<CheckKind> viscoelastic_kinds();  // viscoelastic.cpp: the viscoelastic moment equations
std::vector<CheckKind> rough_kinds();         // rough.cpp: rough spheres
std::vector<CheckKind> vacf_kinds();          // vacf.cpp: the velocity autocorrelation
std::vector<CheckKind> heated_kinds();        // heated.cpp: the temperature, heated and along transients
std::vector<CheckKind> instability_kinds();   // instability.cpp: the homogeneity of free cooling
std::vector<CheckKind> structure_kinds();     // structure.cpp: the velocity field
std::vector<CheckKind> mixture_kinds();       // mixture.cpp: granular mixtures

}  // namespace haff::validation::checks
