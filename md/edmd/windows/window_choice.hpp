#pragma once
// The automatic choices of the windowed engine: the window length W from the temperature, and
// the grid's cell edge from the density.
//
// W is a fixed number of mean free times, so it follows T as the gas cools (W grows like
// T^(-1/2)) and each window holds about the same number of collisions per particle. The cell edge
// is matched to the box a typical particle sweeps over one window, sigma + |v| W: about the mean
// free path times the window fraction, plus one diameter. docs/engine.md ("Windowed scheme") has
// the measurements behind the constants.

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace haff::md::windows {

// Window length in mean free times when none is given.
inline constexpr double default_window_mean_free_times = 0.2;

// Dilute-gas (Boltzmann) collision frequency per particle at temperature T: 4 n sigma^2
// sqrt(pi T / m) in 3D, 2 n sigma sqrt(pi T / m) in 2D [Brilliantov & Poeschel, ch. 6]. The
// Enskog factor is left out: the choice only sets a scale.
template <int D>
[[nodiscard]] inline double dilute_collision_frequency(double number_density, double sigma, double T, double mass) {
  const double s = std::sqrt(std::numbers::pi * T / mass);
  return D == 3 ? 4.0 * number_density * sigma * sigma * s : 2.0 * number_density * sigma * s;
}

// Mean free path of the dilute gas, 1 / (sqrt(2) pi n sigma^2) in 3D, 1 / (2 sqrt(2) n sigma) in 2D.
template <int D>
[[nodiscard]] inline double dilute_mean_free_path(double number_density, double sigma) {
  return D == 3 ? 1.0 / (std::numbers::sqrt2 * std::numbers::pi * number_density * sigma * sigma)
                : 1.0 / (2.0 * std::numbers::sqrt2 * number_density * sigma);
}

// Window length: `mean_free_times` mean free times at temperature T (infinite when T = 0).
template <int D>
[[nodiscard]] inline double window_length_for(double mean_free_times, double number_density, double sigma, double T,
                                              double mass) {
  const double w = dilute_collision_frequency<D>(number_density, sigma, T, mass);
  return w > 0.0 ? mean_free_times / w : std::numeric_limits<double>::infinity();
}

// Cell edge for windows of `mean_free_times`: one diameter plus 0.9 times the distance a particle
// travels at the mean speed in one window (about mean_free_times mean free paths); 3 sigma at
// n = 0.02 and W = 0.2 mean free times, where the measured cost is flat between 3 and 4 sigma
// (docs/engine.md, "Windowed scheme").
template <int D>
[[nodiscard]] inline double default_window_cell_edge(double mean_free_times, double number_density, double sigma) {
  return sigma + 0.9 * mean_free_times * dilute_mean_free_path<D>(number_density, sigma);
}

}  // namespace haff::md::windows
