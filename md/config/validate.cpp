#include "md/config/validate.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <initializer_list>
#include <limits>
#include <numbers>
#include <numeric>

#include <fmt/format.h>

#include "md/common/marks.hpp"
#include "md/config/engine_scheme.hpp"
#include "md/config/schema.hpp"
#include "md/config/species.hpp"
#include "md/config/work_estimate.hpp"
#include "md/edmd/box_limits.hpp"
#include "md/edmd/cells.hpp"
#include "md/init/placement.hpp"
#include "md/observers/registry.hpp"
#include "md/thermostats/defaults.hpp"
#include "theory/closed_form/collisions.hpp"
#include "theory/closed_form/statics.hpp"

namespace haff::md::config {

double close_packing_fraction(int d) {
  return theory::closed_form::close_packing_fraction(d);
}
std::vector<std::string> ignored_keys(const RunConfig& config, const std::set<std::string>& given) {
  std::vector<std::string> out;
  for (const auto& spec : schema())
    if (spec.used_when && given.count(spec.path) && !spec.used_when->holds(config))
      out.push_back(fmt::format("{} is ignored: it only has an effect when {}", spec.path, spec.used_when->text));
  return out;
}

void canonicalise(RunConfig& config) {
  std::vector<const KeySpec*> unused;  // decided on the config as given, before anything is reset
  for (const auto& spec : schema())
    if (spec.used_when && !spec.used_when->holds(config)) unused.push_back(&spec);
  for (const KeySpec* spec : unused) spec->reset(config);
}

namespace {

// The production end in a clock, when it is known in that clock.
std::optional<double> end_in(const ProductionConfig& p, Clock clock) {
  return clock == Clock::tau ? p.tau_max : p.t_max;
}

bool regular(const GridConfig& g) {
  return g.spacing == GridSpacing::linear || g.spacing == GridSpacing::log;
}

}  // namespace

// The species of a mixture when their columns agree (sizes, counts from fractions, the matrix's
// size), else nullopt: what resolve() may use before validation reports the problem.
std::optional<SpeciesTable> usable_species(const RunConfig& c) {
  const auto& s = c.system;
  if (!s.has_species() || !s.species_mass || !s.species_sigma || (!s.species_fraction == !s.species_N))
    return std::nullopt;
  const std::size_t S = s.species_name->size();
  if (S < 1 || s.species_mass->size() != S || s.species_sigma->size() != S ||
      (s.species_fraction && s.species_fraction->size() != S) || (s.species_N && s.species_N->size() != S))
    return std::nullopt;
  if (c.production.r_matrix && c.production.r_matrix->size() != S * S) return std::nullopt;
  if (s.N < 1) return std::nullopt;
  auto t = species_table(c);
  for (auto n : t.count)
    if (n < 1) return std::nullopt;
  return t;
}

// The default kick interval needs a steady state (0 < r < 1) and valid system parameters; when they
// are out of range the key stays absent and validation reports the real error.
void resolve_kick_interval(RunConfig& c) {
  if (c.thermostat.dt || !find_key("thermostat.dt")->used_when->holds(c)) return;
  double r = c.production.r;
  double sigma = c.system.sigma, mass = c.system.mass;
  const double A = c.thermostat.A;
  if (c.system.has_species()) {
    // A mixture: the mole-fraction means of the diameter, the mass and the pair restitution
    // (the default is a scale, 0.1 mean free times; validation reports inconsistent species).
    const auto t = usable_species(c);
    if (!t) return;
    const auto x = t->fractions();
    const std::size_t S = t->size();
    sigma = mass = r = 0.0;
    for (std::size_t i = 0; i < S; ++i) {
      sigma += x[i] * t->sigma[i];
      mass += x[i] * t->mass[i];
      for (std::size_t j = 0; j < S; ++j) r += x[i] * x[j] * t->restitution[i * S + j];
    }
  }
  if (!(r > 0.0 && r < 1.0) || !(sigma > 0.0) || !(mass > 0.0) || !(A > 0.0) || c.system.N < 2) return;
  if (c.system.d != 2 && c.system.d != 3) return;
  double n = 0.0;
  try {
    n = c.system.number_density();
  } catch (const std::exception&) {
    return;
  }
  if (!(n > 0.0) || !std::isfinite(n)) return;
  const double dt =
      thermostat_defaults::dt(static_cast<int>(c.system.d), n, sigma, mass, r, A, static_cast<std::size_t>(c.system.N));
  if (dt > 0.0 && std::isfinite(dt)) c.thermostat.dt = dt;
}

// The DSMC rate constants when not given: the Enskog chi at the packing fraction (the theory's
// contact value: Carnahan-Starling in 3D, Henderson in 2D) and, for the Maxwell kernel, the
// hard-sphere Enskog collision frequency at T0. Out-of-range inputs leave them absent for
// validation to report.
void resolve_dsmc(RunConfig& c) {
  if (c.system.solver != Solver::dsmc || (c.system.d != 2 && c.system.d != 3)) return;
  double sigma = c.system.sigma, mass = c.system.mass;
  if (c.system.has_species()) {
    // The Maxwell kernel's default frequency for a mixture: the hard-sphere value of the
    // mole-fraction mean diameter and mass (a scale; every pair collides at the same rate).
    const auto t = usable_species(c);
    if (!t) return;
    const auto x = t->fractions();
    sigma = mass = 0.0;
    for (std::size_t i = 0; i < t->size(); ++i) {
      sigma += x[i] * t->sigma[i];
      mass += x[i] * t->mass[i];
    }
  }
  if (!(sigma > 0.0) || !(mass > 0.0) || c.system.N < 1) return;
  double n = 0.0;
  try {
    n = c.system.number_density();
  } catch (const std::exception&) {
    return;
  }
  const double phi = theory::closed_form::packing_fraction(static_cast<int>(c.system.d), n, sigma);
  if (!(n > 0.0) || !std::isfinite(n) || !(phi < close_packing_fraction(static_cast<int>(c.system.d)))) return;
  // A mixture's pairs each have their own chi_ij when dsmc.chi is left out (md/run/solvers.hpp).
  if (c.dsmc.kernel == DsmcKernel::hard_sphere && !c.dsmc.chi && !c.system.has_species())
    c.dsmc.chi = theory::closed_form::contact_value(static_cast<int>(c.system.d), phi);
  if (c.dsmc.kernel == DsmcKernel::maxwell && !c.dsmc.maxwell_frequency && c.initial.T0 > 0.0 &&
      std::isfinite(c.initial.T0))
    c.dsmc.maxwell_frequency =
        theory::closed_form::collision_frequency_at_unit_temperature(static_cast<int>(c.system.d), n, sigma, mass) *
        std::sqrt(c.initial.T0);
}

void resolve(RunConfig& c) {
  if (!c.system.n && !c.system.box) c.system.n = 0.02;
  if (regular(c.sampling.tau) && !c.sampling.tau.stop) c.sampling.tau.stop = c.production.tau_max;
  if (regular(c.sampling.t) && !c.sampling.t.stop) c.sampling.t.stop = c.production.t_max;
  if (!c.sampling.tau_w.empty() && regular(c.sampling.lag) && !c.sampling.lag.stop) {
    const auto end = end_in(c.production, c.sampling.clock);
    const double w = c.sampling.tau_w.front();
    if (end && *end > w) {
      // The last lag ends at the production end: w + (end - w) can round past it, and a pair past
      // the end is never sampled.
      double lag = *end - w;
      while (w + lag > *end) lag = std::nextafter(lag, 0.0);
      c.sampling.lag.stop = lag;
    }
  }
  if (!c.checkpoint.path) c.checkpoint.path = c.output.path + ".checkpoint";
  resolve_kick_interval(c);
  resolve_dsmc(c);
}

namespace {

class Checks {
 public:
  Checks(const RunConfig& c, const std::set<std::string>& given, const std::set<std::string>& bad)
      : c_(c), given_(given), bad_(bad) {}

