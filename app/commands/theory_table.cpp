// `haff theory table`: the paper's numbers in one table (Ts, a2, gamma, L_c for each r).
#include <fmt/format.h>

#include "app/commands/theory_common.hpp"

namespace haff::app::theory_cli {

void register_table(CLI::App& theory) {
  auto* cmd = theory.add_subcommand("table", "Summary table for several r: Ts, a2 (thermostat and HCS), gamma, L_c");
  auto o = std::make_shared<CommonOptions>();
  auto r = std::make_shared<std::string>("0.8,0.85,0.9,0.95");
  auto L = std::make_shared<double>(0.0);
  add_common_options(*cmd, *o, true);
  auto* r_option = cmd->add_option("--r", *r, "Restitution coefficients: list or start:stop:step (--config: the run's)")
                       ->capture_default_str();
  auto* L_option = cmd->add_option("--L", *L, "Box edge (default: (N/n)^(1/d); --config: the run's longest edge)");
  cmd->callback([o, r, L, r_option, L_option] {
    const auto rs = r_option->count() == 0 && o->run ? std::vector<double>{o->run->r} : parse_number_list(*r, "--r");
    *L = given_or_run(L_option, *L, run_box_edge(*o), *L, "--L");
    const nlohmann::json j = haff::theory::queries::table(*o, rs, *L > 0.0 ? std::optional<double>(*L) : std::nullopt);
    std::string t = fmt::format("d = {}, n = {}, A = {}, N = {}, box L = {:.5g}, Sonine: {}\n", o->d, o->n, o->A, o->N,
                                j.at("L").get<double>(), o->sonine);
    t += fmt::format("  {:>5} {:>11} {:>11} {:>11} {:>11} {:>9} {:>9} {:>9} {:>9} {:>8}\n", "r", "Ts", "Ts(a2=0)",
                     "a2 thermo", "a2 HCS", "gamma", "gamma HCS", "L_c shear", "L_c heat", "L > L_c");
    for (const auto& row : j.at("rows")) {
      auto x = [&row](const char* key) { return row.at(key).get<double>(); };
      t +=
          fmt::format("  {:>5.3g} {:>11.6g} {:>11.6g} {:>11.5g} {:>11.5g} {:>9.5g} {:>9.5g} {:>9.4g} {:>9.4g} {:>8}\n",
                      x("r"), x("Ts"), x("Ts_maxwellian"), x("a2_white_noise"), x("a2_hcs"), x("gamma"), x("gamma_hcs"),
                      x("L_c_shear"), x("L_c_heat"), row.at("box_unstable").get<bool>() ? "yes" : "no");
    }
    emit(o->json, j, t);
  });
}

}  // namespace haff::app::theory_cli
