#pragma once
// Parameters of a homogeneous DSMC run (md/dsmc/simulation.hpp).

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "md/common/enumerations.hpp"
#include "md/rules/rule.hpp"

namespace haff::md::dsmc {

// A mixture of S >= 2 species (docs/dsmc.md, "Mixtures"): particles first[s] .. first[s] + count[s] - 1
// (identity order, blocks in the order of the species) are species s. Empty: one species of
// Parameters::mass and sigma.
struct MixtureParameters {
  std::vector<double> mass, sigma;   // per species
  std::vector<std::uint32_t> count;  // per species, each >= 1, summing to N
  std::vector<double> chi;           // S x S row-major: the Enskog factor of each pair (hard spheres)
  std::vector<double> restitution;   // S x S row-major, symmetric
  NoiseScaling scaling = NoiseScaling::force;

  [[nodiscard]] bool empty() const { return mass.empty(); }
  [[nodiscard]] std::size_t size() const { return mass.size(); }
  void validate(std::size_t n) const {
    const std::size_t S = size();
    if (S < 2 || S > 255) throw std::invalid_argument(fmt::format("a mixture has 2 to 255 species, got {}", S));
    if (sigma.size() != S || count.size() != S || chi.size() != S * S || restitution.size() != S * S)
      throw std::invalid_argument("the mixture's parameters do not have one entry per species (pair)");
    std::size_t total = 0;
    for (std::size_t i = 0; i < S; ++i) {
      if (!(mass[i] > 0.0) || !std::isfinite(mass[i]) || !(sigma[i] > 0.0) || !std::isfinite(sigma[i]))
        throw std::invalid_argument(fmt::format("species {}: the mass and the diameter must be positive", i));
      if (count[i] < 1) throw std::invalid_argument(fmt::format("species {} has no particle", i));
      total += count[i];
      for (std::size_t j = 0; j < S; ++j) {
        if (!(chi[i * S + j] > 0.0) || !std::isfinite(chi[i * S + j]))
          throw std::invalid_argument("a mixture's contact value chi_ij must be positive");
        check_restitution(restitution[i * S + j]);
        if (restitution[i * S + j] != restitution[j * S + i] || chi[i * S + j] != chi[j * S + i])
          throw std::invalid_argument("a mixture's restitution and chi matrices must be symmetric");
      }
    }
    if (total != n) throw std::invalid_argument(fmt::format("the species' counts sum to {}, not N = {}", total, n));
  }
};

struct Parameters {
  // Number density n of the gas the N simulated particles stand for; with sigma and chi it sets
  // the hard-sphere collision rate, and with N the volume N/n of the box the observers see.
  double number_density = 0.02;
  double sigma = 1.0;
  double mass = 1.0;
  // Enskog pair correlation at contact: a constant factor of the hard-sphere rate (1: Boltzmann).
  // The caller computes it, e.g. with haff::theory::contact_value (Carnahan-Starling, Henderson).
  double chi = 1.0;
  // The restitution of the rule the simulation builds when it is given none (Rule(RuleParameters)
  // with r set; ConstantRestitution by default); the rule then holds the restitution.
  double restitution = 1.0;
  // Collision frequency per particle of the Maxwell kernel (unused by the hard-sphere kernel).
  double maxwell_frequency = 0.0;
  std::uint64_t seed = 1;
  std::uint64_t realisation = 0;
  // Integrate free-flight positions x += v dt (one log per collision for its time), so that
  // displacement observers (mean-square displacement) work. Off: every position is the origin.
  bool track_positions = false;
  // The hard-sphere majorant bounds the largest speed; it is recomputed exactly whenever the gas
  // has cooled by 10% since the last recomputation, and at the latest after this many collisions
  // per particle (in between the bound only rises, when a collision or kick creates a faster
  // particle). One recomputation is two passes over the N particles.
  double refresh_tau = 8.0;
  // A mixture; empty: one species (mass, sigma, chi and the rule's restitution).
  MixtureParameters mixture;

  void validate(bool maxwell_kernel) const {
    auto positive = [](const char* key, double v) {
      if (!(v > 0.0) || !(v < 1e300))
        throw std::invalid_argument(fmt::format("{} must be positive and finite, got {}", key, v));
    };
    positive("the number density n", number_density);
    positive("the diameter sigma", sigma);
    positive("the mass m", mass);
    positive("the contact value chi", chi);
    positive("the majorant refresh interval", refresh_tau);
    check_restitution(restitution);
    if (maxwell_kernel) positive("the Maxwell-model collision frequency", maxwell_frequency);
  }
};

}  // namespace haff::md::dsmc