  std::vector<std::string> run() {
    const std::size_t before = errors_.size();
    species();
    system();
    system_ok_ = errors_.size() == before;
    production();
    countable_ends();
    sampling();
    output();
    limits_of_the_run();
    return std::move(errors_);
  }

 private:
  const RunConfig& c_;
  const std::set<std::string>& given_;
  std::set<std::string> bad_;  // grows as checks fail, so that follow-on errors are not reported
  std::vector<std::string> errors_;
  bool system_ok_ = false;  // system() found nothing wrong (the box and N are usable)

  // True when none of the keys has already been reported.
  bool clean(std::initializer_list<std::string_view> keys) const {
    for (auto k : keys)
      if (bad_.count(std::string(k))) return false;
    return true;
  }
  void error(std::string message, std::initializer_list<std::string_view> keys = {}) {
    errors_.push_back(std::move(message));
    for (auto k : keys) bad_.insert(std::string(k));
  }

  void required_when() {
    for (const auto& spec : schema())
      if (spec.required_when && spec.required_when->holds(c_) && !spec.get(c_) && clean({spec.path}))
        error(fmt::format("{} is required when {} ({}{}): {}", spec.path, spec.required_when->text, spec.type_text(),
                          spec.allowed_text().empty() ? "" : " in " + spec.allowed_text(), spec.doc));
  }

