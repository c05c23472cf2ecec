#pragma once
// Input validation shared by every formula of haff::theory: each throws std::invalid_argument
// whose message names the bad quantity, its value and the range the formula needs.

#include <string_view>

namespace haff::theory {

// d must be 2 (hard disks) or 3 (hard spheres).
void require_dimension(int d);
// Normal restitution r in (0, 1] (r = 1 is elastic; r <= 0 is not a granular collision).
void require_restitution(double r);
// A strictly positive, finite quantity (temperature, length, mass, rate, ...).
void require_positive(std::string_view name, double value);
// A non-negative, finite quantity (time, heating amplitude, ...).
void require_non_negative(std::string_view name, double value);
// Number density n > 0 with packing fraction below close packing in d dimensions.
void require_density(int d, double n, double sigma);

}  // namespace haff::theory
