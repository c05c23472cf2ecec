// `haff theory rough`: rough spheres (normal r, tangential beta, I = q m sigma^2 / 4): the
// homogeneous cooling state's T_rot / T_tr and cooling rates, the white-noise steady state with
// kicks on the translational velocities, and T_tr, T_rot along the collision clock (CVODE).
#include <cmath>

#include <fmt/format.h>

#include "app/commands/theory_common.hpp"

namespace haff::app::theory_cli {

void register_rough(CLI::App& theory) {
  auto* cmd = theory.add_subcommand(
      "rough",
      "Rough spheres: T_rot/T_tr and cooling rates of the cooling state, the heated state, T_tr and T_rot(tau)");
  auto o = std::make_shared<CommonOptions>();
  auto p = std::make_shared<haff::theory::RoughParameters>();
  auto curves = std::make_shared<haff::theory::queries::RoughCurves>();
  auto tau = std::make_shared<std::string>("0:100:5");
  add_common_options(*cmd, *o, true);
  auto* r_option = cmd->add_option("--r", p->r, "Normal restitution coefficient in (0, 1] (required without --config)");
  auto* beta_option =
      cmd->add_option("--beta", p->beta,
                      "Tangential restitution in [-1, 1] (-1 smooth, +1 perfectly rough; required without --config)");
  auto* q_option =
      cmd->add_option("--q", p->q, "Moment of inertia I = q m sigma^2 / 4 (2/5: solid spheres)")->capture_default_str();
  auto* T0_option =
      cmd->add_option("--T0", curves->T0, "Initial translational temperature of the curves")->capture_default_str();
  cmd->add_option("--T-rot0", curves->T_rot0, "Initial rotational temperature of the curves")->capture_default_str();
  cmd->add_option("--tau", *tau, "Collision times of the curves: list or start:stop:step")->capture_default_str();
  cmd->add_flag("--heated", curves->heated, "Curves under the white-noise heating (--A) instead of free cooling");
  cmd->callback([o, p, curves, tau, r_option, beta_option, q_option, T0_option] {
    p->r = given_or_run(r_option, p->r, run_r(*o), std::nullopt, "--r");
    p->beta = given_or_run(beta_option, p->beta, o->run ? o->run->beta : std::nullopt, std::nullopt, "--beta");
    p->q = given_or_run(q_option, p->q, o->run ? o->run->q : std::nullopt, p->q, "--q");
    curves->T0 = given_or_run(T0_option, curves->T0, run_T0(*o), curves->T0, "--T0");
    curves->tau = parse_number_list(*tau, "--tau");
    const nlohmann::json j = haff::theory::queries::rough(*o, *p, *curves);
    auto x = [&j](const char* key) { return j.at(key).is_null() ? NAN : j.at(key).get<double>(); };
    std::string t;
    t += fmt::format("rough spheres  d = {}, n = {}, r = {}, beta = {}, q = {}, A = {}, N = {}\n", o->d, o->n, p->r,
                     p->beta, p->q, o->A, o->N);
    t += fmt::format("  {:<44} {:.10g}\n", "T_rot/T_tr, homogeneous cooling state", x("T_rot_over_T_tr"));
    t += fmt::format("  {:<44} {:.10g}\n", "T_rot/T_tr, first Sonine level", x("T_rot_over_T_tr_sonine"));
    t += fmt::format("  {:<44} {:.6g}, {:.6g}, {:.6g}\n", "a20, a02, a11 (first Sonine level)", x("a20_sonine"),
                     x("a02_sonine"), x("a11_sonine"));
    t += fmt::format("  {:<44} {:.10g}\n", "cooling rate per collision (both T)", x("cooling_rate"));
    t += fmt::format("  {:<44} {:.10g}\n", "cooling rate per collision, Sonine level", x("cooling_rate_sonine"));
    t += fmt::format("  {:<44} {:.10g}\n", "velocity autocorrelation rate per collision", x("vacf_rate"));
    t += fmt::format("  {:<44} {:.10g}\n", "spin autocorrelation rate per collision", x("spin_autocorrelation_rate"));
    t += fmt::format("  {:<44} {:.10g}\n", "cooling rate per unit time at T0", x("cooling_rate_t"));
    t += fmt::format("  {:<44} {:.10g}\n", "second rate per collision (fast mode)", x("relaxation_rate"));
    t += fmt::format("  {:<44} {:.10g}\n", "T_rot/T_tr, white noise on translations", x("T_rot_over_T_tr_heated"));
    t += fmt::format("  {:<44} {:.10g}\n", "steady T_tr (white noise)", x("T_tr_heated"));
    t += fmt::format("  {:<44} {:.10g}\n", "steady T_rot (white noise)", x("T_rot_heated"));
    t += fmt::format("  {:>10} {:>14} {:>14} {:>14}\n", "tau", "t", "T_tr", "T_rot");
    for (std::size_t k = 0; k < j.at("tau").size(); ++k)
      t += fmt::format("  {:>10.4g} {:>14.6g} {:>14.6g} {:>14.6g}\n", j["tau"][k].get<double>(),
                       j["t"][k].get<double>(), j["T_tr"][k].get<double>(), j["T_rot"][k].get<double>());
    emit(o->json, j, t);
  });
}

}  // namespace haff::app::theory_cli