  void system() {
    const auto& s = c_.system;
    if (given_.count("system.n") && given_.count("system.box")) {
      error(
          "system.n and system.box are both given: give one of them (n makes a cubic box of that density, box "
          "gives the edges)");
      return;
    }
    if (!clean({"system.n", "system.box", "system.d", "system.N", "system.sigma"})) return;
    if (s.box && s.box->size() != static_cast<std::size_t>(s.d)) {
      error(fmt::format("system.box has {} edges but system.d = {}: give one edge per dimension", s.box->size(), s.d));
      return;
    }
    const auto edges = s.box_edges();
    const double largest =
        s.has_species() && species_ok_ ? *std::max_element(s.species_sigma->begin(), s.species_sigma->end()) : s.sigma;
    for (std::size_t i = 0; i < edges.size(); ++i) {
      if (edges[i] > 2.0 * largest) continue;
      // Within 2 sigma a particle could meet two periodic images of the same neighbour at once.
      if (s.box)
        error(fmt::format("system.box[{}] = {} must exceed 2 system.sigma = {} (one periodic image per pair)", i,
                          format_real(edges[i]), format_real(2.0 * s.sigma)));
      else
        error(
            fmt::format("the box edge (N/n)^(1/d) = {} from system.N = {} and system.n = {} must exceed 2 "
                        "system.sigma = {} (one periodic image per pair): raise N or lower n",
                        format_real(edges[i]), s.N, format_real(*s.n), format_real(2.0 * s.sigma)));
      return;
    }
    const bool mixture = s.has_species() && species_ok_;
    const double phi =
        mixture ? s.packing_fraction() : packing_fraction_in_box(s.d, static_cast<double>(s.N), s.sigma, edges);
    const std::string diameters = mixture ? "the diameters of system.species" : "system.sigma";
    const std::string source = s.box ? "system.N, system.box and " + diameters
                                     : fmt::format("system.n = {} and {}", format_real(*s.n), diameters);
    if (phi >= close_packing_fraction(s.d)) {
      error(fmt::format("{} give packing fraction {}, {} close packing {} in d = {}", source, format_real(phi),
                        phi > close_packing_fraction(s.d) ? "above" : "at", format_real(close_packing_fraction(s.d)),
                        s.d));
    } else if (s.solver == Solver::edmd && c_.initial.placement == Placement::random &&
               beyond_random_placement_limit(s.d, phi) && clean({"initial.placement"})) {
      error(
          fmt::format("{} give packing fraction {}, beyond {}, the most random sequential placement reaches "
                      "in reasonable time in d = {}: set initial.placement = \"lattice\"",
                      source, phi, random_placement_limit(s.d), s.d));
    }
  }

  bool species_ok_ = false;  // system.species is given and consistent

  // A mixture ([[system.species]]): consistent columns, one style of amounts, counts of at least
  // one particle summing to system.N, distinct names, a square symmetric restitution matrix; the
  // solvers and rules that take a mixture.
  void species() {
    const auto& s = c_.system;
    const auto& matrix = c_.production.r_matrix;
    if (!s.has_species()) {
      for (const auto& [key, set] : {std::pair{"system.species.mass", s.species_mass.has_value()},
                                     std::pair{"system.species.sigma", s.species_sigma.has_value()},
                                     std::pair{"system.species.fraction", s.species_fraction.has_value()},
                                     std::pair{"system.species.N", s.species_N.has_value()}})
        if (set && clean({key}))
          error(fmt::format("{} is given without system.species.name: name every species", key), {key});
      return;
    }
    const std::vector<std::string> columns{"system.species.name", "system.species.mass", "system.species.sigma",
                                           "system.species.fraction", "system.species.N"};
    for (const auto& key : columns)
      if (!clean({key})) return;
    const std::size_t S = s.species_name->size();
    if (S < 2) {
      error(fmt::format("system.species has {} species: a mixture needs at least two (one species is "
                        "system.mass and system.sigma)",
                        S),
            {"system.species.name"});
      return;
    }
    if (S > 255) {
      error(fmt::format("system.species has {} species: at most 255 (each particle's species is one byte)", S),
            {"system.species.name"});
      return;
    }
    bool ok = true;
    auto column = [&](const char* key, const std::optional<std::vector<double>>& v, bool needed) {
      if (!v) {
        if (needed) {
          error(fmt::format("{} is missing: give every species its {}", key, std::string(key).substr(15)), {key});
          ok = false;
        }
        return;
      }
      if (v->size() != S) {
        error(fmt::format("{} has {} entries but system.species.name has {}: one per species", key, v->size(), S),
              {key});
        ok = false;
      }
    };
    column("system.species.mass", s.species_mass, true);
    column("system.species.sigma", s.species_sigma, true);
    column("system.species.fraction", s.species_fraction, false);
    column("system.species.N", s.species_N, false);
    for (std::size_t i = 0; i < S; ++i) {
      const auto& n = (*s.species_name)[i];
      if (n.empty()) {
        error(fmt::format("system.species[{}].name is empty: name every species", i), {"system.species.name"});
        ok = false;
      }
      for (std::size_t j = 0; j < i; ++j)
        if ((*s.species_name)[j] == n && !n.empty()) {
          error(fmt::format("system.species[{}].name = {} is also the name of system.species[{}]: names must be "
                            "distinct",
                            i, quote_toml(n), j),
                {"system.species.name"});
          ok = false;
        }
    }
    if (s.species_fraction && s.species_N) {
      error(
          "system.species gives both fraction and N: give the amounts in one style for every species, fractions "
          "(summing to 1) or counts (summing to system.N)",
          {"system.species.fraction", "system.species.N"});
      return;
    }
    if (!s.species_fraction && !s.species_N) {
      error("system.species gives neither fraction nor N: give every species a fraction (summing to 1) or a count N",
            {"system.species.fraction"});
      return;
    }
    if (!ok) return;
    if (s.species_fraction) {
      const double sum = std::accumulate(s.species_fraction->begin(), s.species_fraction->end(), 0.0);
      if (!(std::abs(sum - 1.0) <= 1e-9)) {
        error(fmt::format("system.species.fraction sums to {}, not 1 (beyond round-off, 1e-9): the mole fractions "
                          "of the species must add up to 1",
                          format_real(sum)),
              {"system.species.fraction"});
        return;
      }
      if (clean({"system.N"})) {
        const auto counts = species_counts(s.N, *s.species_fraction);
        for (std::size_t i = 0; i < S; ++i)
          if (counts[i] < 1) {
            error(fmt::format("system.species[{}].fraction = {} gives no particle of species {} among system.N = {}: "
                              "raise the fraction or N",
                              i, format_real((*s.species_fraction)[i]), quote_toml((*s.species_name)[i]), s.N),
                  {"system.species.fraction"});
            return;
          }
      }
    } else {
      for (std::size_t i = 0; i < S; ++i)
        if ((*s.species_N)[i] != std::floor((*s.species_N)[i])) {
          error(fmt::format("system.species.N[{}] = {} is not a whole number of particles", i,
                            format_real((*s.species_N)[i])),
                {"system.species.N"});
          return;
        }
      const double sum = std::accumulate(s.species_N->begin(), s.species_N->end(), 0.0);
      if (clean({"system.N"}) && sum != static_cast<double>(s.N)) {
        error(fmt::format("system.species.N sums to {} particles but system.N = {}: the counts must add up to N",
                          format_real(sum), s.N),
              {"system.species.N", "system.N"});
        return;
      }
    }
    if (matrix && clean({"production.r_matrix"})) {
      if (matrix->size() != S * S) {
        const auto rows = static_cast<std::size_t>(std::llround(std::sqrt(static_cast<double>(matrix->size()))));
        error(fmt::format("production.r is a {} x {} matrix but system.species has {} species: one row and column "
                          "per species",
                          rows, rows, S),
              {"production.r_matrix"});
        return;
      }
      for (std::size_t i = 0; i < S; ++i)
        for (std::size_t j = 0; j < i; ++j)
          if ((*matrix)[i * S + j] != (*matrix)[j * S + i]) {
            error(fmt::format("production.r is not symmetric: production.r[{}][{}] = {} but production.r[{}][{}] = "
                              "{} (the restitution of a pair does not depend on the order of its partners)",
                              i, j, format_real((*matrix)[i * S + j]), j, i, format_real((*matrix)[j * S + i])),
                  {"production.r_matrix"});
            return;
          }
    }
    species_ok_ = true;
    // What takes a mixture so far: DSMC, constant restitution, global white-noise kicks.
    if (s.solver == Solver::edmd && clean({"system.solver"}))
      error(
          "system.species is not available with system.solver = \"edmd\" yet: the event-driven engines simulate "
          "one species; use system.solver = \"dsmc\"",
          {"system.solver"});
    if (c_.production.rule != CollisionRule::of<ConstantRestitution>() && clean({"production.rule"}))
      error(fmt::format("production.rule = {} is not available with system.species: a mixture has constant "
                        "restitution (a number or one per pair of species, production.r) for now",
                        quote_toml(name(c_.production.rule))),
            {"production.rule"});
    if (c_.thermostat.kind == ThermostatKind::of<WhiteNoisePoisson<3>>() && clean({"thermostat.kind"}))
      error(
          "thermostat.kind = \"white_noise_poisson\" is not available with system.species: a mixture is heated by "
          "global kicks (thermostat.kind = \"white_noise\", with thermostat.noise_scaling)",
          {"thermostat.kind"});
  }

