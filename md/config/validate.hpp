#pragma once
// Steps of loading after each key has been read on its own (internal to md/config).

#include <set>
#include <span>
#include <string>
#include <vector>

#include "md/config/config.hpp"

namespace haff::md::config {

// Warnings for keys that were given but have no effect under the other settings.
std::vector<std::string> ignored_keys(const RunConfig& config, const std::set<std::string>& given);
// Resets keys that have no effect to their defaults, so equal runs have equal configurations.
void canonicalise(RunConfig& config);
// Fills the defaults that depend on other keys (density, grid ends, checkpoint path).
void resolve(RunConfig& config);
// Checks across keys. A check involving a key listed in `bad` (already reported) is skipped.
std::vector<std::string> check(const RunConfig& config, const std::set<std::string>& given,
                               const std::set<std::string>& bad);

// Upper packing fractions. Close packing: pi/sqrt(18) (3D, FCC/HCP), pi/sqrt(12) (2D, hexagonal).
// Random sequential addition saturates at 0.3841 in 3D (Torquato, Uche and Stillinger, Phys. Rev. E
// 74, 061308 (2006)) and 0.5472 in 2D (Hinrichsen, Feder and Jossang, J. Stat. Phys. 44, 793
// (1986)) and slows sharply well before: random placement is accepted up to 0.30 (3D) and 0.45
// (2D). The configuration check and the placement itself both use beyond_random_placement_limit,
// so a configuration that passes `--check` is never refused by the placement.
double close_packing_fraction(int d);
double random_placement_limit(int d);
// N v_d sigma^d / V for the box edges, the one expression used by the check and the placement.
double packing_fraction_in_box(int d, double particles, double sigma, std::span<const double> edges);
bool beyond_random_placement_limit(int d, double packing_fraction);

}  // namespace haff::md::config
