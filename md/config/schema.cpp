// The table of configuration keys. Defaults live in the structs of md/config/config.hpp (their
// member initialisers); this table says what each key means, what it may be and why it defaults
// to what it does. Keep the `why` honest: it is printed in docs/config.md.
#include "md/config/schema.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <type_traits>

#include <fmt/format.h>

#include "md/observers/registry.hpp"

namespace haff::md::config {

namespace {

// ---- binding of struct fields to Values --------------------------------------------------------

template <class T>
struct IsOptional : std::false_type {};
template <class T>
struct IsOptional<std::optional<T>> : std::true_type {};

// A field named by a string: an enumeration, or a member of a type list (the rule, the thermostat).
template <class T>
struct IsListMember : std::false_type {};
template <class List>
struct IsListMember<md::TypeId<List>> : std::true_type {};
template <class T>
constexpr bool is_named_choice = std::is_enum_v<T> || IsListMember<T>::value;

template <class T>
constexpr Kind kind_of() {
  if constexpr (std::is_same_v<T, bool>)
    return Kind::boolean;
  else if constexpr (std::is_integral_v<T>)
    return Kind::integer;
  else if constexpr (std::is_floating_point_v<T>)
    return Kind::real;
  else if constexpr (std::is_same_v<T, std::string> || is_named_choice<T>)
    return Kind::string;
  else if constexpr (std::is_same_v<T, std::vector<double>>)
    return Kind::real_list;
  else if constexpr (std::is_same_v<T, std::vector<std::string>>)
    return Kind::string_list;
  else
    static_assert(!sizeof(T), "unsupported configuration field type");
}

template <class T>
Value to_value(const T& field) {
  if constexpr (std::is_same_v<T, bool>)
    return field;
  else if constexpr (std::is_integral_v<T>)
    return static_cast<std::int64_t>(field);
  else if constexpr (is_named_choice<T>)
    return std::string(name(field));
  else
    return field;
}

// The Value has been checked against the spec (kind, choices, bounds) before it is stored.
template <class T>
void from_value(const Value& v, T& field) {
  if constexpr (std::is_same_v<T, bool>)
    field = std::get<bool>(v);
  else if constexpr (std::is_integral_v<T>)
    field = static_cast<T>(std::get<std::int64_t>(v));
  else if constexpr (std::is_floating_point_v<T>)
    field = std::get<double>(v);
  else if constexpr (is_named_choice<T>) {
    for (T e : EnumNames<T>::values)
      if (std::get<std::string>(v) == name(e)) field = e;
  } else
    field = std::get<T>(v);
}

// Fluent construction of one KeySpec from a field accessor `[](auto& c) -> auto& {...}`.
class Key {
 public:
  template <class Access>
  Key(std::string path, Access access) {
    using Raw = std::remove_cvref_t<decltype(access(std::declval<RunConfig&>()))>;
    spec_.path = std::move(path);
    spec_.reset = [access](RunConfig& c) {
      static const RunConfig defaults{};
      access(c) = access(defaults);
    };
    if constexpr (IsOptional<Raw>::value) {
      using T = typename Raw::value_type;
      spec_.presence = Presence::optional;
      spec_.kind = kind_of<T>();
      if constexpr (is_named_choice<T>) spec_.choices = enum_names<T>();
      spec_.set = [access](RunConfig& c, const Value& v) {
        T x{};
        from_value(v, x);
        access(c) = x;
      };
      spec_.get = [access](const RunConfig& c) -> std::optional<Value> {
        const auto& f = access(c);
        if (!f) return std::nullopt;
        return to_value(*f);
      };
    } else {
      spec_.kind = kind_of<Raw>();
      if constexpr (is_named_choice<Raw>) spec_.choices = enum_names<Raw>();
      spec_.set = [access](RunConfig& c, const Value& v) { from_value(v, access(c)); };
      spec_.get = [access](const RunConfig& c) -> std::optional<Value> { return to_value(access(c)); };
    }
  }
  Key& doc(std::string s) {
    spec_.doc = std::move(s);
    return *this;
  }
  Key& why(std::string s) {
    spec_.why = std::move(s);
    return *this;
  }
  Key& required() {
    spec_.presence = Presence::required;
    return *this;
  }
  Key& when_absent(std::string s) {
    spec_.default_doc = std::move(s);
    return *this;
  }
  Key& at_least(double v) {
    spec_.min = v;
    return *this;
  }
  Key& above(double v) {
    spec_.min = v;
    spec_.min_open = true;
    return *this;
  }
  Key& at_most(double v) {
    spec_.max = v;
    return *this;
  }
  Key& below(double v) {
    spec_.max = v;
    spec_.max_open = true;
    return *this;
  }
  Key& choices(std::vector<std::string> c) {
    spec_.choices = std::move(c);
    return *this;
  }
  Key& increasing() {
    spec_.increasing = true;
    return *this;
  }
  Key& unique() {
    spec_.unique = true;
    return *this;
  }
  Key& used_when(Condition c) {
    spec_.used_when = std::move(c);
    return *this;
  }
  Key& required_when(Condition c) {
    spec_.required_when = std::move(c);
    return *this;
  }
  Key& required_unless(Condition c) {
    spec_.required_unless = std::move(c);
    return *this;
  }
  Key& refused_when_unused() {
    spec_.refused_when_unused = true;
    return *this;
  }
  Key& refused_when(Condition c, std::string reason) {
    spec_.refused_when = Refusal{std::move(c), std::move(reason)};
    return *this;
  }
  operator KeySpec() const { return spec_; }  // NOLINT(google-explicit-constructor)

 private:
  KeySpec spec_;
};

template <class Outer, class Inner>
auto compose(Outer outer, Inner inner) {
  return [ outer, inner ](auto& c) -> auto& {
    return inner(outer(c));
  };
}

#define HAFF_FIELD(member) \
  [](auto& c) -> auto& {   \
    return c.member;       \
  }

Condition two_time_on() {
  return {[](const RunConfig& c) { return !c.sampling.tau_w.empty(); }, "`sampling.tau_w` is not empty",
          "sampling.tau_w"};
}
Condition dsmc_solver() {
  return {[](const RunConfig& c) { return c.system.solver == Solver::dsmc; }, "`system.solver` = \"dsmc\"",
          "system.solver"};
}
Condition edmd_solver() {
  return {[](const RunConfig& c) { return c.system.solver == Solver::edmd; }, "`system.solver` = \"edmd\"",
          "system.solver"};
}
Condition no_species() {
  return {[](const RunConfig& c) { return !c.system.has_species(); }, "`system.species` is not given",
          "system.species.name"};
}
Condition with_species() {
  return {[](const RunConfig& c) { return c.system.has_species(); }, "`system.species` is given",
          "system.species.name"};
}
Condition dsmc_kernel(DsmcKernel k, const char* text) {
  return {[k](const RunConfig& c) { return c.system.solver == Solver::dsmc && c.dsmc.kernel == k; }, text, ""};
}
// "a", "a or b", "a, b or c".
std::string alternatives(const std::vector<std::string>& items) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i)
    out += (i == 0 ? "" : i + 1 == items.size() ? " or " : ", ") + items[i];
  return out;
}

