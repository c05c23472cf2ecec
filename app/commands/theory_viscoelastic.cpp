// `haff theory viscoelastic`: T(t) and a2(t) of a gas of viscoelastic spheres (theory/viscoelastic.hpp,
// CVODE), the late cooling exponent, and the heated steady state when A > 0.
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "app/commands/theory_common.hpp"
#include "theory/heating.hpp"
#include "theory/viscoelastic.hpp"

namespace haff::app::theory_cli {

namespace {
struct ViscoelasticOptions {
  double b = 0.0;
  double T0 = 1.0;
  double a2_initial = 0.0;
  std::string t;  // explicit times; otherwise the log grid below
  double t_min = 0.1;
  double t_max = 1e8;
  int per_decade = 4;
  std::string law = "exact";
};

std::vector<double> log_grid(double t_min, double t_max, int per_decade) {
  if (!(t_min > 0.0) || !(t_max > t_min))
    throw std::invalid_argument(fmt::format("--t-min {} and --t-max {} must satisfy 0 < t-min < t-max", t_min, t_max));
  if (per_decade < 1) throw std::invalid_argument(fmt::format("--per-decade {} must be at least 1", per_decade));
  std::vector<double> t{0.0};
  const int n = static_cast<int>(std::ceil(std::log10(t_max / t_min) * per_decade - 1e-9));
  for (int k = 0; k <= n; ++k)
    t.push_back(std::min(t_max, t_min * std::pow(10.0, static_cast<double>(k) / per_decade)));
  return t;
}
}  // namespace

void register_viscoelastic(CLI::App& theory) {
  auto* cmd = theory.add_subcommand(
      "viscoelastic", "Viscoelastic spheres: T(t) and a2(t) (Brilliantov-Poeschel moment equations, CVODE)");
  auto o = std::make_shared<CommonOptions>();
  o->A = 0.0;  // free cooling unless asked
  auto v = std::make_shared<ViscoelasticOptions>();
  add_common_options(*cmd, *o, true);
  cmd->add_option("--b", v->b, "Material constant b = A kappa^(2/5) (velocity^(-1/5)): r = R(b v_n^(1/5))")->required();
  cmd->add_option("--T0", v->T0, "Initial temperature")->capture_default_str();
  cmd->add_option("--a2-initial", v->a2_initial, "Initial a2 (0: Maxwellian start)")->capture_default_str();
  auto* t = cmd->add_option("--t", v->t, "Times to report: list or start:stop:step (instead of the log grid)");
  cmd->add_option("--t-min", v->t_min, "First time > 0 of the log grid")->capture_default_str()->excludes(t);
  cmd->add_option("--t-max", v->t_max, "Last time of the log grid")->capture_default_str()->excludes(t);
  cmd->add_option("--per-decade", v->per_decade, "Log-grid points per decade")->capture_default_str()->excludes(t);
  cmd->add_option("--law", v->law, "Restitution in the collision integrals: exact (contact ODE) or series")
      ->capture_default_str();
  cmd->callback([o, v] {
    namespace th = haff::theory;
    th::ViscoelasticModel model;
    model.gas = o->gas();
    model.b = v->b;
    model.heating = th::heating_rate(o->heating(), o->mass);
    if (v->law == "series")
      model.law = th::ViscoelasticLaw::series;
    else if (v->law != "exact")
      throw std::invalid_argument(fmt::format("--law {} is not one of exact, series", v->law));
    th::validate(model);
    if (o->sonine != "linear")
      throw std::invalid_argument(
          fmt::format("--sonine {}: the viscoelastic moment equations are linear in a2 (--sonine linear)", o->sonine));
    const auto times = v->t.empty() ? log_grid(v->t_min, v->t_max, v->per_decade) : parse_number_list(v->t, "--t");
    const auto h = th::integrate_viscoelastic(model, v->T0, v->a2_initial, times);
    nlohmann::json j = {{"t", h.t},
                        {"T", h.T},
                        {"a2", h.a2},
                        {"tau", h.tau},
                        {"asymptotic_exponent", -5.0 / 3.0},
                        {"haff_exponent", -2.0},
                        {"b", v->b},
                        {"delta0", th::viscoelastic_delta(model, v->T0)},
                        {"T0", v->T0},
                        {"a2_initial", v->a2_initial},
                        {"law", v->law},
                        {"heating_rate", model.heating},
                        {"inputs", o->inputs()}};
    const bool cooling = model.heating == 0.0 && v->b > 0.0;
    j["late_exponent"] = h.t.size() >= 2 && h.t[h.t.size() - 2] > 0.0 ? nlohmann::json(th::late_cooling_exponent(h))
                                                                      : nlohmann::json(nullptr);
    if (cooling) {
      std::vector<double> lead;
      for (double x : h.t) lead.push_back(th::viscoelastic_leading_temperature(model, v->T0, x));
      j["T_leading_order"] = lead;
      j["t0_leading_order"] = th::viscoelastic_leading_time_scale(model, v->T0);
    }
    if (model.heating > 0.0 && v->b > 0.0) {
      const auto s = th::viscoelastic_steady_state(model);
      j["steady"] = {{"T", s.T}, {"a2", s.a2}, {"delta", s.delta}};
    }
    std::string s =
        fmt::format("viscoelastic spheres (CVODE)  d = {}, n = {}, b = {}, delta0 = {:.6g}, H = {}, T0 = {}\n", o->d,
                    o->n, v->b, th::viscoelastic_delta(model, v->T0), model.heating, v->T0);
    s += fmt::format("  {:>14} {:>16} {:>13} {:>14}\n", "t", "T", "a2", "tau");
    for (std::size_t i = 0; i < h.t.size(); ++i)
      s += fmt::format("  {:>14.6g} {:>16.10g} {:>13.6g} {:>14.6g}\n", h.t[i], h.T[i], h.a2[i], h.tau[i]);
    if (!j["late_exponent"].is_null())
      s += fmt::format("  late exponent d ln T/d ln t = {:.5f} (asymptotically -5/3; Haff: -2)\n",
                       j["late_exponent"].get<double>());
    if (j.contains("steady"))
      s += fmt::format("  steady state: T = {:.10g}, a2 = {:.6g}\n", j["steady"]["T"].get<double>(),
                       j["steady"]["a2"].get<double>());
    emit(o->json, j, s);
  });
}

}  // namespace haff::app::theory_cli
