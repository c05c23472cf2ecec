#pragma once
// The run's units as H5MD 1.1 unit strings (units module 1.0, docs/output.md "Units"). A run has
// no physical units: lengths are in the unit of system.sigma, masses in that of system.mass and
// times in the unit they imply with initial.T0 (T = m <c^2> / d is an energy). The unit system
// is therefore declared "reduced" in /h5md/modules/units, and its three base symbols are named
// after their dimension, as the series' free-text `units` attributes already do.

namespace haff::md::io::units {

inline constexpr const char* system = "reduced";
inline constexpr const char* length = "length";
inline constexpr const char* time = "time";
inline constexpr const char* velocity = "length time-1";

}  // namespace haff::md::io::units