// The keys an observable reads only when one that needs them is sampled (md/observers/registry.hpp,
// ObservableNeeds): named in sampling.observables, or in sampling.two_time with waiting times.
Condition sampled_observable_needs(bool ObservableNeeds::*need) {
  std::vector<std::string> one_time, two_time;
  for (const auto& e : observable_registry())
    if (e.needs.*need) {
      if (e.kind == ObservableKind::histogram)
        throw std::logic_error(fmt::format("observable {}: a histogram's needs are not derived", e.name));
      (e.kind == ObservableKind::one_time ? one_time : two_time).push_back(e.name);
    }
  auto names = [](const std::vector<std::string>& v) {
    std::vector<std::string> quoted;
    for (const auto& n : v) quoted.push_back("`" + n + "`");
    return alternatives(quoted);
  };
  std::string text;
  if (!one_time.empty()) text = "`sampling.observables` names " + names(one_time);
  if (!two_time.empty())
    text += (text.empty() ? "" : ", or ") + std::string("`sampling.two_time` names ") + names(two_time);
  return {[one_time, two_time](const RunConfig& c) {
            auto named = [](const std::vector<std::string>& listed, const std::vector<std::string>& wanted) {
              return std::find_first_of(listed.begin(), listed.end(), wanted.begin(), wanted.end()) != listed.end();
            };
            return named(c.sampling.observables, one_time) ||
                   (!c.sampling.tau_w.empty() && named(c.sampling.two_time, two_time));
          },
          text, ""};
}
Condition structure_on() {
  return sampled_observable_needs(&ObservableNeeds::structure);
}
Condition histograms_on() {
  return {[](const RunConfig& c) { return !c.sampling.histogram.tau.empty(); }, "`sampling.histogram.tau` is not empty",
          "sampling.histogram.tau"};
}

// The six keys of a sampling grid at `prefix`.
template <class Access>
void add_grid(std::vector<KeySpec>& keys, const std::string& prefix, Access grid, const std::string& what,
              const std::string& clock_name, const std::string& stop_default, const std::string& spacing_why,
              const std::string& shape_why, Condition extra) {
  const std::string also = extra.text.empty() ? std::string() : " and " + extra.text;
  const Condition regular{[grid, extra](const RunConfig& c) {
                            const auto s = grid(c).spacing;
                            return extra.holds(c) && (s == GridSpacing::linear || s == GridSpacing::log);
                          },
                          "`" + prefix + ".spacing` is \"linear\" or \"log\"" + also, ""};
  const Condition listed{
      [grid, extra](const RunConfig& c) { return extra.holds(c) && grid(c).spacing == GridSpacing::list; },
      "`" + prefix + ".spacing` = \"list\"" + also, ""};
  Key spacing(prefix + ".spacing", compose(grid, HAFF_FIELD(spacing)));
  spacing
      .doc("How the " + what +
           " are spaced: \"none\" (no samples), \"linear\" (equal steps from start to stop), "
           "\"log\" (equal ratios from start to stop), \"list\" (the explicit `values`).")
      .why(spacing_why);
  if (!extra.text.empty()) spacing.used_when(extra);
  keys.push_back(std::move(spacing));
  keys.push_back(
      Key(prefix + ".start", compose(grid, HAFF_FIELD(start)))
          .doc("First point of a linear or log grid, in units of " + clock_name + " (a log grid needs start > 0).")
          .at_least(0.0)
          .why(shape_why)
          .used_when(regular));
  keys.push_back(Key(prefix + ".stop", compose(grid, HAFF_FIELD(stop)))
                     .doc("Last point of a linear or log grid (included), in units of " + clock_name + ".")
                     .above(0.0)
                     .when_absent(stop_default)
                     .used_when(regular));
  keys.push_back(Key(prefix + ".points", compose(grid, HAFF_FIELD(points)))
                     .doc("Number of points of a linear or log grid from start to stop, both included (not "
                          "counting the 0 added by include_zero).")
                     .at_least(2)
                     .why(shape_why)
                     .used_when(regular));
  keys.push_back(Key(prefix + ".values", compose(grid, HAFF_FIELD(values)))
                     .doc("The points of a \"list\" grid, strictly increasing, in units of " + clock_name + ".")
                     .at_least(0.0)
                     .increasing()
                     .why("Empty: a list grid names its points explicitly.")
                     .used_when(listed));
  keys.push_back(Key(prefix + ".include_zero", compose(grid, HAFF_FIELD(include_zero)))
                     .doc("Put an extra point at 0 before a linear or log grid that starts above 0 (a log grid "
                          "cannot start at 0 itself).")
                     .why(shape_why)
                     .used_when(regular));
}

// ---- conditions derived from the keys the rules and thermostats declare -------------------------

// Words for "the member of List chosen by `key` is one of those marked in `in`", the shorter way
// round: `production.rule` = "tc", `production.rule` is not "viscoelastic", `production.rule` is
// "tc" or "viscoelastic".
template <class List>
std::string choice_text(const std::string& key, const std::array<bool, List::size>& in) {
  std::vector<std::string> yes, no;
  for (std::size_t i = 0; i < List::size; ++i) (in[i] ? yes : no).push_back(quote_toml(List::names[i]));
  const std::string subject = "`" + key + "`";
  if (no.size() < yes.size())
    return subject + (no.size() == 1 ? " is not " + no[0] : " is none of " + alternatives(no));
  return subject + (yes.size() == 1 ? " = " + yes[0] : " is " + alternatives(yes));
}

