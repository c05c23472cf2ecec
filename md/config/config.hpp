#pragma once
// The one typed configuration of a haff run. It is read from TOML (md/config/load.hpp), checked
// once against the schema (md/config/schema.hpp) and then handed down as these plain structs:
// nothing downstream re-reads the TOML or re-validates a value.
//
// Every key, its type, range, default and meaning is declared once, in md/config/schema.cpp;
// docs/config.md is generated from that table (`haff run --config-reference`).

#include <array>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "md/common/enumerations.hpp"
#include "md/observers/wave_shells.hpp"
#include "md/rules/rule_list.hpp"
#include "md/thermostats/thermostat_list.hpp"

namespace haff::md::config {

// The enumerations shared with the solvers (md/common/enumerations.hpp); their names are below.
using md::Clock;  // the clock of sampling points: tau = 2 (collisions) / N, or time ("t")
using md::DsmcKernel;
using md::NoiseDistribution;
using md::NoiseScaling;
using md::Placement;
using md::VelocityDistribution;
// The collision rule and the thermostat: members of their lists (md/rules/rule_list.hpp,
// md/thermostats/thermostat_list.hpp), named by each member's `name`.
using CollisionRule = md::RuleId;
using ThermostatKind = md::ThermostatId;
enum class GridSpacing { none, linear, log, list };
// The solver: event-driven molecular dynamics, or DSMC of the homogeneous Boltzmann-Enskog
// equation (md/dsmc/).
enum class Solver { edmd, dsmc };
// The event-driven engine's scheme: cells and crossing events (md/edmd/engine.hpp), crossing-free
// windows (md/edmd/windows/engine.hpp), or the faster of the two for the packing fraction
// (md/config/engine_scheme.hpp).
enum class EngineScheme { automatic, cells, windows };
// The box's boundaries: periodic in every direction, or Lees-Edwards (uniform shear flow along x
// with the gradient along y, u_x = a (y - L_y/2), a = system.shear_rate).
enum class Boundary { periodic, lees_edwards };

struct SystemConfig {
  int d = 3;
  std::int64_t N = 0;
  // Exactly one of n (number density, cubic box) and box (edge lengths) is set after loading.
  std::optional<double> n;
  std::optional<std::vector<double>> box;
  double sigma = 1.0;
  double mass = 1.0;
  std::int64_t seed = 1;
  Solver solver = Solver::edmd;
  Boundary boundary = Boundary::periodic;
  // The shear rate a of Lees-Edwards boundaries; set exactly when boundary == lees_edwards.
  std::optional<double> shear_rate;
  // Rough spheres: moment of inertia I = inertia_q m sigma^2 / 4; set exactly when the rule is rough.
  std::optional<double> inertia_q;
  // A mixture ([[system.species]], one table per species), held by column: every column set has one
  // entry per species, in the order of the tables; exactly one of fraction and N is set
  // (md/config/species.hpp reads them). Unset: one species of `mass` and `sigma`.
  std::optional<std::vector<std::string>> species_name;
  std::optional<std::vector<double>> species_mass;
  std::optional<std::vector<double>> species_sigma;
  std::optional<std::vector<double>> species_fraction;
  std::optional<std::vector<double>> species_N;

  // Box edge lengths: `box` when given, else the cube of volume N / n.
  [[nodiscard]] std::vector<double> box_edges() const;
  [[nodiscard]] double volume() const;
  [[nodiscard]] double number_density() const;
  // Fraction of the volume covered by the particles: N v_d(sigma) / V, or with species the sum over
  // the species of N_i v_d(sigma_i) / V.
  [[nodiscard]] double packing_fraction() const;
  [[nodiscard]] bool has_species() const { return species_name.has_value(); }

