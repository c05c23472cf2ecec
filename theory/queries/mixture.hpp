#pragma once
// The prediction behind `haff theory mixture --json` and haff.theory.mixture(): a binary granular
// mixture's homogeneous cooling state and white-noise steady states under both noise conventions,
// at the Maxwellian level and at the first Sonine level (keys ending in _sonine), as one JSON
// object (docs/theory.md, section 14, lists the keys and their units).

#include <optional>

#include <nlohmann/json.hpp>

#include "theory/closed_form/noise.hpp"
#include "theory/mixture.hpp"

namespace haff::theory::queries {

// Units: species 2 is the reference, m_2 = mass and sigma_2 = sigma; m_1 = mass_ratio m_2,
// sigma_1 = size_ratio sigma_2; n is the total number density N/V in the length unit of sigma.
// r sets every pair restitution that r11, r22 or r12 does not.
struct MixtureInputs {
  int d = 3;
  double n = 0.02;
  double mass_ratio = 1.0;
  double size_ratio = 1.0;
  double x1 = 0.5;
  std::optional<double> r, r11, r22, r12;
  double mass = 1.0;
  double sigma = 1.0;
  double A = 0.001;
  long long N = 500000;
  double noise_variance = closed_form::uniform_noise_variance;
  double force_reference_mass = 0.0;  // 0: the mean mass x_1 m_1 + x_2 m_2

  // The mixture (validated); throws std::invalid_argument naming the option when a restitution
  // is missing.
  [[nodiscard]] Mixture mixture() const;
  [[nodiscard]] MixtureHeating heating(NoiseScaling scaling) const;
  [[nodiscard]] nlohmann::json inputs() const;
};

nlohmann::json mixture(const MixtureInputs& in);

}  // namespace haff::theory::queries
