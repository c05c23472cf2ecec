#include "theory/queries/mixture.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace haff::theory::queries {

namespace {

nlohmann::json finite_or_null(double x) {
  return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
}

double restitution(const std::optional<double>& pair, const std::optional<double>& all, const char* option) {
  if (pair) return *pair;
  if (all) return *all;
  throw std::invalid_argument(std::string("no restitution for ") + option + ": give " + option + " or --r");
}

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// The heated state of one noise convention: the ratio always (it does not depend on A), the
// temperatures when a steady state exists (A > 0 and dissipation), null otherwise.
void add_heated(nlohmann::json& j, const Mixture& m, const MixtureHeating& h, const std::string& name,
                SonineApproximation approximation) {
  const bool sonine = approximation == SonineApproximation::linear;
  const std::string key = "_heated_" + name + (sonine ? "_sonine" : "");
  const auto ratios = mixture_heated_ratios(m, h, approximation);
  j["temperature_ratio" + key] = ratios[0] / ratios[1];
  if (sonine) {
    const auto a = sonine_coefficients(m, ratios, SonineState::white_noise);
    j["a2_1" + key] = a[0];
    j["a2_2" + key] = a[1];
  } else {
    const auto H = species_heating_rates(m, h);
    j["heating_rate_1_" + name] = H[0];
    j["heating_rate_2_" + name] = H[1];
  }
  double T1 = nan, T2 = nan, T = nan, rate = nan;
  if (mixture_has_steady_state(m, h)) {
    const MixtureSteadyState st = mixture_steady_state(m, h, approximation);
    T1 = st.temperatures[0];
    T2 = st.temperatures[1];
    T = st.temperature;
    rate = st.collision_rate;
  }
  j["T1" + key] = finite_or_null(T1);
  j["T2" + key] = finite_or_null(T2);
  j["T" + key] = finite_or_null(T);
  j["collision_rate" + key] = finite_or_null(rate);
}

void add_cooling(nlohmann::json& j, const Mixture& m, SonineApproximation approximation) {
  const std::string tail = approximation == SonineApproximation::linear ? "_sonine" : "";
  const MixtureCoolingState s = mixture_cooling_state(m, approximation);
  const auto& g = s.temperature_fractions;
  j["temperature_ratio_hcs" + tail] = g[0] / g[1];
  j["T1_over_T_hcs" + tail] = g[0];
  j["T2_over_T_hcs" + tail] = g[1];
  j["cooling_rate" + tail] = s.cooling_rate_tau;
  j["cooling_rate_t" + tail] = s.cooling_rate_t;
  j["collision_rate_t" + tail] = s.collision_rate_t;
  if (approximation == SonineApproximation::linear) {
    j["a2_1_hcs_sonine"] = s.a2[0];
    j["a2_2_hcs_sonine"] = s.a2[1];
  }
  // omega_ij at T = 1 (they scale as sqrt(T)): [[omega_11, omega_12], [omega_21, omega_22]].
  const auto w = pair_collision_frequencies(m, g, s.a2);
  j["pair_collision_frequencies_t" + tail] = {{w[0], w[1]}, {w[2], w[3]}};
}

}  // namespace

Mixture MixtureInputs::mixture() const {
  BinaryMixtureInputs b;
  b.d = d;
  b.n = n;
  b.mass_ratio = mass_ratio;
  b.size_ratio = size_ratio;
  b.x1 = x1;
  b.r11 = restitution(r11, r, "--r11");
  b.r22 = restitution(r22, r, "--r22");
  b.r12 = restitution(r12, r, "--r12");
  b.mass2 = mass;
  b.sigma2 = sigma;
  return binary_mixture(b);
}

MixtureHeating MixtureInputs::heating(NoiseScaling scaling) const {
  return {A, noise_variance, N, scaling, force_reference_mass};
}

nlohmann::json MixtureInputs::inputs() const {
  const auto opt = [](const std::optional<double>& x) { return x ? nlohmann::json(*x) : nlohmann::json(nullptr); };
  return {{"d", d},
          {"n", n},
          {"mass_ratio", mass_ratio},
          {"size_ratio", size_ratio},
          {"x1", x1},
          {"r", opt(r)},
          {"r11", opt(r11)},
          {"r22", opt(r22)},
          {"r12", opt(r12)},
          {"mass", mass},
          {"sigma", sigma},
          {"A", A},
          {"N", N},
          {"noise_variance", noise_variance},
          {"force_reference_mass", force_reference_mass}};
}

nlohmann::json mixture(const MixtureInputs& in) {
  const Mixture m = in.mixture();
  const auto force = in.heating(NoiseScaling::force);
  const auto velocity = in.heating(NoiseScaling::velocity);
  species_heating_rates(m, force);  // validates A, N, the noise variance and the reference mass first
  nlohmann::json j;
  for (const auto approximation : {SonineApproximation::maxwellian, SonineApproximation::linear}) {
    add_cooling(j, m, approximation);
    add_heated(j, m, force, "force", approximation);
    add_heated(j, m, velocity, "velocity", approximation);
  }
  const auto chi = contact_values(m);
  j["chi_11"] = chi[0];
  j["chi_12"] = chi[1];
  j["chi_22"] = chi[3];
  j["packing_fraction"] = packing_fraction(m);
  j["m1"] = m.species[0].mass;
  j["m2"] = m.species[1].mass;
  j["sigma1"] = m.species[0].sigma;
  j["sigma2"] = m.species[1].sigma;
  j["r11"] = m.r(0, 0);
  j["r22"] = m.r(1, 1);
  j["r12"] = m.r(0, 1);
  j["mean_mass"] = mean_mass(m);
  j["force_reference_mass"] = noise_reference_mass(m, force);
  j["inputs"] = in.inputs();
  return j;
}

}  // namespace haff::theory::queries