  bool operator==(const SystemConfig&) const = default;
};

struct InitialConfig {
  double T0 = 1.0;
  VelocityDistribution velocity = VelocityDistribution::gaussian;
  Placement placement = Placement::random;
  bool operator==(const InitialConfig&) const = default;
};

struct EquilibrationConfig {
  double tau = 100.0;
  bool operator==(const EquilibrationConfig&) const = default;
};

struct ProductionConfig {
  CollisionRule rule = CollisionRule::named("constant");
  double r = 1.0;
  // A mixture's restitution of every pair of species, row-major S x S (`production.r` written as a
  // matrix); when set it gives every pair's restitution and `r` is not read.
  std::optional<std::vector<double>> r_matrix;
  std::optional<double> t_c;   // TC model duration; required when rule == tc, optional with viscoelastic
  std::optional<double> beta;  // tangential restitution of rough spheres; set exactly when rule == rough
  // Material constant b of the viscoelastic rule (md/rules/viscoelastic.hpp); set exactly when
  // rule == viscoelastic (r is then unused and stays 1).
  std::optional<double> viscoelastic_b;
  // The run stops at whichever of these comes first; at least one is set.
  std::optional<double> tau_max;
  std::optional<double> t_max;
  std::optional<std::int64_t> collisions_max;
  bool operator==(const ProductionConfig&) const = default;
};

struct ThermostatConfig {
  ThermostatKind kind = ThermostatKind::named("none");
  double A = 1e-3;
  std::optional<double> dt;  // set whenever kind != none
  NoiseDistribution noise = NoiseDistribution::uniform;
  NoiseScaling noise_scaling = NoiseScaling::force;
  bool operator==(const ThermostatConfig&) const = default;
};

// A set of sampling points in one clock.
struct GridConfig {
  GridSpacing spacing = GridSpacing::none;
  double start = 0.0;
  std::optional<double> stop;  // resolved from the production end when not given
  std::int64_t points = 2;
  std::vector<double> values;  // spacing == list
  bool include_zero = false;   // prepend 0 to a linear or log grid starting above 0

