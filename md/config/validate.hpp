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

// Close packing: pi/sqrt(18) (3D, FCC/HCP), pi/sqrt(12) (2D, hexagonal). How far random placement
// goes is md/init/placement.hpp's (random_placement_limit), shared with the placement itself.
double close_packing_fraction(int d);

}  // namespace haff::md::config
