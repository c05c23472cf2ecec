// Check kinds of granular mixtures (docs/theory.md section 14, docs/dsmc.md "Mixtures"): the
// temperature ratio T1/T2 of a binary mixture against theory::mixture.
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "md/config/species.hpp"
#include "theory/mixture.hpp"
#include "validation/checks/helpers.hpp"
#include "validation/checks/kinds.hpp"

namespace haff::validation::checks {

namespace {

// The configuration's mixture in the theory's terms (species in the order of system.species).
theory::Mixture theory_mixture(const md::config::RunConfig& c) {
  const md::config::SpeciesTable t = md::config::species_table(c);
  theory::Mixture m;
  m.d = static_cast<int>(c.system.d);
  m.n = c.system.number_density();
  const auto x = t.fractions();
  for (std::size_t s = 0; s < t.size(); ++s) m.species.push_back({t.mass[s], t.sigma[s], x[s]});
  m.restitution = t.restitution;
  theory::validate(m);
  return m;
}

}  // namespace

// Per realisation: the mean of T1/T2 (species_temperature) over the samples of a tau window;
// predicted: the Maxwellian-level ratio of the homogeneous cooling state or of the white-noise
// steady state (thermostat.noise_scaling, with the run's A and N); model term: the distance to the
// first-Sonine level (the a2_i the Maxwellian level drops).
void mixture_temperature_ratio(const CheckContext& ctx, Params& p, CheckOutput& out) {
  const auto& c = ctx.config;
  if (!c.system.has_species() || c.system.species_name->size() != 2)
    throw std::invalid_argument("mixture_temperature_ratio needs a binary mixture (two [[system.species]] tables)");
  const Window w = window(p, "tau", p.number("tau_from"), tau_end(c));
  if (ctx.synthetic) {
    out.checks.push_back(
        skipped_check(ctx.name(), ctx.variant.name, "T1 / T2", "synthetic results have no species temperatures"));
    return;
  }
  const Curves T1 = one_time(ctx.results, "species_temperature", 0);
  const Curves T2 = one_time(ctx.results, "species_temperature", 1);
  const auto idx = window_indices(T1.grid, w.from, w.to);
  if (idx.empty()) throw MissingData("mixture_temperature_ratio: no sample in the window");
  std::vector<double> values;
  for (std::size_t r = 0; r < T1.count(); ++r) {
    double s = 0.0;
    for (std::size_t i : idx) s += T1.value[r][i] / T2.value[r][i];
    values.push_back(s / static_cast<double>(idx.size()));
  }
  const theory::Mixture m = theory_mixture(c);
  const bool heated = c.thermostat.kind != md::config::ThermostatKind::named("none");
  double maxwellian = 0.0, sonine = 0.0;
  std::string state;
  if (heated) {
    theory::MixtureHeating h;
    h.amplitude = c.thermostat.A;
    h.particles = c.system.N;
    h.scaling = c.thermostat.noise_scaling == md::NoiseScaling::force ? theory::NoiseScaling::force
                                                                      : theory::NoiseScaling::velocity;
    maxwellian = theory::mixture_heated_ratios(m, h, theory::SonineApproximation::maxwellian)[0];
    sonine = theory::mixture_heated_ratios(m, h, theory::SonineApproximation::linear)[0];
    state = fmt::format("the white-noise steady state ({} scaling, A = {:g}, N = {})",
                        md::config::name(c.thermostat.noise_scaling), h.amplitude, h.particles);
  } else {
    const auto a = theory::mixture_cooling_state(m, theory::SonineApproximation::maxwellian).temperature_fractions;
    const auto b = theory::mixture_cooling_state(m, theory::SonineApproximation::linear).temperature_fractions;
    maxwellian = a[0] / a[1];
    sonine = b[0] / b[1];
    state = "the homogeneous cooling state (zeta_1 = zeta_2)";
  }
  Check k;
  k.name = ctx.name();
  k.observable = "T1 / T2";
  k.estimator = fmt::format(
      "per realisation: mean of T1/T2 (species_temperature) over the {} samples with tau in "
      "[{}, {}]",
      idx.size(), w.from, w.to);
  fill(k, mean_over_realisations(values));
  k.predicted = maxwellian;
  k.prediction = fmt::format(
      "{:.6g}: T1/T2 of {} at the Maxwellian level with the Enskog chi_ij (Garzo & Dufty, "
      "PRE 60, 5706 (1999); theory/mixture)",
      maxwellian, state);
  k.model.push_back({std::abs(sonine - maxwellian),
                     fmt::format("the first-Sonine level gives {:.6g}: the a2_i the Maxwellian level drops", sonine)});
  out.checks.push_back(std::move(k));
}

// The kinds of this file, in the order of the reference (docs/validation.md, `haff validate --check-reference`).
std::vector<CheckKind> mixture_kinds() {
  return {
      {.kind = "mixture_temperature_ratio",
       .observable = "T1/T2",
       .estimator = "time average of T1/T2 of `species_temperature` after `tau_from`",
       .prediction =
           "Maxwellian T1/T2 of the HCS or the white-noise state (theory/mixture); model: the first-Sonine gap",
       .parameters = {"tau_from", "tau_to"},
       .parameter_notes = "",
       .run = mixture_temperature_ratio},
  };
}

}  // namespace haff::validation::checks