template <class List, class Access>
Condition choice_condition(const std::string& key, const std::array<bool, List::size>& in, Access access) {
  return {[in, access](const RunConfig& c) { return in[access(c).index]; }, choice_text<List>(key, in), key};
}

// For every key a member of List (the rules or the thermostats, chosen by the key `choice`)
// declares in its `keys`: used when the chosen member reads it, required (an optional key) when
// it requires it, or not required (a required key) when it does not.
template <class List, class Access>
void derive_member_conditions(std::vector<KeySpec>& keys, const std::string& choice, Access access, bool numeric_only) {
  std::vector<std::string> declared;
  for_each_type<List>([&]<std::size_t, class T>() {
    for (const ParameterKey& key : T::keys)
      if (std::find(declared.begin(), declared.end(), key.path) == declared.end()) declared.emplace_back(key.path);
  });
  for (const auto& path : declared) {
    const auto spec = std::find_if(keys.begin(), keys.end(), [&](const KeySpec& k) { return k.path == path; });
    if (spec == keys.end())
      throw std::logic_error(fmt::format("a member of {} declares the key {}, which the schema lacks", choice, path));
    if (spec->used_when || spec->required_when || spec->required_unless)
      throw std::logic_error(
          fmt::format("{}: its conditions follow from the members of {} that declare it", path, choice));
    if (numeric_only && spec->kind != Kind::real && spec->kind != Kind::integer && spec->kind != Kind::real_list)
      throw std::logic_error(fmt::format("{}: a rule's parameter must be numeric", path));
    std::array<bool, List::size> reads{}, requires_it{}, does_not_require{};
    for_each_type<List>([&]<std::size_t I, class T>() {
      for (const ParameterKey& key : T::keys)
        if (key.path == path) {
          reads[I] = true;
          requires_it[I] = key.need == Need::required;
        }
      does_not_require[I] = !requires_it[I];
    });
    const auto all = [](const auto& a) { return std::find(a.begin(), a.end(), false) == a.end(); };
    if (!all(reads)) spec->used_when = choice_condition<List>(choice, reads, access);
    if (spec->presence == Presence::optional && !all(does_not_require))
      spec->required_when = choice_condition<List>(choice, requires_it, access);
    if (spec->presence == Presence::required && !all(requires_it))
      spec->required_unless = choice_condition<List>(choice, does_not_require, access);
  }
}