  // The value of the key a condition is on, as a message quotes it: production.rule = "tc".
  std::string current(const Condition& condition) const {
    const KeySpec* subject = find_key(condition.subject);
    if (subject && !subject->get(c_)) return fmt::format("no {}", condition.subject);
    return subject ? fmt::format("{} = {}", condition.subject, format_value(*subject->get(c_))) : condition.text;
  }

  // Keys given where they may not be: refused when unused (a rule's parameter under another
  // rule), or refused under a condition; a rule that requires a refused key is refused itself.
  void refused_keys() {
    for (const auto& spec : schema()) {
      if (spec.refused_when_unused && spec.used_when && given_.count(spec.path) && !spec.used_when->holds(c_) &&
          clean({spec.path}))
        error(fmt::format("{} does not apply with {}: it only has an effect when {}; remove it", spec.path,
                          current(*spec.used_when), spec.used_when->text),
              {spec.path});
      if (!spec.refused_when || !spec.refused_when->when.holds(c_)) continue;
      const auto& refusal = *spec.refused_when;
      if (rule_requires(spec.path) && clean({"production.rule"}))
        error(fmt::format("production.rule = {} is not available with {}: it needs {}, and {}",
                          quote_toml(name(c_.production.rule)), current(refusal.when), spec.path, refusal.reason),
              {"production.rule", spec.path});
      else if (spec.get(c_) && clean({spec.path}))
        error(fmt::format("{} does not apply with {}: {}; remove it", spec.path, current(refusal.when), refusal.reason),
              {spec.path});
    }
  }

  // Whether the configuration's rule requires the key `path`.
  bool rule_requires(const std::string& path) const {
    return with_type_at<Rules<3>>(c_.production.rule.index, [&]<class Rule>() {
      for (const ParameterKey& key : Rule::keys)
        if (key.path == path && key.need == Need::required) return true;
      return false;
    });
  }

  // What the configuration's run gives its observers beyond the velocities.
  bool has(bool ObservableNeeds::*need) const {
    if (need == &ObservableNeeds::spins)
      return with_type_at<Rules<3>>(c_.production.rule.index, []<class Rule>() { return has_spins<Rule>; });
    if (need == &ObservableNeeds::positions) return c_.system.solver == Solver::edmd || c_.dsmc.track_positions;
    if (need == &ObservableNeeds::shear) return c_.system.boundary == Boundary::lees_edwards;
    return true;
  }