  // The points, ascending: empty for `none`; `points` values from start to stop (both included,
  // equal steps for linear, equal ratios for log) with 0 in front when include_zero; `values`.
  [[nodiscard]] std::vector<double> expand() const;
  bool operator==(const GridConfig&) const = default;
};

struct HistogramConfig {
  std::vector<double> tau;  // production tau at which histograms are taken; empty: none
  std::int64_t bins = 100;
  double range = 5.0;  // components over [-range, range], speeds over [0, range] (scaled units if scaled)
  bool scaled = true;  // velocities divided by sqrt(T/m) at the moment of the histogram
  std::vector<std::string> kinds{"component", "speed"};
  bool operator==(const HistogramConfig&) const = default;
};

// The velocity-field observables (structure_factor, velocity_correlation, transverse_correlation):
// which wave vectors and which real-space mesh (md/observers/wave_shells.hpp).
using StructureConfig = md::StructureOptions;

// DSMC only (system.solver = "dsmc").
struct DsmcConfig {
  DsmcKernel kernel = DsmcKernel::hard_sphere;
  std::optional<double> chi;                // Enskog factor; absent: the contact value at the density
  std::optional<double> maxwell_frequency;  // Maxwell kernel; absent: the hard-sphere rate at T0
  bool track_positions = false;
  bool operator==(const DsmcConfig&) const = default;
};

// EDMD only (system.solver = "edmd").
struct EngineConfig {
  EngineScheme scheme = EngineScheme::automatic;
  bool operator==(const EngineConfig&) const = default;
};

struct SamplingConfig {
  std::vector<std::string> observables{"time", "temperature", "kinetic_energy", "collision_rate", "velocity_moments"};
  std::vector<std::string> two_time{"velocity_autocorrelation"};
  std::vector<double> tau_w{0.0};  // waiting times of the two-time functions, in `clock`
  Clock clock = Clock::tau;        // clock of tau_w and of the lag grid
  GridConfig tau{GridSpacing::log, 0.1, std::nullopt, 100, {}, true};
  GridConfig t{};
  GridConfig lag{GridSpacing::log, 0.1, std::nullopt, 50, {}, true};
  HistogramConfig histogram{};
  StructureConfig structure{};
  bool operator==(const SamplingConfig&) const = default;
};

struct EnsembleConfig {
  std::int64_t realisations = 1;
  std::int64_t first = 0;    // realisations first, first + 1, ..., first + realisations - 1
  std::int64_t threads = 1;  // 0: one per hardware thread
  bool operator==(const EnsembleConfig&) const = default;
};

struct OutputConfig {
  std::string path = "haff.h5";
  bool per_realisation = true;
  std::vector<double> snapshots;  // production tau of particle snapshots (first realisation)
  std::string author;             // empty: the login name at run time
  bool operator==(const OutputConfig&) const = default;
};

struct CheckpointConfig {
  double interval = 1800.0;         // wall-clock seconds; 0 disables
  std::optional<std::string> path;  // resolved to output.path + ".checkpoint" when not given
  bool operator==(const CheckpointConfig&) const = default;
};

struct RunConfig {
  SystemConfig system;
  InitialConfig initial;
  EquilibrationConfig equilibration;
  ProductionConfig production;
  ThermostatConfig thermostat;
  DsmcConfig dsmc;
  EngineConfig engine;
  SamplingConfig sampling;
  EnsembleConfig ensemble;
  OutputConfig output;
  CheckpointConfig checkpoint;
  bool operator==(const RunConfig&) const = default;
};

// Names of the enumerations as they appear in TOML.
const char* name(VelocityDistribution v);
const char* name(Placement v);
const char* name(NoiseDistribution v);
const char* name(NoiseScaling v);
const char* name(GridSpacing v);
const char* name(Clock v);
const char* name(Solver v);
const char* name(DsmcKernel v);
const char* name(EngineScheme v);
const char* name(Boundary v);

// A list member's name (the collision rule, the thermostat).
template <class List>
const char* name(md::TypeId<List> v) {
  return v.name();
}

// Every value of each enumeration, in declaration order: the names a configuration accepts.
template <class E>
struct EnumNames;
template <>
struct EnumNames<VelocityDistribution> {
  static constexpr std::array values{VelocityDistribution::gaussian, VelocityDistribution::uniform};
};
template <>
struct EnumNames<Placement> {
  static constexpr std::array values{Placement::random, Placement::lattice};
};
template <class List>
struct EnumNames<md::TypeId<List>> {
  static constexpr auto values = md::TypeId<List>::all();
};
template <>
struct EnumNames<NoiseDistribution> {
  static constexpr std::array values{NoiseDistribution::uniform, NoiseDistribution::gaussian};
};
template <>
struct EnumNames<NoiseScaling> {
  static constexpr std::array values{NoiseScaling::force, NoiseScaling::velocity};
};
template <>
struct EnumNames<GridSpacing> {
  static constexpr std::array values{GridSpacing::none, GridSpacing::linear, GridSpacing::log, GridSpacing::list};
};
template <>
struct EnumNames<Clock> {
  static constexpr std::array values{Clock::tau, Clock::time};
};
template <>
struct EnumNames<Solver> {
  static constexpr std::array values{Solver::edmd, Solver::dsmc};
};
template <>
struct EnumNames<DsmcKernel> {
  static constexpr std::array values{DsmcKernel::hard_sphere, DsmcKernel::maxwell};
};
template <>
struct EnumNames<Boundary> {
  static constexpr std::array values{Boundary::periodic, Boundary::lees_edwards};
};
template <>
struct EnumNames<EngineScheme> {
  static constexpr std::array values{EngineScheme::automatic, EngineScheme::cells, EngineScheme::windows};
};

// The names of E's values, in declaration order.
template <class E>
[[nodiscard]] std::vector<std::string> enum_names() {
  std::vector<std::string> out;
  for (E e : EnumNames<E>::values) out.emplace_back(name(e));
  return out;
}

// The value of E named `value`; otherwise std::invalid_argument naming `key` and the accepted names.
template <class E>
[[nodiscard]] E parse_name(std::string_view value, std::string_view key) {
  std::string accepted;
  for (E e : EnumNames<E>::values) {
    if (value == name(e)) return e;
    accepted += (accepted.empty() ? "\"" : ", \"") + std::string(name(e)) + "\"";
  }
  throw std::invalid_argument(std::string(key) + " must be one of " + accepted + ", got \"" + std::string(value) +
                              "\"");
}

}  // namespace haff::md::config
