#pragma once
// The solver instances the contract tests run on: every rule and thermostat, on the EDMD engine
// and on DSMC where they apply, each with a small configuration it is built from through the run
// driver's SolverOps (md/run/solvers.hpp), exactly as `haff run` builds it.

#include <string>

#include "md/config/load.hpp"
#include "md/dsmc/instances.hpp"
#include "md/edmd/instances.hpp"
#include "md/run/solvers.hpp"

namespace haff::md::contracts {

inline std::string case_toml(int d, const std::string& solver, const std::string& rule, const std::string& thermostat,
                             const std::string& kernel = "hard-sphere") {
  std::string t = "[system]\nd = " + std::to_string(d) + "\nN = 400\nn = " + (d == 3 ? "0.05" : "0.1") +
                  "\nseed = 5\nsolver = \"" + solver + "\"\n[equilibration]\ntau = 2.0\n";
  t += "[production]\ntau_max = 6.0\nrule = \"" + rule + "\"\n";
  // The viscoelastic rule has no constant r: b = 0.3 gives r = 0.72 at the thermal impact speed.
  t += rule == "viscoelastic" ? "viscoelastic_b = 0.3\n" : "r = 0.85\n";
  if (rule == "tc") t += "t_c = 0.001\n";
  t += "[thermostat]\nkind = \"" + thermostat + "\"\n";
  if (thermostat != "none") t += "A = 0.01\n";
  if (thermostat != "none" && rule == "viscoelastic") t += "dt = 0.05\n";  // no constant-r default
  if (solver == "dsmc") t += "[dsmc]\nkernel = \"" + kernel + "\"\n";
  t += "[sampling]\ntau_w = []\n[ensemble]\nrealisations = 2\n";
  return t;
}

template <class S, int D, const char* Solver, const char* Rule, const char* Thermostat>
struct Case {
  using Sim = S;
  static constexpr int dimension = D;
  static config::RunConfig config() {
    return config::load_string(case_toml(D, Solver, Rule, Thermostat), "contract.toml").config;
  }
};

inline constexpr char edmd[] = "edmd", dsmc_solver[] = "dsmc";
inline constexpr char constant[] = "constant", tc[] = "tc", viscoelastic[] = "viscoelastic";
inline constexpr char none[] = "none", white_noise[] = "white_noise", poisson[] = "white_noise_poisson";

using Cases = ::testing::Types<
    Case<Engine<3, ConstantRestitution, NoThermostat<3>>, 3, edmd, constant, none>,
    Case<Engine<2, ConstantRestitution, NoThermostat<2>>, 2, edmd, constant, none>,
    Case<Engine<3, TCModel, NoThermostat<3>>, 3, edmd, tc, none>,
    Case<Engine<3, ConstantRestitution, WhiteNoise<3>>, 3, edmd, constant, white_noise>,
    Case<Engine<2, TCModel, WhiteNoise<2>>, 2, edmd, tc, white_noise>,
    Case<Engine<3, ConstantRestitution, WhiteNoisePoisson<3>>, 3, edmd, constant, poisson>,
    Case<Engine<3, ViscoelasticRestitution, NoThermostat<3>>, 3, edmd, viscoelastic, none>,
    Case<Engine<2, ViscoelasticRestitution, WhiteNoise<2>>, 2, edmd, viscoelastic, white_noise>,
    Case<dsmc::Simulation<3, dsmc::HardSphereKernel<3>, NoThermostat<3>>, 3, dsmc_solver, constant, none>,
    Case<dsmc::Simulation<2, dsmc::HardSphereKernel<2>, WhiteNoise<2>>, 2, dsmc_solver, constant, white_noise>,
    Case<dsmc::Simulation<3, dsmc::HardSphereKernel<3>, WhiteNoisePoisson<3>>, 3, dsmc_solver, constant, poisson>>;

}  // namespace haff::md::contracts