  // Every observable sampled must have what it needs (md/observers/registry.hpp, ObservableNeeds).
  void observable_needs(bool ObservableNeeds::*need, const std::string& lacking) {
    if (has(need)) return;
    for (const auto& [list, key] : {std::pair{&c_.sampling.observables, "sampling.observables"},
                                    std::pair{&c_.sampling.two_time, "sampling.two_time"}})
      for (const auto& observable : *list)
        for (const auto& entry : observable_registry())
          if (entry.name == observable && entry.needs.*need && clean({key}))
            error(fmt::format("{}: the observable \"{}\" needs {}", key, observable, lacking), {key});
  }

  void production() {
    const auto& p = c_.production;
    required_when();
    refused_keys();
    if (c_.system.solver == Solver::dsmc && c_.dsmc.kernel == DsmcKernel::maxwell &&
        p.rule != CollisionRule::of<ConstantRestitution>() && clean({"production.rule", "dsmc.kernel"}))
      error(fmt::format("production.rule = {} is not available with dsmc.kernel = \"maxwell\": the Maxwell kernel "
                        "has constant restitution only; use dsmc.kernel = \"hard-sphere\"",
                        quote_toml(name(p.rule))),
            {"production.rule", "dsmc.kernel"});
    sheared_run();
    observable_needs(&ObservableNeeds::shear,
                     "a sheared run: set system.boundary = \"lees-edwards\" and system.shear_rate");
    std::string spinning;
    for_each_type<Rules<3>>([&]<std::size_t, class Rule>() {
      if (has_spins<Rule>) spinning += (spinning.empty() ? "" : " or ") + quote_toml(Rule::name);
    });
    observable_needs(&ObservableNeeds::spins,
                     fmt::format("particle spins (production.rule = {}), not production.rule = {}", spinning,
                                 quote_toml(name(p.rule))));
    if (!p.tau_max && !p.t_max && !p.collisions_max &&
        clean({"production.tau_max", "production.t_max", "production.collisions_max"}))
      error(
          "production needs an end: give at least one of production.tau_max, production.t_max and "
          "production.collisions_max",
          {"production.tau_max", "production.t_max"});
  }

  // Lees-Edwards boundaries: DSMC only for now, no thermostat (the shear is the energy input, and
  // a thermostat acting on lab-frame velocities would heat the flow), no tracked positions (DSMC's
  // velocities are the peculiar ones).
  void sheared_run() {
    // A rate without the boundaries that shear would be ignored: a run meant to be sheared would
    // quietly simulate the homogeneous gas.
    if (c_.system.boundary != Boundary::lees_edwards && given_.count("system.shear_rate") &&
        clean({"system.shear_rate"}))
      error(fmt::format("system.shear_rate does not apply with system.boundary = {}: it only has an effect when "
                        "system.boundary = \"lees-edwards\"; set that, or remove system.shear_rate",
                        quote_toml(name(c_.system.boundary))),
            {"system.shear_rate"});
    if (c_.system.boundary != Boundary::lees_edwards || !clean({"system.boundary"})) return;
    if (c_.system.solver == Solver::edmd && clean({"system.solver"}))
      error(
          "system.boundary = \"lees-edwards\" is not available with system.solver = \"edmd\": the event-driven "
          "engines do not have Lees-Edwards boundaries yet; use system.solver = \"dsmc\" (the sheared "
          "Boltzmann-Enskog equation)",
          {"system.boundary", "system.solver"});
    if (c_.thermostat.kind != ThermostatKind::named("none") && clean({"thermostat.kind"}))
      error(fmt::format("thermostat.kind = {} does not apply with system.boundary = \"lees-edwards\": the shear "
                        "heats the gas and collisions cool it, and a thermostat would change that steady state; "
                        "set thermostat.kind = \"none\"",
                        quote_toml(name(c_.thermostat.kind))),
            {"thermostat.kind"});
    if (c_.system.has_species() && clean({"system.species.name"}))
      error(
          "system.species does not apply with system.boundary = \"lees-edwards\": the sheared gas is one species "
          "for now; remove the [[system.species]] tables or use system.boundary = \"periodic\"",
          {"system.species.name"});
    if (c_.system.solver == Solver::dsmc && c_.dsmc.track_positions && clean({"dsmc.track_positions"}))
      error(
          "dsmc.track_positions = true does not apply with system.boundary = \"lees-edwards\": DSMC follows the "
          "peculiar velocities of the sheared gas, whose free flights are not the particles' displacements",
          {"dsmc.track_positions"});
  }