std::vector<KeySpec> build_schema() {
  std::vector<KeySpec> k;
  const Condition always{[](const RunConfig&) { return true; }, "", ""};

  // [system]
  k.push_back(Key("system.d", HAFF_FIELD(system.d))
                  .doc("Spatial dimension: 3 for hard spheres, 2 for hard disks.")
                  .at_least(2)
                  .at_most(3)
                  .why("3: the paper's system is a gas of spheres."));
  k.push_back(Key("system.N", HAFF_FIELD(system.N)).doc("Number of particles.").at_least(2).required());
  k.push_back(Key("system.n", HAFF_FIELD(system.n))
                  .doc("Number density N/V; the box is then a cube (a square in 2D) of edge (N/n)^(1/d). Give "
                       "either `n` or `box`, not both.")
                  .above(0.0)
                  .when_absent("0.02 when `system.box` is not given either")
                  .why("0.02: the paper's density (packing fraction 0.0105 in 3D, mean free path about 11 "
                       "diameters)."));
  k.push_back(Key("system.box", HAFF_FIELD(system.box))
                  .doc("Edge lengths of a periodic rectangular box, d numbers, each larger than 2 sigma. Give "
                       "either `n` or `box`, not both.")
                  .above(0.0)
                  .when_absent("a cube of density `system.n`"));
  k.push_back(Key("system.sigma", HAFF_FIELD(system.sigma))
                  .doc("Particle diameter (the unit of length). A mixture gives each species its own "
                       "(`system.species`) instead.")
                  .above(0.0)
                  .why("1: lengths are measured in diameters.")
                  .used_when(no_species())
                  .refused_when_unused());
  k.push_back(Key("system.mass", HAFF_FIELD(system.mass))
                  .doc("Particle mass (the unit of mass). A mixture gives each species its own "
                       "(`system.species`) instead.")
                  .above(0.0)
                  .why("1: masses are measured in particle masses, so T = <v^2>/d.")
                  .used_when(no_species())
                  .refused_when_unused());
  k.push_back(Key("system.seed", HAFF_FIELD(system.seed))
                  .doc("Seed of the random streams. Realisation k uses the stream keyed on (seed, k), so a given "
                       "seed and realisation index give the same trajectory on any thread count or machine.")
                  .at_least(0.0)
                  .why("1: a fixed seed makes a run reproducible by default; change it for an independent "
                       "ensemble."));

  k.push_back(Key("system.inertia_q", HAFF_FIELD(system.inertia_q))
                  .doc("Rough spheres: moment of inertia I = q m sigma^2 / 4 in units of m sigma^2 / 4 (2/5: solid "
                       "spheres, 1/2: solid disks).")
                  .above(0.0)
                  .at_most(1.0)
                  .when_absent("0.4 (solid spheres) with `production.rule` = \"rough\"")
                  .refused_when_unused());
  k.push_back(Key("system.solver", HAFF_FIELD(system.solver))
                  .doc("The solver: \"edmd\" (event-driven molecular dynamics of the particles in the box) or "
                       "\"dsmc\" (direct simulation Monte Carlo of the homogeneous Boltzmann-Enskog equation for "
                       "the same gas, Bird's method: no positions, molecular chaos exact; docs/dsmc.md). The box "
                       "then only sets the density; placement plays no part.")
                  .why("\"edmd\": the paper's method; DSMC is the reference that separates kinetic theory's "
                       "approximations from the correlations of the real gas."));

  k.push_back(Key("system.boundary", HAFF_FIELD(system.boundary))
                  .doc("Boundaries of the box: \"periodic\" in every direction, or \"lees-edwards\": uniform shear "
                       "flow along x with the gradient along y, u_x = a (y - L_y/2), a = `system.shear_rate` (Lees "
                       "and Edwards, J. Phys. C 5, 1921 (1972)). Shear acts from the start of production (the "
                       "elastic equilibration is unsheared); temperatures and pressure tensors are then those of the "
                       "peculiar velocities V = v - u(y). With `system.solver` = \"dsmc\" it is the sheared "
                       "homogeneous Boltzmann-Enskog equation (docs/dsmc.md); the event-driven engines do not have "
                       "Lees-Edwards boundaries yet. No thermostat: the shear heats the gas.")
                  .why("\"periodic\": the homogeneous gas of the paper."));
  k.push_back(Key("system.shear_rate", HAFF_FIELD(system.shear_rate))
                  .doc("Shear rate a = du_x/dy of Lees-Edwards boundaries (in 1/time): flow along x, gradient along "
                       "y. The steady state has a* = a/nu_0(T) fixed by r (docs/theory.md section 15), so a sets "
                       "the steady temperature.")
                  .above(0.0)
                  .when_absent("required with `system.boundary` = \"lees-edwards\"")
                  .used_when({[](const RunConfig& c) { return c.system.boundary == Boundary::lees_edwards; },
                              "`system.boundary` = \"lees-edwards\"", "system.boundary"})
                  .required_when({[](const RunConfig& c) { return c.system.boundary == Boundary::lees_edwards; },
                                  "`system.boundary` = \"lees-edwards\"", "system.boundary"}));

  // [system.species]: written as an array of tables, one per species, and held by column
  // (md/config/load.cpp reads the tables; md/config/species.hpp the columns).
  const std::string species_form =
      " Written as one `[[system.species]]` table per species (`name`, `mass`, `sigma`, and `fraction` or `N`); "
      "the stored configuration keeps the columns, one entry per species in the order of the tables.";
  k.push_back(Key("system.species.name", HAFF_FIELD(system.species_name))
                  .doc("A mixture: the name of each species (distinct, not empty), which the output file's "
                       "attributes carry. Species 2 is the reference of the theory's ratios (docs/theory.md section "
                       "14)." +
                       species_form)
                  .when_absent("one species of `system.mass` and `system.sigma`"));
  k.push_back(Key("system.species.mass", HAFF_FIELD(system.species_mass))
                  .doc("A mixture: the mass of each species." + species_form)
                  .above(0.0)
                  .when_absent("one species of `system.mass`"));
  k.push_back(Key("system.species.sigma", HAFF_FIELD(system.species_sigma))
                  .doc("A mixture: the diameter of each species; a pair collides at sigma_ij = (sigma_i + sigma_j)/2, "
                       "and the packing fraction counts every species' diameter." +
                       species_form)
                  .above(0.0)
                  .when_absent("one species of `system.sigma`"));
  k.push_back(Key("system.species.fraction", HAFF_FIELD(system.species_fraction))
                  .doc("A mixture: the mole fraction of each species, summing to 1 (within 1e-9); the counts are "
                       "the nearest integers to fraction N with the same sum (largest remainders), each at least 1. "
                       "Give either `fraction` or `N` for every species." +
                       species_form)
                  .above(0.0)
                  .at_most(1.0)
                  .when_absent("the counts `system.species.N`"));
  k.push_back(Key("system.species.N", HAFF_FIELD(system.species_N))
                  .doc("A mixture: the number of particles of each species, whole numbers of at least 1 summing to "
                       "`system.N`. Give either `fraction` or `N` for every species." +
                       species_form)
                  .at_least(1.0)
                  .when_absent("the fractions `system.species.fraction`"));

  // [initial]
  k.push_back(Key("initial.T0", HAFF_FIELD(initial.T0))
                  .doc("Initial temperature T = m <v^2>/d, reached exactly by rescaling the drawn velocities "
                       "(total momentum set to zero first).")
                  .above(0.0)
                  .why("1: the temperature unit; the paper does not state T0, and results scale with it."));
  k.push_back(Key("initial.velocity", HAFF_FIELD(initial.velocity))
                  .doc("Distribution the velocity components are drawn from (i.i.d.) before the rescaling.")
                  .why("\"gaussian\": the Maxwell-Boltzmann state the elastic equilibration leads to anyway."));
  k.push_back(Key("initial.placement", HAFF_FIELD(initial.placement))
                  .doc("Initial positions: \"random\" (uniform, non-overlapping) or \"lattice\" (for densities "
                       "too high for random placement).")
                  .why("\"random\": the paper's protocol."));

  // [equilibration]
  k.push_back(Key("equilibration.tau", HAFF_FIELD(equilibration.tau))
                  .doc("Length of the elastic equilibration (r = 1, no thermostat) in collisions per particle, "
                       "before production starts with tau and t reset to 0. 0 skips it.")
                  .at_least(0.0)
                  .why("100: the paper's protocol; about a hundred collisions per particle erase the initial "
                       "placement and velocity draw."));

  // [production]
  k.push_back(Key("production.rule", HAFF_FIELD(production.rule))
                  .doc("Collision rule: \"constant\" restitution r, \"tc\" (Luding and McNamara, Granular "
                       "Matter 1, 113 (1998): a collision within t_c of either particle's previous collision is "
                       "elastic, which prevents inelastic collapse), \"rough\" (rough spheres with normal "
                       "restitution r and tangential restitution `production.beta`, Huthmann and Zippelius, Phys. "
                       "Rev. E 56, R6275 (1997); spins start at 0, the elastic equilibration is smooth), "
                       "or \"viscoelastic\" (viscoelastic spheres: "
                       "the restitution of each impact follows from its normal speed v_n, r = R(b v_n^(1/5)) with "
                       "b = `production.viscoelastic_b`, R from the viscoelastic Hertz contact; Schwager and "
                       "Poeschel, PRE 57, 650 (1998); docs/theory.md section 13). With `system.solver` = \"dsmc\" "
                       "every rule but \"tc\" (no inelastic collapse without positions); \"rough\" and "
                       "\"viscoelastic\" with `dsmc.kernel` = \"hard-sphere\".")
                  .why("\"constant\": the paper's rule (its Eq. 1)."));
  k.push_back(Key("production.r", HAFF_FIELD(production.r))
                  .doc("Normal restitution coefficient; 1 is elastic. Not given with `production.rule` = "
                       "\"viscoelastic\", whose restitution depends on the impact speed. With `system.species` "
                       "a number (every pair) or a symmetric matrix, one row per species in the order of the "
                       "tables: `r = [[0.9, 0.85], [0.85, 0.8]]` (stored as `production.r_matrix`).")
                  .above(0.0)
                  .at_most(1.0)
                  .required()
                  .refused_when_unused());
  k.push_back(Key("production.r_matrix", HAFF_FIELD(production.r_matrix))
                  .doc("A mixture's restitution of every pair of species, row-major (S x S entries for S species, "
                       "symmetric): what `production.r = [[...], ...]` is stored as. When set it gives every pair's "
                       "restitution and the number `production.r` is not read.")
                  .above(0.0)
                  .at_most(1.0)
                  .when_absent("every pair has the number `production.r`")
                  .used_when(with_species())
                  .refused_when_unused());
  k.push_back(Key("production.t_c", HAFF_FIELD(production.t_c))
                  .doc("TC-model duration: a collision of a particle that collided less than t_c ago is elastic. "
                       "With `production.rule` = \"viscoelastic\" it adds the TC model to the viscoelastic rule.")
                  .above(0.0)
                  .when_absent("required with `production.rule` = \"tc\"; no TC model with \"viscoelastic\"")
                  .refused_when(dsmc_solver(),
                                "the TC model prevents inelastic collapse, which DSMC (no positions) does not have"));
  k.push_back(Key("production.beta", HAFF_FIELD(production.beta))
                  .doc("Tangential restitution of rough spheres: the tangential relative velocity of the contact "
                       "points g_t becomes -beta g_t; -1 is smooth (no spin exchange), +1 perfectly rough.")
                  .at_least(-1.0)
                  .at_most(1.0)
                  .when_absent("required with `production.rule` = \"rough\"")
                  .refused_when_unused());
  k.push_back(Key("production.viscoelastic_b", HAFF_FIELD(production.viscoelastic_b))
                  .doc("Material constant b of viscoelastic spheres, in velocity^(-1/5): an impact at normal "
                       "speed v_n has restitution R(gamma), gamma = b v_n^(1/5), from the viscoelastic Hertz "
                       "contact (r = 1 - 1.1534 gamma + 0.7983 gamma^2 + ... for small gamma). b = A kappa^(2/5) "
                       "with A the dissipative constant and kappa = (3/2)^(3/2) Y sqrt(R_eff)/(m_eff (1 - "
                       "nu^2)); b = 0 is elastic. Refused with any other rule.")
                  .at_least(0.0)
                  .when_absent("required with `production.rule` = \"viscoelastic\"")
                  .refused_when_unused());
  k.push_back(Key("production.tau_max", HAFF_FIELD(production.tau_max))
                  .doc("Stop when tau = 2 (collisions)/N reaches this value.")
                  .above(0.0)
                  .when_absent("no limit in tau (then `t_max` or `collisions_max` must be given)"));
  k.push_back(Key("production.t_max", HAFF_FIELD(production.t_max))
                  .doc("Stop when the production time t reaches this value.")
                  .above(0.0)
                  .when_absent("no limit in t"));
  k.push_back(Key("production.collisions_max", HAFF_FIELD(production.collisions_max))
                  .doc("Stop after this many production collisions. The run ends at whichever of tau_max, t_max "
                       "and collisions_max comes first.")
                  .at_least(1)
                  .when_absent("no limit in collisions"));

  // [thermostat]
  k.push_back(Key("thermostat.kind", HAFF_FIELD(thermostat.kind))
                  .doc("Energy input during production: \"none\" (free cooling), \"white_noise\" (every particle "
                       "kicked at t = k dt, then the centre-of-mass velocity removed; Williams and MacKintosh, "
                       "Phys. Rev. E 54, R9 (1996)) or \"white_noise_poisson\" (each particle kicked at its own "
                       "Poisson times of rate 1/dt, same energy input). The equilibration is never heated.")
                  .why("\"none\": free cooling, the homogeneous cooling state."));
  k.push_back(Key("thermostat.A", HAFF_FIELD(thermostat.A))
                  .doc("Noise strength: a kick is v += sqrt(A dt) xi, each component of xi of variance 1/12.")
                  .above(0.0)
                  .why("0.001: the paper's value."));
  k.push_back(Key("thermostat.dt", HAFF_FIELD(thermostat.dt))
                  .doc("Time between kicks (white_noise) or mean time between a particle's kicks "
                       "(white_noise_poisson). Must be small against the mean free time for the results not to "
                       "depend on it.")
                  .above(0.0)
                  .when_absent("0.1 mean free times at the closed-form steady temperature Ts of the run's d, n, "
                               "sigma, mass, r, A and N (md/thermostats/defaults.hpp); required when r = 1, "
                               "where no steady state exists")
                  .why("the largest dt inside the converged range of the dt study (paper/dt_study.md)."));
  k.push_back(Key("thermostat.noise", HAFF_FIELD(thermostat.noise))
                  .doc("Distribution of the components of xi: \"uniform\" on [-1/2, 1/2] or \"gaussian\" of the "
                       "same variance 1/12.")
                  .why("\"uniform\": the paper's scheme."));
  k.push_back(Key("thermostat.noise_scaling", HAFF_FIELD(thermostat.noise_scaling))
                  .doc("How the white noise acts on a mixture's species: \"force\" (the same random force on every "
                       "particle, so a kick is v_i += sqrt(A dt) xi mbar/m_i with mbar the mean mass; Barrat and "
                       "Trizac, Granular Matter 4, 57 (2002)) or \"velocity\" (the same kick v_i += sqrt(A dt) xi "
                       "for every particle; Pagnani, Marconi and Puglisi, PRE 66, 051304 (2002)); then the "
                       "mass-averaged velocity is removed. The two give different temperature ratios "
                       "(docs/theory.md section 14). One species: the same kicks either way.")
                  .why("\"force\": a physical bath (a vibrating wall, an air flow) exerts forces, not velocity "
                       "changes."));

  // [dsmc]
  k.push_back(Key("dsmc.kernel", HAFF_FIELD(dsmc.kernel))
                  .doc("DSMC collision kernel: \"hard-sphere\" (pair rate chi n pi^((d-1)/2)/Gamma((d+1)/2) "
                       "sigma^(d-1) |g|, the Boltzmann-Enskog equation of the hard spheres) or \"maxwell\" (rate "
                       "independent of the relative velocity, the inelastic Maxwell model of Ben-Naim and "
                       "Krapivsky, Phys. Rev. E 66, 011309 (2002)).")
                  .why("\"hard-sphere\": the particles the engine simulates.")
                  .used_when(dsmc_solver()));
  k.push_back(Key("dsmc.chi", HAFF_FIELD(dsmc.chi))
                  .doc("Enskog factor of the hard-sphere rate, a constant (the pair correlation at contact of a "
                       "homogeneous gas); 1 gives the Boltzmann equation. With `system.species` it is every "
                       "pair's; left out, each pair has its own chi_ij (Boublik-Mansoori-Carnahan-Starling-Leland "
                       "in 3D, Jenkins-Mancini in 2D; theory/closed_form/mixture_statics.hpp).")
                  .above(0.0)
                  .when_absent("the contact value at the packing fraction of `system.n` (Carnahan-Starling in 3D, "
                               "Henderson in 2D), as in the kinetic theory")
                  .used_when(dsmc_kernel(DsmcKernel::hard_sphere,
                                         "`system.solver` = \"dsmc\" and `dsmc.kernel` = "
                                         "\"hard-sphere\"")));
  k.push_back(
      Key("dsmc.maxwell_frequency", HAFF_FIELD(dsmc.maxwell_frequency))
          .doc("Collision frequency per particle of the Maxwell kernel (constant in time): tau advances "
               "at this rate.")
          .above(0.0)
          .when_absent("the hard-sphere Enskog frequency of the gas at `initial.T0`")
          .used_when(dsmc_kernel(DsmcKernel::maxwell, "`system.solver` = \"dsmc\" and `dsmc.kernel` = \"maxwell\"")));
  k.push_back(Key("dsmc.track_positions", HAFF_FIELD(dsmc.track_positions))
                  .doc("Integrate each particle's free flights (x += v dt between its collisions) so that "
                       "displacement observables (mean-square displacement) can be measured; costs one logarithm "
                       "per collision for its time.")
                  .why("false: the homogeneous gas needs no positions.")
                  .used_when(dsmc_solver()));

  // [engine]
  k.push_back(
      Key("engine.scheme", HAFF_FIELD(engine.scheme))
          .doc("How the event-driven engine finds collisions: \"cells\" (a cell list with cell-crossing "
               "events, md/edmd/engine.hpp), \"windows\" (crossing-free time windows with a swept-box grid, "
               "md/edmd/windows/engine.hpp), or \"auto\": windows below packing fraction 0.02 with N >= 50000, cells "
               "otherwise (docs/engine.md, \"Windowed scheme\", has the measurements). Both are exact and give the "
               "same collisions as far as round-off allows; trajectories differ in the last bits.")
          .why("\"auto\": each scheme where it is the faster. Configurations below N = 50000 (every quick-scale "
               "and test run) keep the cell scheme's trajectories to the last bit.")
          .used_when(edmd_solver()));

  // [sampling]
  k.push_back(Key("sampling.observables", HAFF_FIELD(sampling.observables))
                  .doc("One-time observables sampled on the tau grid (and on the t grid when it has points); "
                       "docs/output.md lists what each one measures.")
                  .choices(one_time_observable_names())
                  .unique()
                  .why("The cheap ones the paper's figures and the validation checks use; pressure is opt-in."));
  k.push_back(Key("sampling.two_time", HAFF_FIELD(sampling.two_time))
                  .doc("Two-time functions measured from every waiting time in `tau_w` on the lag grid.")
                  .choices(two_time_observable_names())
                  .unique()
                  .why("The velocity autocorrelation C(tau_w, tau), the paper's subject.")
                  .used_when(two_time_on()));
  k.push_back(Key("sampling.tau_w", HAFF_FIELD(sampling.tau_w))
                  .doc("Waiting times of the two-time functions, strictly increasing, in the clock "
                       "`sampling.clock`. Empty: no two-time functions.")
                  .at_least(0.0)
                  .increasing()
                  .why("[0]: the autocorrelation from the start of production; costs one copy of the "
                       "velocities."));
  k.push_back(Key("sampling.clock", HAFF_FIELD(sampling.clock))
                  .doc("Clock of `tau_w` and of the lag grid: \"tau\" (collisions per particle) or \"t\" (time).")
                  .why("\"tau\": the paper's clock.")
                  .used_when(two_time_on()));
  add_grid(k, "sampling.tau", HAFF_FIELD(sampling.tau), "one-time sampling points", "tau", "`production.tau_max`",
           "\"log\": T(tau) spans decades, and a log grid with include_zero serves both semi-log and log-log plots.",
           "start 0.1, 100 points, include_zero: 25 points per decade from a tenth of a collision per particle to "
           "tau_max = 1000.",
           always);
  add_grid(k, "sampling.t", HAFF_FIELD(sampling.t), "additional one-time sampling points in time", "t",
           "`production.t_max`", "\"none\": the tau grid is the primary one; add a t grid to follow T(t) directly.",
           "start 0, 2 points, no zero: only used once a spacing is chosen.", always);
  add_grid(k, "sampling.lag", HAFF_FIELD(sampling.lag), "lags of the two-time functions", "`sampling.clock`",
           "the production end in `sampling.clock` (`tau_max` or `t_max`) minus the smallest `tau_w`",
           "\"log\": correlations decay exponentially and are plotted against log lag.",
           "start 0.1, 50 points, include_zero: the lag 0 value normalises C.", two_time_on());

  // [sampling.histogram]
  k.push_back(Key("sampling.histogram.tau", HAFF_FIELD(sampling.histogram.tau))
                  .doc("Production tau at which velocity histograms are taken, strictly increasing. Empty: none.")
                  .at_least(0.0)
                  .increasing()
                  .why("Empty: histograms are opt-in."));
  k.push_back(Key("sampling.histogram.bins", HAFF_FIELD(sampling.histogram.bins))
                  .doc("Number of equal bins of each histogram.")
                  .at_least(1)
                  .why("100: resolves the tails of a Maxwellian over +-5 thermal speeds at 0.1 per bin.")
                  .used_when(histograms_on()));
  k.push_back(Key("sampling.histogram.range", HAFF_FIELD(sampling.histogram.range))
                  .doc("Components are binned over [-range, range], speeds over [0, range]; values outside are "
                       "not counted in any bin.")
                  .above(0.0)
                  .why("5: with scaled velocities, a Maxwellian has a fraction 6e-7 of components beyond 5.")
                  .used_when(histograms_on()));
  k.push_back(Key("sampling.histogram.scaled", HAFF_FIELD(sampling.histogram.scaled))
                  .doc("Bin c = v / sqrt(T/m) (T at that moment) instead of v, so histograms at different T "
                       "compare directly.")
                  .why("true: the cooling gas changes T by decades; scaled histograms show the shape.")
                  .used_when(histograms_on()));
  k.push_back(Key("sampling.histogram.kinds", HAFF_FIELD(sampling.histogram.kinds))
                  .doc("Which histograms: \"component\" (all d components pooled) and/or \"speed\" (|v|).")
                  .choices({"component", "speed"})
                  .unique()
                  .why("Both: they are cheap (one pass over the velocities).")
                  .used_when(histograms_on()));

  // [sampling.structure]
  k.push_back(Key("sampling.structure.exact_k", HAFF_FIELD(sampling.structure.exact_k))
                  .doc("Every reciprocal-lattice wave vector k = 2 pi (n_1/L_1, ..., n_d/L_d) with |k| up to this "
                       "value, in units of 2 pi / L (L the longest edge), enters the density and velocity structure "
                       "factors; each distinct |k| is one shell.")
                  .at_least(1.0)
                  .why("3: the 14 smallest shells of a cube (61 vectors in 3D), where hydrodynamics applies.")
                  .used_when(structure_on()));
  k.push_back(Key("sampling.structure.k_max", HAFF_FIELD(sampling.structure.k_max))
                  .doc("Largest |k| of the sparse shells, in units of 2 pi / sigma. Each sparse shell holds the "
                       "lattice vectors along the axes and the face and body diagonals (4 in 2D, 13 in 3D) nearest "
                       "to its |k|.")
                  .above(0.0)
                  .why("2: beyond the first peak of S(k) at about 2 pi / sigma, where S tends to 1.")
                  .used_when(structure_on()));
  k.push_back(Key("sampling.structure.sparse_shells", HAFF_FIELD(sampling.structure.sparse_shells))
                  .doc("Number of sparse shells, log-spaced from `exact_k` to `k_max`; 0: none.")
                  .at_least(0)
                  .why("6: the large-k approach to 1 at a cost below the exact shells' (docs/output.md).")
                  .used_when(structure_on()));
  k.push_back(Key("sampling.structure.mesh", HAFF_FIELD(sampling.structure.mesh))
                  .doc("Mesh points per box edge of the real-space pair pass of `velocity_correlation`; pairs are "
                       "binned by the separation of their mesh cells, in bins one mesh spacing wide out to L/2.")
                  .at_least(4)
                  .why("64: 2.6e5 cells in 3D, a few FFTs of 10 ms; a spacing of L/64.")
                  .used_when(structure_on()));
  k.push_back(Key("sampling.structure.two_time_shells", HAFF_FIELD(sampling.structure.two_time_shells))
                  .doc("Number of smallest-|k| shells whose transverse current `transverse_correlation` follows.")
                  .at_least(1)
                  .why("3: the hydrodynamic shells.")
                  .used_when(structure_on()));
  k.push_back(Key("sampling.structure.tau", HAFF_FIELD(sampling.structure.tau))
                  .doc("Production tau at which `structure_factor` and `velocity_correlation` are sampled, "
                       "strictly increasing, instead of the tau grid `sampling.tau` (their series then carry these "
                       "points as their tau); `transverse_correlation` keeps the waiting times and lags.")
                  .at_least(0.0)
                  .increasing()
                  .why("Empty: the tau grid. A sample of the velocity field costs tens to hundreds of times one of "
                       "the temperature (docs/output.md), so a long run with a fine tau grid may want fewer.")
                  .used_when(structure_on()));

  // [ensemble]
  k.push_back(Key("ensemble.realisations", HAFF_FIELD(ensemble.realisations))
                  .doc("Number of independent realisations.")
                  .at_least(1)
                  .why("1: a single run; set it for ensemble averages."));
  k.push_back(Key("ensemble.first", HAFF_FIELD(ensemble.first))
                  .doc("Index of the first realisation; a job array gives each job its own range "
                       "(`haff run --realisations a:b`) and `haff merge` combines them.")
                  .at_least(0)
                  .why("0."));
  k.push_back(Key("ensemble.threads", HAFF_FIELD(ensemble.threads))
                  .doc("Threads running realisations in parallel; 0 uses one per hardware thread. Results do not "
                       "depend on it.")
                  .at_least(0)
                  .why("1: polite on a shared machine; results are identical for any value."));

  // [output]
  k.push_back(Key("output.path", HAFF_FIELD(output.path))
                  .doc("HDF5 (H5MD) output file. Written under a temporary name in the same directory and renamed "
                       "when complete; an existing file is never replaced unless `--force` is given.")
                  .why("\"haff.h5\" in the working directory."));
  k.push_back(Key("output.per_realisation", HAFF_FIELD(output.per_realisation))
                  .doc("Also store every realisation's values next to the ensemble mean and error.")
                  .why("true: `haff merge` needs them to combine files exactly, and they are small next to "
                       "snapshots."));
  k.push_back(Key("output.snapshots", HAFF_FIELD(output.snapshots))
                  .doc("Production tau at which positions and velocities of the first realisation are stored "
                       "(particles/all), strictly increasing.")
                  .at_least(0.0)
                  .increasing()
                  .why("Empty: a snapshot costs N d 16 bytes before compression (about 14 of them once compressed, "
                       "docs/output.md)."));
  k.push_back(Key("output.author", HAFF_FIELD(output.author))
                  .doc("Author name stored in /h5md/author.")
                  .why("Empty: the login name ($USER) is used."));

  // [checkpoint]
  k.push_back(Key("checkpoint.interval", HAFF_FIELD(checkpoint.interval))
                  .doc("Wall-clock seconds between checkpoints (also written on SIGINT/SIGTERM); 0 disables "
                       "periodic checkpoints.")
                  .at_least(0.0)
                  .why("1800: at most half an hour of work is lost; writing the state takes well under a "
                       "second."));
  k.push_back(Key("checkpoint.path", HAFF_FIELD(checkpoint.path))
                  .doc("Checkpoint file, replaced atomically at each checkpoint and removed once the output is "
                       "written; `haff run --resume` continues from it. Each MPI rank k of K writes its own, with "
                       "\".rank<k>-of-<K>\" appended.")
                  .when_absent("`output.path` with \".checkpoint\" appended"));

  derive_member_conditions<Rules<3>>(
      k, "production.rule", [](const RunConfig& c) { return c.production.rule; }, true);
  derive_member_conditions<Thermostats<3>>(
      k, "thermostat.kind", [](const RunConfig& c) { return c.thermostat.kind; }, false);
  return k;
}

