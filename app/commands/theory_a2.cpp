// `haff theory a2`: the Sonine coefficient a2 of the HCS and of the white-noise state.
#include <fmt/format.h>

#include "app/commands/theory_common.hpp"
#include "md/config/load.hpp"

namespace haff::app::theory_cli {

void register_a2(CLI::App& theory) {
  auto* cmd =
      theory.add_subcommand("a2", "Sonine coefficient a2 (HCS and white-noise thermostat; linear and nonlinear)");
  auto d = std::make_shared<int>(3);
  auto r = std::make_shared<std::string>("0.8,0.85,0.9,0.95");
  auto json = std::make_shared<bool>(false);
  auto config = std::make_shared<std::string>();
  auto* d_option = cmd->add_option("--d", *d, "Dimension (2 or 3)")->capture_default_str();
  auto* r_option =
      cmd->add_option("--r", *r, "Restitution coefficients: list or start:stop:step")->capture_default_str();
  cmd->add_flag("--json", *json, "Print one JSON object");
  cmd->add_option("--config", *config, "Run configuration (TOML, as for haff run): its d and r, unless given")
      ->check(CLI::ExistingFile);
  cmd->callback([d, r, json, config, d_option, r_option] {
    auto rs = parse_number_list(*r, "--r");
    if (!config->empty()) {
      const auto run = haff::validation::run_theory_parameters(haff::md::config::load_file(*config).config);
      if (d_option->count() == 0) *d = run.gas.d;
      if (r_option->count() == 0) rs = {run.r};
    }
    const nlohmann::json j = haff::theory::queries::a2(*d, rs);
    std::string t = fmt::format("Sonine coefficient a2, d = {}\n  {:>6} {:>14} {:>14} {:>14} {:>14}\n", *d, "r",
                                "HCS linear", "HCS nonlinear", "WN linear", "WN nonlinear");
    for (const auto& row : j.at("rows"))
      t += fmt::format("  {:>6.4g} {:>14.8g} {:>14.8g} {:>14.8g} {:>14.8g}\n", row.at("r").get<double>(),
                       row.at("hcs_linear").get<double>(), row.at("hcs_nonlinear").get<double>(),
                       row.at("white_noise_linear").get<double>(), row.at("white_noise_nonlinear").get<double>());
    emit(*json, j, t);
  });
}

}  // namespace haff::app::theory_cli
