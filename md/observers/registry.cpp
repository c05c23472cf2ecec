#include "md/observers/registry.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

#include "md/common/box.hpp"
#include "md/observers/angular_velocity_autocorrelation.hpp"
#include "md/observers/clock_readings.hpp"
#include "md/observers/collision_rate.hpp"
#include "md/observers/granular_temperature.hpp"
#include "md/observers/kinetic_energy.hpp"
#include "md/observers/mean_square_displacement.hpp"
#include "md/observers/pressure.hpp"
#include "md/observers/pressure_tensor.hpp"
#include "md/observers/rotational_temperature.hpp"
#include "md/observers/shear_state.hpp"
#include "md/observers/sonine_coefficients.hpp"
#include "md/observers/species_temperature.hpp"
#include "md/observers/spin_moments.hpp"
#include "md/observers/structure_factor.hpp"
#include "md/observers/transverse_correlation.hpp"
#include "md/observers/velocity_autocorrelation.hpp"
#include "md/observers/velocity_correlation.hpp"
#include "md/observers/velocity_histogram.hpp"
#include "md/observers/velocity_moments.hpp"
#include "md/observers/wave_shells.hpp"

namespace haff::md {

namespace {

// Units, in the run's units of length (that of system.sigma), mass (system.mass) and time.
constexpr const char* energy = "mass length^2 / time^2";

// An observable sampled on the one-time grids, recorded by R<D>(clock, points).
template <template <int> class R>
ObservableEntry one_time(std::string name, std::string description, std::string units,
                         std::vector<std::size_t> shape = {}, std::string components = "") {
  ObservableEntry e;
  e.name = name;
  e.kind = ObservableKind::one_time;
  e.summary = description;
  e.series = [=](const RecorderOptions&) {
    return std::vector<SeriesSpec>{SeriesSpec{name, shape, description, units, components, {}}};
  };
  e.factory = in_both_dimensions([](auto d, const RecorderSetup& s) {
    constexpr int D = decltype(d)::value;
    return std::make_unique<R<D>>(s.clock, s.points);
  });
  return e;
}

// A two-time function, recorded by R<D>(clock, waiting, lags), writing `series` (all [W][L]).
template <template <int> class R>
ObservableEntry two_time(std::string name, std::string summary, std::vector<SeriesSpec> series) {
  ObservableEntry e;
  e.name = std::move(name);
  e.kind = ObservableKind::two_time;
  e.summary = std::move(summary);
  e.series = [series](const RecorderOptions&) { return series; };
  e.factory = in_both_dimensions([](auto d, const RecorderSetup& s) {
    constexpr int D = decltype(d)::value;
    return std::make_unique<R<D>>(s.clock, s.waiting, s.lags);
  });
  return e;
}

// A one-time observable with values per species (a mixture's), recorded by R<D>(clock, points, S);
// each sample is [species] (per_species == 1: the components are the species' names) or
// [species][per_species] (the components are `each`, and the description names the species in
// order).
template <template <int> class R>
ObservableEntry per_species(std::string name, std::string description, std::string units, std::size_t per_species,
                            std::string each) {
  ObservableEntry e;
  e.name = name;
  e.kind = ObservableKind::one_time;
  e.summary = description;
  e.series = [=](const RecorderOptions& o) {
    std::vector<std::size_t> shape{o.species.size()};
    if (per_species > 1) shape.push_back(per_species);
    std::string names;
    for (std::size_t k = 0; k < o.species.size(); ++k)
      names += (k ? ", " : "") + (o.species[k].empty() ? std::string("the one species") : o.species[k]);
    if (per_species == 1) return std::vector<SeriesSpec>{SeriesSpec{name, shape, description, units, names, {}}};
    return std::vector<SeriesSpec>{
        SeriesSpec{name, shape, description + "; species in the order " + names, units, each, {}}};
  };
  e.factory = in_both_dimensions([](auto d, const RecorderSetup& s) {
    constexpr int D = decltype(d)::value;
    return std::make_unique<R<D>>(s.clock, s.points, s.options.species.size());
  });
  return e;
}

// An entry with what it needs of the run (ObservableNeeds).
ObservableEntry needing(ObservableNeeds needs, ObservableEntry e) {
  e.needs = needs;
  return e;
}

ObservableEntry velocity_histogram() {
  ObservableEntry e;
  e.name = "velocity_histogram";
  e.kind = ObservableKind::histogram;
  e.summary =
      "probability density of the velocity components (all d pooled) and of the speeds, centre-of-mass frame, "
      "divided by the thermal speed sqrt(T/m) when sampling.histogram.scaled";
  e.series = [](const RecorderOptions& o) {
    const HistogramShape& s = o.histogram;
    const std::string unit = s.scaled ? "1 (velocities in units of sqrt(T/m))" : "time / length";
    std::vector<SeriesSpec> out;
    if (s.components)
      out.push_back(SeriesSpec{"velocity_histogram/component",
                               {s.bins},
                               "probability density of the velocity components c_k = v_k - V_k",
                               unit,
                               "bins [bin_edges[j], bin_edges[j+1])",
                               {{"bin_edges", s.edges(false)}}});
    if (s.speeds)
      out.push_back(SeriesSpec{"velocity_histogram/speed",
                               {s.bins},
                               "probability density of the speeds |v - V|",
                               unit,
                               "bins [bin_edges[j], bin_edges[j+1])",
                               {{"bin_edges", s.edges(true)}}});
    return out;
  };
  e.factory = in_both_dimensions([](auto d, const RecorderSetup& s) {
    constexpr int D = decltype(d)::value;
    return std::make_unique<VelocityHistogramRecorder<D>>(s.clock, s.points, s.options.histogram);
  });
  return e;
}

// The velocity-field recorders take their wave vectors and mesh from the box in the options,
// which must have the recorder's dimension.
void require_dimension(const RecorderSetup& s, int D, const char* name) {
  if (s.options.box_edges.size() != static_cast<std::size_t>(D))
    throw std::invalid_argument(fmt::format("{}: needs the box of a {}D system", name, D));
}

// The shell constants every structure series carries: mean |k| and vectors per shell.
std::vector<std::pair<std::string, std::vector<double>>> shell_constants(const WaveShells& w, std::size_t shells) {
  return {{"k", std::vector<double>(w.k.begin(), w.k.begin() + static_cast<std::ptrdiff_t>(shells))},
          {"vectors", std::vector<double>(w.count.begin(), w.count.begin() + static_cast<std::ptrdiff_t>(shells))}};
}

// The pressure tensor, [d][d] per sample; with or without the collisional part.
ObservableEntry pressure_tensor(bool collisional) {
  ObservableEntry e;
  e.name = collisional ? "pressure_tensor" : "pressure_tensor_kinetic";
  e.kind = ObservableKind::one_time;
  e.summary =
      collisional
          ? "pressure tensor P_ab: kinetic part (m/V) sum_i c_ia c_ib at the sample (c = v - V, centre-of-mass frame; "
            "peculiar velocities in a sheared run) plus the collisional transfer sum r_ij,a J_i,b / (V dt) over the "
            "interval since the previous sample (impulses J and contact vectors r = x_i - x_j; the first: since "
            "production began; NaN when no time elapsed). DSMC's contact vectors are those of its sampled impacts "
            "(no shear displacement); EDMD with Lees-Edwards boundaries is not built yet"
          : "kinetic part of the pressure tensor (m/V) sum_i c_ia c_ib at the sample, c = v - V (centre-of-mass "
            "frame; peculiar velocities in a sheared run): DSMC's whole momentum flux";
  e.series = [name = e.name, summary = e.summary](const RecorderOptions& o) {
    const std::size_t d = o.box_edges.empty() ? 3 : o.box_edges.size();
    return std::vector<SeriesSpec>{
        SeriesSpec{name, {d, d}, summary, "mass / (length^(d-2) time^2)", "[a][b], a, b = x, y(, z)", {}}};
  };
  if (collisional)
    e.factory = in_both_dimensions([](auto d, const RecorderSetup& s) {
      constexpr int D = decltype(d)::value;
      return std::make_unique<PressureTensorRecorder<D>>(s.clock, s.points, true);
    });
  else
    e.factory = in_both_dimensions([](auto d, const RecorderSetup& s) {
      constexpr int D = decltype(d)::value;
      return std::make_unique<PressureTensorRecorder<D>>(s.clock, s.points, false);
    });
  return e;
}

ObservableEntry shear_state() {
  ObservableEntry e;
  e.name = "shear_state";
  e.kind = ObservableKind::one_time;
  e.summary =
      "reduced state of uniform shear flow (system.boundary = \"lees-edwards\"): a* = a/nu_0(T), eta* = -P_xy/(a "
      "eta_0(T)) with the P_xy of pressure_tensor and of pressure_tensor_kinetic, zeta* = zeta/nu_0 from the energy "
      "dissipated since the previous sample; eta_0 = (5/(16 sigma^2)) sqrt(m T/pi), nu_0 = n T/eta_0 = (16/5) "
      "sqrt(pi) n sigma^2 sqrt(T/m) in 3D, eta_0 = (1/(2 sigma)) sqrt(m T/pi), nu_0 = 2 sqrt(pi) n sigma sqrt(T/m) "
      "in 2D (docs/theory.md section 15); steady state: a*^2 eta* = (d/2) zeta*";
  e.needs = {.shear = true};
  e.series = [summary = e.summary](const RecorderOptions&) {
    return std::vector<SeriesSpec>{SeriesSpec{"shear_state",
                                              {ShearStateRecorder<3>::values},
                                              summary,
                                              "1",
                                              "a*, eta* (total P_xy), eta* (kinetic P_xy), zeta*",
                                              {}}};
  };
  e.factory = in_both_dimensions([](auto d, const RecorderSetup& s) {
    constexpr int D = decltype(d)::value;
    return std::make_unique<ShearStateRecorder<D>>(s.clock, s.points, s.options.shear_rate);
  });
  return e;
}

ObservableEntry structure_factor() {
  ObservableEntry e;
  e.name = "structure_factor";
  e.kind = ObservableKind::one_time;
  e.summary =
      "density and velocity structure factors S(k), S_par(k), S_perp(k) over shells of |k| ([sampling.structure])";
  e.series = [](const RecorderOptions& o) {
    const WaveShells w = make_wave_shells(o.box_edges, o.sigma, o.structure);
    return std::vector<SeriesSpec>{SeriesSpec{
        "structure_factor",
        {w.shells(), structure_values},
        "S = <|rho_k|^2>/N, S_par = <|khat.j_k|^2>/N, S_perp = <|j_k - (khat.j_k) khat|^2>/((d-1) N) averaged over "
        "the wave vectors of each |k| shell (constants k, vectors), j_k = sum_j (v_j - V) exp(i k.x_j); and S_par, "
        "S_perp times m/T of the same sample",
        "1, length^2 / time^2 (S_par, S_perp), 1 (the last two)",
        "shells [k], then S, S_par, S_perp, m S_par / T, m S_perp / T",
        shell_constants(w, w.shells())}};
  };
  e.needs = {.positions = true, .structure = true};
  e.factory = in_both_dimensions([](auto d, const RecorderSetup& s) {
    constexpr int D = decltype(d)::value;
    require_dimension(s, D, "structure_factor");
    return std::make_unique<StructureFactorRecorder<D>>(
        s.clock, s.points, make_wave_shells(s.options.box_edges, s.options.sigma, s.options.structure));
  });
  return e;
}

ObservableEntry velocity_correlation() {
  ObservableEntry e;
  e.name = "velocity_correlation";
  e.kind = ObservableKind::one_time;
  e.summary =
      "pair correlation g(r) and the velocity correlations along and across the separation, m <c_i.c_j>/T, over "
      "distance bins out to L/2 (mesh pair pass, [sampling.structure])";
  e.series = [](const RecorderOptions& o) {
    const DistanceBins b = distance_bins(o.box_edges, static_cast<std::size_t>(o.structure.mesh));
    return std::vector<SeriesSpec>{SeriesSpec{
        "velocity_correlation",
        {b.count, velocity_correlation_values},
        "over ordered pairs i != j binned by the distance of their mesh cells (constants r, bin_edges): g(r), "
        "C_par/T = m <(c_i.rhat)(c_j.rhat)>/T and C_perp/T = m <c_i.c_j - (c_i.rhat)(c_j.rhat)>/((d-1) T), "
        "c = v - V",
        "1",
        "bins [r], then g, C_par / T, C_perp / T",
        {{"r", b.centres()}, {"bin_edges", b.edges()}}}};
  };
  e.needs = {.positions = true, .structure = true};
  e.factory = in_both_dimensions([](auto d, const RecorderSetup& s) {
    constexpr int D = decltype(d)::value;
    require_dimension(s, D, "velocity_correlation");
    return std::make_unique<VelocityCorrelationRecorder<D>>(s.clock, s.points, s.options.box_edges,
                                                            static_cast<std::size_t>(s.options.structure.mesh));
  });
  return e;
}

ObservableEntry transverse_correlation() {
  ObservableEntry e;
  e.name = "transverse_correlation";
  e.kind = ObservableKind::two_time;
  e.summary =
      "transverse current correlation F_perp(k; w, w + lag) of the smallest |k| shells (the shells of "
      "observables/structure_factor, sampling.structure.two_time_shells of them), and F_perp / F_perp(k; w, w)";
  e.series = [](const RecorderOptions& o) {
    const WaveShells w = make_wave_shells(o.box_edges, o.sigma, o.structure);
    const std::size_t shells = std::min(static_cast<std::size_t>(o.structure.two_time_shells), w.exact_shells());
    return std::vector<SeriesSpec>{
        SeriesSpec{"transverse_correlation",
                   {shells},
                   "F_perp(k; w, w + lag) = Re <j_perp_k(w) . conj(j_perp_k(w + lag))> / ((d-1) N) over the vectors "
                   "of each of the smallest shells of observables/structure_factor",
                   "length^2 / time^2",
                   "shells, the first of observables/structure_factor",
                   {}},
        SeriesSpec{"transverse_correlation_normalised",
                   {shells},
                   "F_perp(k; w, w + lag) / F_perp(k; w, w), per realisation, then averaged",
                   "1",
                   "shells, the first of observables/structure_factor",
                   {}}};
  };
  e.needs = {.positions = true, .structure = true};
  e.factory = in_both_dimensions([](auto d, const RecorderSetup& s) {
    constexpr int D = decltype(d)::value;
    require_dimension(s, D, "transverse_correlation");
    return std::make_unique<TransverseCorrelationRecorder<D>>(
        s.clock, s.waiting, s.lags, make_wave_shells(s.options.box_edges, s.options.sigma, s.options.structure),
        static_cast<std::size_t>(s.options.structure.two_time_shells));
  });
  return e;
}

// One line per observable. The order of the one-time and two-time names is that of the
// configuration reference (docs/config.md).
std::vector<ObservableEntry> build_registry() {
  std::vector<ObservableEntry> r;
  r.push_back(one_time<TimeRecorder>("time", "production time t at the sample", "time"));
  r.push_back(one_time<TauRecorder>("tau", "tau = 2 C / N, collisions per particle since production began", "1"));
  r.push_back(one_time<CollisionCountRecorder>("collisions", "collision count C since production began", "1"));
  r.push_back(one_time<TemperatureRecorder>(
      "temperature",
      "granular temperature T = m <|v - V|^2> / d, centre-of-mass frame (V the mean velocity); of a mixture "
      "sum_i m_i |v_i - u|^2 / (d N) = sum_s x_s T_s (u the mass-averaged velocity)",
      energy));
  r.push_back(per_species<SpeciesTemperatureRecorder>(
      "species_temperature",
      "temperature of each species of a mixture, T_s = m_s <|v - u|^2>_s / d with u the mass-averaged velocity; "
      "`temperature` is sum_s x_s T_s (one species: T)",
      energy, 1, ""));
  r.push_back(per_species<SpeciesVelocityMomentsRecorder>(
      "species_velocity_moments",
      "moments of c = v - u over each species of a mixture (u the mass-averaged velocity) and its Sonine "
      "coefficient a2_s",
      "length^2 / time^2, length^4 / time^4, 1", 3, "<c^2>_s, <c^4>_s, a2_s = d/(d+2) <c^4>_s/<c^2>_s^2 - 1"));
  r.push_back(
      needing({.spins = true},
              one_time<RotationalTemperatureRecorder>(
                  "rotational_temperature",
                  "rotational temperature T_rot = I <|omega|^2> / d_rot of rough particles (d_rot = 3 in 3D, 1 in 2D, "
                  "I = q m sigma^2 / 4; production.rule = \"rough\" only)",
                  energy)));
  r.push_back(needing(
      {.spins = true},
      one_time<SpinMomentsRecorder>(
          "spin_moments",
          "moments of the angular velocities omega of rough particles (mean spin not subtracted), the rotational "
          "fourth cumulant and the translational-rotational one (d_r = 3 in 3D, 1 in 2D; production.rule = \"rough\" "
          "only)",
          "1 / time^2, 1 / time^4, 1, 1", {4},
          "<|omega|^2>, <|omega|^4>, a2_rot = d_r/(d_r+2) <|omega|^4>/<|omega|^2>^2 - 1, a11 = <|c|^2 "
          "|omega|^2>/(<|c|^2> "
          "<|omega|^2>) - 1 (c = v - V)")));
  r.push_back(
      one_time<KineticEnergyRecorder>("kinetic_energy", "total kinetic energy sum_i m |v_i|^2 / 2, lab frame", energy));
  r.push_back(one_time<CollisionRateRecorder>(
      "collision_rate",
      "collision frequency per particle 2 dC / (N dt) over the interval since the previous sample of the grid "
      "(the first: since production began; NaN when no time elapsed)",
      "1 / time"));
  r.push_back(one_time<VelocityMomentsRecorder>(
      "velocity_moments", "moments of c = v - V (centre-of-mass frame) and the Sonine coefficient a2",
      "length^2 / time^2, length^4 / time^4, 1", {3}, "<c^2>, <c^4>, a2 = d/(d+2) <c^4>/<c^2>^2 - 1"));
  r.push_back(one_time<SonineCoefficientsRecorder>(
      "sonine_coefficients", "first two Sonine coefficients of the distribution of c = v - V (centre-of-mass frame)",
      "1", {2}, "a2 = d/(d+2) <c^4>/<c^2>^2 - 1, a3 = 1 + 3 a2 - d^2/((d+2)(d+4)) <c^6>/<c^2>^3"));
  r.push_back(one_time<PressureRecorder>(
      "pressure",
      "pressure over the interval since the previous sample: kinetic n <T> plus collisional virial / (d V dt) "
      "(the first: since production began; NaN when no time elapsed)",
      "mass / (length^(d-2) time^2), the last 1", {4}, "p, kinetic part n <T>, collisional part, Z = p / (n <T>)"));
  r.push_back(pressure_tensor(true));
  r.push_back(pressure_tensor(false));
  r.push_back(shear_state());
  r.push_back(structure_factor());
  r.push_back(velocity_correlation());
  r.push_back(two_time<VelocityAutocorrelationRecorder>(
      "velocity_autocorrelation",
      "velocity autocorrelation C(w, w + lag) = (1/N) sum_i c_i(w) . c_i(w + lag), centre-of-mass frame, and "
      "Cbar = C / C(w, w)",
      {SeriesSpec{"velocity_autocorrelation",
                  {},
                  "C(w, w + lag) = (1/N) sum_i c_i(w) . c_i(w + lag), c = v - V",
                  "length^2 / time^2",
                  "",
                  {}},
       SeriesSpec{"velocity_autocorrelation_normalised",
                  {},
                  "Cbar(w, w + lag) = C(w, w + lag) / C(w, w), per realisation, then averaged",
                  "1",
                  "",
                  {}}}));
  r.push_back(needing(
      {.spins = true},
      two_time<AngularVelocityAutocorrelationRecorder>(
          "angular_velocity_autocorrelation",
          "angular-velocity autocorrelation C_omega(w, w + lag) = (1/N) sum_i omega_i(w) . omega_i(w + lag) of rough "
          "particles (mean spin not subtracted; production.rule = \"rough\" only), and C_omega / C_omega(w, w)",
          {SeriesSpec{"angular_velocity_autocorrelation",
                      {},
                      "C_omega(w, w + lag) = (1/N) sum_i omega_i(w) . omega_i(w + lag) (2D: the scalar spins)",
                      "1 / time^2",
                      "",
                      {}},
           SeriesSpec{"angular_velocity_autocorrelation_normalised",
                      {},
                      "C_omega(w, w + lag) / C_omega(w, w), per realisation, then averaged",
                      "1",
                      "",
                      {}}})));
  r.push_back(needing(
      {.positions = true},
      two_time<MeanSquareDisplacementRecorder>(
          "mean_square_displacement",
          "mean-square displacement (1/N) sum_i |x_i(w + lag) - x_i(w) - dX|^2, unwrapped positions, dX the mean "
          "displacement",
          {SeriesSpec{"mean_square_displacement",
                      {},
                      "(1/N) sum_i |x_i(w + lag) - x_i(w) - dX|^2, unwrapped positions",
                      "length^2",
                      "",
                      {}}})));
  r.push_back(transverse_correlation());
  r.push_back(velocity_histogram());
  return r;
}

// A Markdown table cell: '|' would end it.
std::string table_cell(const std::string& text) {
  std::string out;
  for (char ch : text) out += ch == '|' ? std::string("\\|") : std::string(1, ch);
  return out;
}

const char* kind_name(ObservableKind k) {
  switch (k) {
    case ObservableKind::one_time:
      return "one-time";
    case ObservableKind::two_time:
      return "two-time";
    case ObservableKind::histogram:
      return "histogram";
  }
  return "?";
}

}  // namespace

const std::vector<ObservableEntry>& observable_registry() {
  static const std::vector<ObservableEntry> registry = build_registry();
  return registry;
}

const ObservableEntry& find_observable(std::string_view name) {
  for (const auto& e : observable_registry())
    if (e.name == name) return e;
  std::string known;
  for (const auto& e : observable_registry()) known += (known.empty() ? "" : ", ") + e.name;
  throw std::invalid_argument(fmt::format("no observable named \"{}\"; known: {}", name, known));
}

std::vector<std::string> observable_names(ObservableKind kind) {
  std::vector<std::string> out;
  for (const auto& e : observable_registry())
    if (e.kind == kind) out.push_back(e.name);
  return out;
}

const char* observable_reference_marker() {
  return "<!-- Generated by `haff run --observable-reference` from md/observers/registry.cpp; edit the registry, "
         "not the text below. -->";
}

std::string observable_reference_markdown() {
  // Shapes and names with the default options (histograms: 100 bins, both kinds, scaled: the
  // configuration's defaults, tests/md/observers/test_registry.cpp); the shapes that depend on the
  // box are those of N = 10^4 at n = 0.02 in 3D.
  RecorderOptions defaults{};
  const auto box = cubic_box_for_density<3>(10000, 0.02);
  defaults.box_edges.assign(box.edge.begin(), box.edge.end());
  std::string out = std::string(observable_reference_marker()) + "\n\n";
  out += "Shapes that depend on the box are given for N = 10^4 at n = 0.02 in 3D.\n\n";
  out += "| observable | kind | series | value per sample | units | meaning |\n";
  out += "| --- | --- | --- | --- | --- | --- |\n";
  for (const auto& e : observable_registry())
    for (const auto& s : e.series(defaults)) {
      std::string shape = "scalar";
      if (!s.value_shape.empty()) {
        shape = "[";
        for (std::size_t k = 0; k < s.value_shape.size(); ++k)
          shape += (k ? ", " : "") +
                   (e.kind == ObservableKind::histogram ? std::string("bins") : std::to_string(s.value_shape[k]));
        shape += "]";
      }
      if (!s.components.empty()) shape += ": " + s.components;
      const std::string where = e.kind == ObservableKind::two_time ? "dynamics/all/" : "observables/";
      out += fmt::format("| `{}` | {} | `{}{}` | {} | {} | {} |\n", e.name, kind_name(e.kind), where, s.name,
                         table_cell(shape), table_cell(s.units), table_cell(s.description));
    }
  return out;
}

}  // namespace haff::md