#undef HAFF_FIELD

}  // namespace

// The observable names come from the registry of observers (md/observers/registry.cpp), so an
// observable added there is accepted, checked and documented here without touching this file.
const std::vector<std::string>& one_time_observable_names() {
  static const std::vector<std::string> names = observable_names(ObservableKind::one_time);
  return names;
}

const std::vector<std::string>& two_time_observable_names() {
  static const std::vector<std::string> names = observable_names(ObservableKind::two_time);
  return names;
}

std::optional<std::vector<double>> numbers_of(const RunConfig& config, std::string_view path) {
  const KeySpec* spec = find_key(path);
  if (!spec) throw std::logic_error(fmt::format("no configuration key {}", path));
  const auto value = spec->get(config);
  if (!value) return std::nullopt;
  if (const auto* x = std::get_if<double>(&*value)) return std::vector<double>{*x};
  if (const auto* n = std::get_if<std::int64_t>(&*value)) return std::vector<double>{static_cast<double>(*n)};
  if (const auto* v = std::get_if<std::vector<double>>(&*value)) return *v;
  throw std::logic_error(fmt::format("{} is not a numeric key", path));
}

const std::vector<KeySpec>& schema() {
  static const std::vector<KeySpec> keys = build_schema();
  return keys;
}

const KeySpec* find_key(std::string_view path) {
  for (const auto& k : schema())
    if (k.path == path) return &k;
  return nullptr;
}

