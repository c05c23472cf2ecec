// `haff theory mixture`: a binary granular mixture (masses, sizes, fractions, pair restitutions):
// T_1/T_2 in the homogeneous cooling state and in the white-noise steady states of both noise
// conventions, the steady temperatures for the amplitude A, the cooling rate; at the Maxwellian
// level and at the first Sonine level (keys ending in _sonine). Units: docs/theory.md, section 14.
#include <fmt/format.h>

#include "app/commands/theory_common.hpp"
#include "theory/queries/mixture.hpp"

namespace haff::app::theory_cli {

namespace {
std::string number(const nlohmann::json& j, const std::string& key) {
  const auto& v = j.at(key);
  return v.is_null() ? std::string("-") : fmt::format("{:.8g}", v.get<double>());
}
}  // namespace

void register_mixture(CLI::App& theory) {
  auto* cmd = theory.add_subcommand(
      "mixture",
      "Binary mixture: T1/T2 of the cooling state and of white noise (force and velocity kicks), cooling rate");
  auto in = std::make_shared<haff::theory::queries::MixtureInputs>();
  auto json = std::make_shared<bool>(false);
  cmd->add_option("--d", in->d, "Dimension (2 or 3)")->capture_default_str();
  cmd->add_option("--n", in->n, "Total number density N/V")->capture_default_str();
  cmd->add_option("--mass-ratio", in->mass_ratio, "m_1/m_2")->capture_default_str();
  cmd->add_option("--size-ratio", in->size_ratio, "sigma_1/sigma_2")->capture_default_str();
  cmd->add_option("--x1", in->x1, "Mole fraction of species 1 in [0, 1] (0: tracer)")->capture_default_str();
  cmd->add_option("--r11", in->r11, "Restitution of 1-1 collisions in (0, 1]");
  cmd->add_option("--r22", in->r22, "Restitution of 2-2 collisions in (0, 1]");
  cmd->add_option("--r12", in->r12, "Restitution of 1-2 collisions in (0, 1]");
  cmd->add_option("--r", in->r, "Restitution of every pair not given by --r11, --r22, --r12");
  cmd->add_option("--mass", in->mass, "Mass m_2 of species 2 (the unit of mass)")->capture_default_str();
  cmd->add_option("--sigma", in->sigma, "Diameter sigma_2 of species 2 (the unit of length)")->capture_default_str();
  cmd->add_option("--A", in->A, "Noise amplitude A of the kick v += sqrt(A dt) xi s_i (0: no steady temperatures)")
      ->capture_default_str();
  cmd->add_option("--N", in->N, "Number of particles (momentum-removal terms 1/N; 0: thermodynamic limit)")
      ->capture_default_str();
  cmd->add_option("--noise-variance", in->noise_variance, "Variance of xi per component (1/12: uniform)")
      ->capture_default_str();
  cmd->add_option("--force-reference-mass", in->force_reference_mass,
                  "m_ref of the force kick s_i = m_ref/m_i (0: the mean mass)")
      ->capture_default_str();
  cmd->add_flag("--json", *json, "Print one JSON object");
  cmd->callback([in, json] {
    const nlohmann::json j = haff::theory::queries::mixture(*in);
    std::string t;
    t += fmt::format(
        "binary mixture  d = {}, n = {}, m1/m2 = {}, sigma1/sigma2 = {}, x1 = {}, r11 = {}, r22 = {}, "
        "r12 = {}, A = {}, N = {}\n",
        in->d, in->n, in->mass_ratio, in->size_ratio, in->x1, number(j, "r11"), number(j, "r22"), number(j, "r12"),
        in->A, in->N);
    t += fmt::format("  {:<44} {:>14} {:>14}\n", "", "Maxwellian", "first Sonine");
    auto row = [&](const char* label, const std::string& key) {
      t += fmt::format("  {:<44} {:>14} {:>14}\n", label, number(j, key), number(j, key + "_sonine"));
    };
    row("T1/T2, homogeneous cooling state", "temperature_ratio_hcs");
    row("T1/T2, white noise, force kicks", "temperature_ratio_heated_force");
    row("T1/T2, white noise, velocity kicks", "temperature_ratio_heated_velocity");
    row("cooling rate per collision (dT/dtau = -c T)", "cooling_rate");
    row("cooling rate per unit time at T = 1", "cooling_rate_t");
    row("T1, T2 steady, force kicks", "T1_heated_force");
    t += fmt::format("  {:<44} {:>14} {:>14}\n", "", number(j, "T2_heated_force"), number(j, "T2_heated_force_sonine"));
    row("T1, T2 steady, velocity kicks", "T1_heated_velocity");
    t += fmt::format("  {:<44} {:>14} {:>14}\n", "", number(j, "T2_heated_velocity"),
                     number(j, "T2_heated_velocity_sonine"));
    t +=
        fmt::format("  {:<44} {:>14} {:>14}\n", "a2 of species 1, 2 (cooling state)", "", number(j, "a2_1_hcs_sonine"));
    t += fmt::format("  {:<44} {:>14} {:>14}\n", "", "", number(j, "a2_2_hcs_sonine"));
    t += fmt::format("  {:<44} {:>14}\n", "chi_11, chi_12, chi_22",
                     number(j, "chi_11") + ", " + number(j, "chi_12") + ", " + number(j, "chi_22"));
    t += fmt::format("  {:<44} {:>14}\n", "packing fraction", number(j, "packing_fraction"));
    emit(*json, j, t);
  });
}

}  // namespace haff::app::theory_cli
