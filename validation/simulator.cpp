#include "validation/simulator.hpp"

#include <filesystem>
#include <stdexcept>

#include <fmt/format.h>

#include "md/config/serialise.hpp"
#include "md/io/h5md.hpp"
#include "md/run/engine_types.hpp"
#include "md/run/ensemble.hpp"

namespace haff::validation {

namespace capability {

std::string thermostat(std::string_view name) {
  return "thermostat." + std::string(name);
}

std::set<std::string> thermostats() {
  std::set<std::string> out;
  md::for_each_type<md::Thermostats<3>>([&]<std::size_t, class T>() {
    if (T::has_global_actions || T::has_particle_events) out.insert(thermostat(T::name));
  });
  return out;
}

std::set<std::string> all() {
  auto out = thermostats();
  out.insert(edmd);
  out.insert(dsmc);
  return out;
}

}  // namespace capability

std::vector<std::string> Simulator::missing(const std::vector<std::string>& required) const {
  std::vector<std::string> out;
  for (const auto& r : required)
    if (!capabilities.count(r)) out.push_back(r);
  return out;
}

Simulator solver_simulator(EnsembleProgressReport progress) {
  Simulator s;
  s.name = "haff";
  s.description =
      "the solver system.solver names, ensembles through the run driver (md/run/ensemble.hpp): event-driven "
      "molecular dynamics of inelastic hard spheres/disks (md/edmd/engine.hpp) or DSMC of the homogeneous "
      "Boltzmann-Enskog equation (md/dsmc/)";
  s.capabilities = capability::all();
  s.simulate = [progress](const md::config::RunConfig& c) {
    md::run::RunOptions options;
    options.progress = progress;
    return md::run::run_ensemble(c, options).results;
  };
  s.unavailable = [](const md::config::RunConfig& c) -> std::optional<std::string> {
    try {
      md::run::check_available(c);
      return std::nullopt;
    } catch (const md::run::Unavailable& e) {
      return std::string(e.what());
    }
  };
  return s;
}

namespace {
md::config::RunConfig comparable(md::config::RunConfig c) {
  c.output = {};
  c.checkpoint = {};
  c.ensemble.threads = 1;
  return c;
}
}  // namespace

Simulator stored_results_simulator(const std::string& directory, std::set<std::string> capabilities) {
  Simulator s;
  s.name = "stored results";
  s.description = fmt::format("H5MD result files read from {}", directory);
  s.capabilities = std::move(capabilities);
  s.simulate = [directory](const md::config::RunConfig& c) {
    const auto path = std::filesystem::path(directory) / std::filesystem::path(c.output.path).filename();
    if (!std::filesystem::exists(path))
      throw std::runtime_error(fmt::format("no stored result {} for this scenario", path.string()));
    md::io::StoredRun run = md::io::read_run(path);
    if (!(comparable(run.config) == comparable(c)))
      throw std::runtime_error(fmt::format(
          "{} was produced by another configuration than this scenario's tier asks for:\nstored:\n{}\nasked:\n{}",
          path.string(), md::config::to_toml(comparable(run.config)), md::config::to_toml(comparable(c))));
    return run.results;
  };
  return s;
}

}  // namespace haff::validation