const std::vector<std::string>& sections() {
  static const std::vector<std::string> out = [] {
    std::vector<std::string> s;
    for (const auto& k : schema())
      if (std::find(s.begin(), s.end(), k.section()) == s.end()) s.push_back(k.section());
    return s;
  }();
  return out;
}

std::string section_doc(std::string_view section) {
  if (section == "system") return "The particles and the periodic box.";
  if (section == "system.species")
    return "A mixture: one `[[system.species]]` table per species (docs/dsmc.md, \"Mixtures\"). DSMC only for now.";
  if (section == "initial") return "The initial state, before equilibration.";
  if (section == "equilibration") return "The elastic phase that prepares the state production starts from.";
  if (section == "production") return "The measured phase: collision rule and when to stop.";
  if (section == "thermostat") return "Energy input during production.";
  if (section == "dsmc") return "The DSMC solver (`system.solver` = \"dsmc\", docs/dsmc.md).";
  if (section == "engine") return "The event-driven engine (`system.solver` = \"edmd\", docs/engine.md).";
  if (section == "sampling") return "What is measured, and when.";
  if (section == "sampling.tau") return "The one-time sampling grid in tau (collisions per particle).";
  if (section == "sampling.t") return "An optional one-time sampling grid in time t.";
  if (section == "sampling.lag") return "The lags of the two-time functions, after each waiting time.";
  if (section == "sampling.histogram") return "Velocity histograms.";
  if (section == "sampling.structure") return "Wave vectors and mesh of the velocity-field observables.";
  if (section == "ensemble") return "Independent realisations and how they are run.";
  if (section == "output") return "The HDF5 result file.";
  if (section == "checkpoint") return "Periodic saving of the full state, for `haff run --resume`.";
  return "";
}

