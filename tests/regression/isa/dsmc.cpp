// The DSMC cases of the instruction-set probe: both kernels, the rules beyond constant r, both
// dimensions, both noise thermostats and tracked positions. The library's instances, or at the
// portable level instances of this file's own.
#ifdef HAFF_ISA_PROBE_OWN_INSTANCES
#include "md/dsmc/simulation.hpp"
#else
#include "md/dsmc/instances.hpp"
#endif
#include <cstdio>
#include <string>

#include "md/common/stop.hpp"
#include "md/init/velocities.hpp"
#include "md/rules/rule_list.hpp"
#include "md/thermostats/thermostat_list.hpp"
#include "tests/regression/isa/probe.hpp"

namespace haff::md::isa_probe {
namespace {

ThermostatParameters noise() {
  ThermostatParameters p;
  p.A = 0.01;
  p.seed = 3;
  return p;
}

template <int D, class Kernel, class Thermostat, class Rule>
void dsmc_case(std::FILE* out, const std::string& name, const Thermostat& thermostat, const Rule& rule,
               bool track_positions = false) {
  dsmc::Parameters p;
  p.number_density = 0.05;
  p.restitution = 0.85;
  if constexpr (Kernel::kind == dsmc::KernelKind::maxwell) p.maxwell_frequency = 1.0;
  p.seed = 9;
  p.track_positions = track_positions;
  const auto v = draw_velocities<D>(2000, VelocityDistribution::gaussian, 1.0, 1.0, 9, 0);
  dsmc::Simulation<D, Kernel, Thermostat, Rule> sim(v, p, thermostat, rule);
  sim.start_thermostat();
  sim.run(StopCondition::at_tau(12.0));
  dump(out, name, sim.save_state());
}

}  // namespace

void run_dsmc(std::FILE* out) {
  dsmc_case<3, dsmc::HardSphereKernel<3>>(out, "dsmc 3D hard-sphere constant white-noise", WhiteNoise<3>(noise()),
                                          ConstantRestitution(0.85), true);
  dsmc_case<2, dsmc::HardSphereKernel<2>>(out, "dsmc 2D hard-sphere rough poisson", WhiteNoisePoisson<2>(noise()),
                                          RoughSpheres<2>(0.85, 0.4, 0.4));
  dsmc_case<3, dsmc::HardSphereKernel<3>>(out, "dsmc 3D hard-sphere viscoelastic free", NoThermostat<3>{},
                                          ViscoelasticRestitution(0.3));
  dsmc_case<3, dsmc::MaxwellKernel<3>>(out, "dsmc 3D maxwell constant white-noise", WhiteNoise<3>(noise()),
                                       ConstantRestitution(0.85));
}

}  // namespace haff::md::isa_probe
