// `haff theory`: kinetic-theory predictions (haff::theory) from the command line.
#include "app/commands/commands.hpp"
#include "app/commands/theory_common.hpp"

namespace haff::app {

void register_theory(CLI::App& app) {
  auto* theory = app.add_subcommand("theory",
                                    "Kinetic-theory predictions (steady, haff, ode, vacf, a2, stability, table, "
                                    "structure, rough, viscoelastic, mixture, shear)");
  theory->require_subcommand(1);
  theory_cli::register_steady(*theory);
  theory_cli::register_haff(*theory);
  theory_cli::register_ode(*theory);
  theory_cli::register_vacf(*theory);
  theory_cli::register_a2(*theory);
  theory_cli::register_stability(*theory);
  theory_cli::register_table(*theory);
  theory_cli::register_structure(*theory);
  theory_cli::register_rough(*theory);
  theory_cli::register_viscoelastic(*theory);
  theory_cli::register_mixture(*theory);
  theory_cli::register_shear(*theory);
}

}  // namespace haff::app