std::string KeySpec::section() const {
  const auto dot = path.rfind('.');
  return dot == std::string::npos ? std::string() : path.substr(0, dot);
}

std::string KeySpec::leaf() const {
  const auto dot = path.rfind('.');
  return dot == std::string::npos ? path : path.substr(dot + 1);
}

std::string KeySpec::type_text() const {
  switch (kind) {
    case Kind::boolean:
      return "boolean";
    case Kind::integer:
      return "integer";
    case Kind::real:
      return "float";
    case Kind::string:
      return "string";
    case Kind::real_list:
      return "array of floats";
    case Kind::string_list:
      return "array of strings";
  }
  return "?";
}

std::string KeySpec::interval_text() const {
  const bool integral = kind == Kind::integer;
  auto num = [integral](double v) {
    return integral ? fmt::format("{}", static_cast<long long>(v)) : fmt::format("{}", v);
  };
  std::string out = (min && !min_open) ? "[" : "(";
  out += min ? num(*min) : "-∞";
  out += ", ";
  out += max ? num(*max) : "∞";
  out += (max && !max_open) ? "]" : ")";
  return out;
}

bool KeySpec::admits(double x) const {
  if (min && (min_open ? !(x > *min) : !(x >= *min))) return false;
  if (max && (max_open ? !(x < *max) : !(x <= *max))) return false;
  return true;
}