  // A grid's own consistency and its fit inside the production phase.
  void grid(const GridConfig& g, const std::string& prefix, std::optional<double> end, const std::string& end_key,
            double offset, const std::string& offset_text) {
    const std::string spacing = prefix + ".spacing", start = prefix + ".start", stop = prefix + ".stop",
                      values = prefix + ".values";
    if (!clean({spacing, start, stop, values, prefix + ".points"})) return;
    std::optional<double> last;
    if (regular(g)) {
      if (!g.stop) {
        if (clean({end_key}))
          error(fmt::format("{} is required: it defaults to {}, which is not set", stop,
                            end_key.empty() ? "the production end" : end_key));
        return;
      }
      if (!(*g.stop > g.start)) {
        error(fmt::format("{} = {} must be greater than {} = {}", stop, format_real(*g.stop), start,
                          format_real(g.start)));
        return;
      }
      if (g.spacing == GridSpacing::log && !(g.start > 0.0)) {
        error(fmt::format("{} = {} must be > 0 for a log grid ({}.include_zero adds a point at 0)", start,
                          format_real(g.start), prefix));
        return;
      }
      last = *g.stop;
    } else if (g.spacing == GridSpacing::list) {
      if (g.values.empty()) {
        error(fmt::format("{} is empty but {} = \"list\": list the points or choose another spacing", values, spacing));
        return;
      }
      last = g.values.back();
    }
    if (last && end && beyond_end(offset + *last, end_key) && clean({end_key}))
      error(fmt::format("{} = {}{} lies beyond {} = {}: the production phase ends there{}",
                        regular(g) ? stop : values + "[" + std::to_string(g.values.size() - 1) + "]",
                        format_real(*last), offset_text, end_key, format_real(*end), end_detail(end_key)));
  }

  // Points of a list key must lie within the production phase.
  void within_end(const std::vector<double>& points, const std::string& key, Clock clock) {
    std::optional<double> end = end_in(c_.production, clock);
    std::string end_key = clock == Clock::tau ? "production.tau_max" : "production.t_max";
    // In tau, production.collisions_max may end the run first.
    if (clock == Clock::tau && c_.production.collisions_max && c_.system.N > 0) {
      const auto last = static_cast<std::uint64_t>(std::max<std::int64_t>(*c_.production.collisions_max, 0));
      if (!end || (countable(*end) && last < collisions_for_tau(*end, static_cast<std::size_t>(c_.system.N)))) {
        end = 2.0 * static_cast<double>(last) / static_cast<double>(c_.system.N);
        end_key = "production.collisions_max";
      }
    }
    if (points.empty() || !end || !clean({key, end_key})) return;
    if (beyond_end(points.back(), end_key))
      error(fmt::format("{}[{}] = {} lies beyond {} = {}: the production phase ends there{}", key, points.size() - 1,
                        format_real(points.back()), end_key,
                        end_key == "production.collisions_max" ? std::to_string(*c_.production.collisions_max)
                                                               : format_real(*end),
                        end_detail(end_key)),
            {key});
  }

  void sampling() {
    const auto& s = c_.sampling;
    grid(s.tau, "sampling.tau", c_.production.tau_max, "production.tau_max", 0.0, "");
    grid(s.t, "sampling.t", c_.production.t_max, "production.t_max", 0.0, "");
    within_end(s.tau_w, "sampling.tau_w", s.clock);
    if (!s.tau_w.empty() && clean({"sampling.tau_w", "sampling.clock"})) {
      const std::string end_key = s.clock == Clock::tau ? "production.tau_max" : "production.t_max";
      grid(s.lag, "sampling.lag", end_in(c_.production, s.clock), end_key, s.tau_w.front(),
           fmt::format(" (after the first waiting time sampling.tau_w[0] = {})", format_real(s.tau_w.front())));
    }
    within_end(s.histogram.tau, "sampling.histogram.tau", Clock::tau);
    within_end(s.structure.tau, "sampling.structure.tau", Clock::tau);
    within_end(c_.output.snapshots, "output.snapshots", Clock::tau);
    dsmc_positions();
  }

  // DSMC has no positions unless dsmc.track_positions integrates the free flights: what needs
  // them is an error that names it. (The collisional pressure needs none: DSMC reports each
  // collision's impulse and contact vector.)
  void dsmc_positions() {
    observable_needs(&ObservableNeeds::positions,
                     "particle positions, which system.solver = \"dsmc\" does not have: remove it, or set "
                     "dsmc.track_positions = true to integrate the free flights between collisions");
    if (has(&ObservableNeeds::positions)) return;
    if (!c_.output.snapshots.empty() && clean({"output.snapshots"}))
      error(
          "output.snapshots: particle snapshots store positions, which system.solver = \"dsmc\" does not have: "
          "remove output.snapshots, or set dsmc.track_positions = true",
          {"output.snapshots"});
  }

  void output() {
    if (c_.output.path.empty() && clean({"output.path"})) error("output.path is empty: name the result file");
    if (c_.checkpoint.path && clean({"checkpoint.path", "output.path"})) {
      if (c_.checkpoint.path->empty())
        error("checkpoint.path is empty: name the checkpoint file or leave it out");
      else if (*c_.checkpoint.path == c_.output.path)
        error(fmt::format("checkpoint.path = {} is the same file as output.path", quote_toml(c_.output.path)));
    }
    if (c_.ensemble.first > (std::int64_t{1} << 62) - c_.ensemble.realisations &&
        clean({"ensemble.first", "ensemble.realisations"}))
      error("ensemble.first + ensemble.realisations is too large");
  }

  // ---- Limits that the run enforces, checked here with their keys, so that a configuration that
  // passes the check is never refused by the run (kept apart from the checks above).

