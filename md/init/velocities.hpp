#pragma once
// Initial velocities: i.i.d. components, total momentum exactly zero, temperature T0.

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "md/common/enumerations.hpp"
#include "md/common/vec.hpp"

namespace haff::md {

// Components drawn i.i.d. from the distribution, the mean subtracted, scaled so that
// T = m <v^2> / d = T0, and then put on a grid of spacing 2^-40 sqrt(T0/m) with integer
// arithmetic so that the exact sum of every component over particles is zero (not just to
// round-off); T then equals T0 to about 1e-12 relative.
template <int D>
std::vector<Vec<D>> draw_velocities(std::size_t n, VelocityDistribution dist, double T0, double mass,
                                    std::uint64_t seed, std::uint64_t realisation);

// A mixture: particle i of mass masses[i]. The components are drawn as for one species of unit
// mass (the same stream), divided by sqrt(m_i) so that every species starts at T0 on average, the
// mass-averaged velocity is removed and all are scaled by one factor to sum_i m_i |v_i|^2 = d N T0.
template <int D>
std::vector<Vec<D>> draw_mixture_velocities(const std::vector<double>& masses, VelocityDistribution dist, double T0,
                                            std::uint64_t seed, std::uint64_t realisation);

}  // namespace haff::md