std::string KeySpec::allowed_text() const {
  std::string out;
  if (!choices.empty()) {
    out = kind == Kind::string_list ? "each one of " : "one of ";
    for (std::size_t i = 0; i < choices.size(); ++i) out += (i ? ", " : "") + quote_toml(choices[i]);
    return out;
  }
  if (!has_bounds()) return increasing ? "strictly increasing" : "";
  if (kind == Kind::real_list) return "each in " + interval_text() + (increasing ? ", strictly increasing" : "");
  return interval_text();
}

std::string format_real(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::string s = fmt::format("{}", v);  // shortest representation that reads back to the same double
  if (s.find_first_of(".eE") == std::string::npos) s += ".0";
  return s;
}

std::string quote_toml(std::string_view s) {
  std::string out = "\"";
  for (unsigned char ch : s) {
    switch (ch) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\b':
        out += "\\b";
        break;
      case '\f':
        out += "\\f";
        break;
      default:
        if (ch < 0x20 || ch == 0x7f)
          out += fmt::format("\\u{:04X}", static_cast<unsigned>(ch));
        else
          out += static_cast<char>(ch);
    }
  }
  return out + "\"";
}

std::string format_value(const Value& value) {
  return std::visit(
      [](const auto& v) -> std::string {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, bool>)
          return v ? "true" : "false";
        else if constexpr (std::is_same_v<T, std::int64_t>)
          return fmt::format("{}", v);
        else if constexpr (std::is_same_v<T, double>)
          return format_real(v);
        else if constexpr (std::is_same_v<T, std::string>)
          return quote_toml(v);
        else {
          std::string out = "[";
          for (std::size_t i = 0; i < v.size(); ++i) {
            if (i) out += ", ";
            if constexpr (std::is_same_v<T, std::vector<double>>)
              out += format_real(v[i]);
            else
              out += quote_toml(v[i]);
          }
          return out + "]";
        }
      },
      value);
}

}  // namespace haff::md::config