  // The collision count at which production ends (from production.tau_max and
  // production.collisions_max), when one of them is given and countable.
  [[nodiscard]] std::optional<std::uint64_t> end_collisions() const {
    std::optional<std::uint64_t> end;
    const auto N = static_cast<std::size_t>(std::max<std::int64_t>(c_.system.N, 1));
    if (c_.production.tau_max && countable(*c_.production.tau_max)) end = collisions_for_tau(*c_.production.tau_max, N);
    if (c_.production.collisions_max) {
      const auto m = static_cast<std::uint64_t>(std::max<std::int64_t>(*c_.production.collisions_max, 0));
      end = end ? std::min(*end, m) : m;
    }
    return end;
  }

  // A sample point is taken only if the run reaches it: in tau, at a collision count not beyond
  // the production's last (the run stops right after the collision that reaches tau_max, and a
  // point at tau is taken at the first collision count C with 2 C / N >= tau: md/common/marks.hpp);
  // in t, at or before t_max. Exact: a point one ulp past the end is never sampled, and refused.
  [[nodiscard]] bool beyond_end(double point, const std::string& end_key) const {
    if (end_key == "production.t_max") return c_.production.t_max && point > *c_.production.t_max;
    const auto end = end_collisions();
    if (!end || !countable(point)) return end.has_value();
    return collisions_for_tau(point, static_cast<std::size_t>(c_.system.N)) > *end;
  }

  // The end of production in collisions, for messages about the tau clock.
  [[nodiscard]] std::string end_detail(const std::string& end_key) const {
    if (end_key == "production.t_max") return "";
    const auto end = end_collisions();
    if (!end) return "";
    return fmt::format(" (after collision {} of the N = {} particles, tau = {}); a point past it is never sampled",
                       *end, c_.system.N,
                       format_real(2.0 * static_cast<double>(*end) / static_cast<double>(c_.system.N)));
  }

  // tau N / 2 collisions fit the 63 bits of a collision count (md/common/marks.hpp counts them).
  [[nodiscard]] bool countable(double tau) const {
    return std::isfinite(tau) && tau * static_cast<double>(std::max<std::int64_t>(c_.system.N, 1)) / 2.0 < 0x1p63;
  }

  // Phase ends in tau must be countable as collisions (a larger one never finishes anyway).
  void countable_ends() {
    if (!clean({"system.N"})) return;
    const std::pair<const char*, std::optional<double>> ends[] = {{"equilibration.tau", c_.equilibration.tau},
                                                                  {"production.tau_max", c_.production.tau_max}};
    for (const auto& [key, tau] : ends)
      if (tau && !countable(*tau) && clean({key}))
        error(fmt::format("{} = {} asks for N tau / 2 = {:.3g} collisions of the system.N = {} particles, more than "
                          "a run can count (2^63) or ever finish",
                          key, format_real(*tau), *tau * static_cast<double>(c_.system.N) / 2.0, c_.system.N),
              {key});
  }

  void limits_of_the_run() {
    particles_countable();
    if (system_ok_) {
      box_fits_engine();
      lattice_fits_box();
    }
    grid_points_distinct();
    if (errors_.empty()) run_finishes();
  }

  // Both solvers index particles with 32-bit integers (md/edmd/engine.hpp, md/dsmc/simulation.hpp).
  void particles_countable() {
    if (c_.system.N >= (std::int64_t{1} << 31) && clean({"system.N"}))
      error(fmt::format("system.N = {} must be below 2^31 = {}: the solvers number particles with 32-bit integers",
                        c_.system.N, std::int64_t{1} << 31),
            {"system.N"});
  }

  // The event-driven engines need boxes of a few diameters (md/edmd/box_limits.hpp), and the cell
  // scheme a grid of at most 2^31 - 1 cells (md/edmd/cells.hpp: the same grid is built here).
  void box_fits_engine() {
    const auto& s = c_.system;
    if (s.solver != Solver::edmd || !clean({"system.n", "system.box", "system.d", "system.N", "system.sigma"})) return;
    const bool windows = uses_windows(c_);
    const auto edges = s.box_edges();
    for (std::size_t i = 0; i < edges.size(); ++i) {
      if (windows ? box_edge_fits_windows(edges[i], s.sigma) : box_edge_fits_cells(edges[i], s.sigma)) continue;
      const std::string need = windows ? "longer than 2.5 system.sigma (the windowed scheme, which engine.scheme "
                                         "selects here)"
                                       : "at least 3 system.sigma (3 cells of at least one diameter per axis)";
      const std::string edge = s.box ? fmt::format("system.box[{}] = {}", i, format_real(edges[i]))
                                     : fmt::format("the box edge (N/n)^(1/d) = {} from system.N = {} and system.n = {}",
                                                   format_real(edges[i]), s.N, format_real(*s.n));
      error(fmt::format("{} must be {} = {} for the event-driven engine: raise system.N or lower system.n, or use "
                        "system.solver = \"dsmc\"",
                        edge, need, format_real((windows ? 2.5 : 3.0) * s.sigma)),
            {"system.n", "system.box"});
      return;
    }
    if (windows) return;
    try {
      const double density =
          static_cast<double>(s.N) / std::accumulate(edges.begin(), edges.end(), 1.0, std::multiplies<>());
      if (s.d == 3) {
        Box<3> box;
        std::copy(edges.begin(), edges.end(), box.edge.begin());
        (void)CellGrid<3>::make(box, s.sigma, default_cell_edge<3>(density, s.sigma));
      } else if (s.d == 2) {
        Box<2> box;
        std::copy(edges.begin(), edges.end(), box.edge.begin());
        (void)CellGrid<2>::make(box, s.sigma, default_cell_edge<2>(density, s.sigma));
      }
    } catch (const std::invalid_argument& e) {
      error(fmt::format("system.N = {} in this box: {} for the event-driven engine's cell scheme: use engine.scheme = "
                        "\"windows\", or fewer particles",
                        s.N, e.what()),
            {"system.N", "engine.scheme"});
    }
  }

