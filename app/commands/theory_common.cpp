#include "app/commands/theory_common.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "md/config/load.hpp"

namespace haff::app::theory_cli {

void add_common_options(CLI::App& cmd, CommonOptions& o, bool heating) {
  o.options["d"] = cmd.add_option("--d", o.d, "Dimension (2 or 3)")->capture_default_str();
  o.options["n"] = cmd.add_option("--n", o.n, "Number density N/V in sigma^-d")->capture_default_str();
  o.options["sigma"] = cmd.add_option("--sigma", o.sigma, "Particle diameter")->capture_default_str();
  o.options["mass"] = cmd.add_option("--mass", o.mass, "Particle mass")->capture_default_str();
  cmd.add_option("--sonine", o.sonine, "Sonine correction: none, linear (van Noije-Ernst), nonlinear (a2^2 kept)")
      ->capture_default_str();
  cmd.add_flag("--json", o.json, "Print one JSON object");
  cmd.add_option("--config", o.config,
                 "Run configuration (TOML, as for haff run): the gas, thermostat, r and T0 of the run, for every "
                 "option not given")
      ->check(CLI::ExistingFile);
  if (heating) {
    o.options["A"] = cmd.add_option("--A", o.A, "Noise amplitude A of the kick v += sqrt(A dt) xi (0: free cooling)")
                         ->capture_default_str();
    o.options["N"] =
        cmd.add_option("--N", o.N, "Number of particles (centre-of-mass factor 1 - 1/N; 0: thermodynamic limit)")
            ->capture_default_str();
    o.options["noise_variance"] = cmd.add_option("--noise-variance", o.noise_variance,
                                                 "Variance of xi per component (1/12: uniform on [-1/2,1/2])")
                                      ->capture_default_str();
  }
  // Once this subcommand's options are parsed, and before its callback: the run's values for
  // the options not given.
  cmd.parse_complete_callback([&o] {
    if (o.config.empty()) return;
    const auto loaded = haff::md::config::load_file(o.config);
    o.run = haff::validation::run_theory_parameters(loaded.config);
    const auto& g = o.run->gas;
    // A parameter the subcommand does not take (A and N of `haff theory haff`) keeps its default.
    auto unset = [&o](const char* name) {
      const auto it = o.options.find(name);
      return it != o.options.end() && it->second->count() == 0;
    };
    if (unset("d")) o.d = g.d;
    if (unset("n")) o.n = g.n;
    if (unset("sigma")) o.sigma = g.sigma;
    if (unset("mass")) o.mass = g.mass;
    if (unset("A")) o.A = g.A;
    if (unset("N")) o.N = g.N;
    if (unset("noise_variance")) o.noise_variance = g.noise_variance;
  });
}

std::optional<double> run_box_edge(const CommonOptions& o) {
  if (!o.run || o.run->box.empty()) return std::nullopt;
  return *std::max_element(o.run->box.begin(), o.run->box.end());
}

double given_or_run(const CLI::Option* option, double value, std::optional<double> from_run,
                    std::optional<double> fallback, const std::string& name) {
  if (option != nullptr && option->count() > 0) return value;
  if (from_run) return *from_run;
  if (fallback) return *fallback;
  throw std::invalid_argument(fmt::format("{} is required (or --config FILE, a run configuration that sets it)", name));
}

namespace {
double parse_double(const std::string& s, const std::string& option) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != s.size() || !std::isfinite(v))
    throw std::invalid_argument(fmt::format("{}: '{}' is not a number", option, s));
  return v;
}
}  // namespace

std::vector<double> parse_number_list(const std::string& text, const std::string& option) {
  std::vector<double> out;
  std::stringstream items(text);
  std::string item;
  while (std::getline(items, item, ',')) {
    if (item.empty()) throw std::invalid_argument(fmt::format("{}: empty entry in '{}'", option, text));
    if (item.find(':') == std::string::npos) {
      out.push_back(parse_double(item, option));
      continue;
    }
    std::vector<std::string> parts;
    std::stringstream range(item);
    std::string part;
    while (std::getline(range, part, ':')) parts.push_back(part);
    if (parts.size() != 3)
      throw std::invalid_argument(fmt::format("{}: range '{}' must be start:stop:step", option, item));
    const double start = parse_double(parts[0], option);
    const double stop = parse_double(parts[1], option);
    const double step = parse_double(parts[2], option);
    if (!(step > 0.0)) throw std::invalid_argument(fmt::format("{}: range '{}' needs a step > 0", option, item));
    if (stop < start) throw std::invalid_argument(fmt::format("{}: range '{}' has stop < start", option, item));
    const double span = (stop - start) / step;
    const auto count = static_cast<long long>(std::floor(span + 1e-9));
    if (count > 10'000'000)
      throw std::invalid_argument(fmt::format("{}: range '{}' has too many points", option, item));
    for (long long i = 0; i <= count; ++i) out.push_back(start + static_cast<double>(i) * step);
    // Land exactly on stop when it is on the grid (avoid 999.9999999 for 0:1000:0.1).
    if (std::abs(span - static_cast<double>(count)) < 1e-9) out.back() = stop;
  }
  if (out.empty()) throw std::invalid_argument(fmt::format("{}: no numbers given", option));
  return out;
}

void emit(bool json, const nlohmann::json& object, const std::string& table) {
  if (json)
    std::cout << object.dump() << '\n';
  else
    std::cout << table;
}

}  // namespace haff::app::theory_cli