  // Lattice placement needs its nearest sites at least one diameter apart (md/init/placement.hpp).
  void lattice_fits_box() {
    const auto& s = c_.system;
    if (s.solver != Solver::edmd || c_.initial.placement != Placement::lattice ||
        !clean({"system.n", "system.box", "system.d", "system.N", "system.sigma", "initial.placement"}))
      return;
    const auto edges = s.box_edges();
    const double nearest = lattice_nearest_distance(static_cast<int>(s.d), static_cast<std::size_t>(s.N), edges);
    if (lattice_fits(nearest, s.sigma)) return;
    // The numbers of particles that fill the lattice exactly, around N.
    const double basis = s.d == 3 ? 4.0 : 1.0;
    const auto m = static_cast<std::int64_t>(
        std::floor(std::pow(static_cast<double>(s.N) / basis, 1.0 / static_cast<double>(s.d))));
    auto filled = [&](std::int64_t k) { return static_cast<std::int64_t>(basis) * (s.d == 3 ? k * k * k : k * k); };
    const double phi = packing_fraction_in_box(static_cast<int>(s.d), static_cast<double>(s.N), s.sigma, edges);
    const double best = s.d == 3 ? std::numbers::pi / std::sqrt(18.0) : std::numbers::pi / 4.0;
    error(
        fmt::format("initial.placement = \"lattice\": the {} lattice that holds system.N = {} particles in this "
                    "box has its nearest sites {} apart, less than system.sigma = {}, at packing fraction {}: the "
                    "particles do not fit. It "
                    "fills a cubic box best with N = {} particles (e.g. {} or {}), up to packing fraction {}: lower "
                    "system.n, or choose such an N",
                    s.d == 3 ? "fcc" : "square", s.N, format_real(nearest), format_real(s.sigma), format_real(phi),
                    s.d == 3 ? "4 m^3" : "m^2", filled(std::max<std::int64_t>(m, 1)), filled(m + 1), format_real(best)),
        {"initial.placement"});
  }

  // The points of a regular grid must stay distinct in floating point: the recorders need them
  // strictly increasing.
  void grid_points_distinct() {
    const auto& s = c_.sampling;
    const std::pair<const GridConfig*, std::string> grids[] = {
        {&s.tau, "sampling.tau"}, {&s.t, "sampling.t"}, {&s.lag, "sampling.lag"}};
    for (const auto& [g, prefix] : grids) {
      // Only grids that are used and passed their own checks (grid() above).
      if (!regular(*g) || !g->stop || !(*g->stop > g->start) || (g->spacing == GridSpacing::log && !(g->start > 0.0)) ||
          (g == &s.lag && (s.tau_w.empty() || s.two_time.empty())) ||
          !clean({prefix + ".start", prefix + ".stop", prefix + ".points", prefix + ".spacing"}))
        continue;
      const std::string grid_text = fmt::format("{}: the {} grid of {}.points = {} from {} to {}", prefix,
                                                g->spacing == GridSpacing::log ? "log" : "linear", prefix, g->points,
                                                format_real(g->start), format_real(*g->stop));
      // Neighbours further apart than a few doubles stay distinct: nothing to expand (a grid of
      // 10^12 points is the memory check's). Closer ones are found by expanding the grid as the run
      // does, when that is cheap.
      const double n = static_cast<double>(std::max<std::int64_t>(g->points - 1, 1));
      const double eps = std::numeric_limits<double>::epsilon();
      const double gap = g->spacing == GridSpacing::log
                             ? std::expm1(std::log(*g->stop / g->start) / n)
                             : (*g->stop - g->start) / n / std::max(std::abs(g->start), std::abs(*g->stop));
      if (gap > 8.0 * eps) continue;
      if (g->points > 1'000'000) {
        error(fmt::format("{} has neighbouring points a relative {:.2g} apart, too close for floating point to keep "
                          "them distinct (the run needs them strictly increasing): use fewer points or a wider range",
                          grid_text, gap),
              {prefix + ".points"});
        continue;
      }
      const auto points = g->expand();
      for (std::size_t k = 1; k < points.size(); ++k) {
        if (points[k] > points[k - 1]) continue;
        error(fmt::format("{} has points {} and {} both equal to {} in floating point (the run needs them strictly "
                          "increasing): use fewer points or a wider range",
                          grid_text, k - 1, k, format_real(points[k])),
              {prefix + ".points"});
        break;
      }
    }
  }

  // A run must be able to finish (md/config/work_estimate.hpp).
  void run_finishes() {
    const std::string problem = unfinishable_run_error(c_);
    if (!problem.empty()) error(problem);
  }
};

}  // namespace

std::vector<std::string> check(const RunConfig& config, const std::set<std::string>& given,
                               const std::set<std::string>& bad) {
  return Checks(config, given, bad).run();
}

}  // namespace haff::md::config
