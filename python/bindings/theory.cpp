// haff.theory: the JSON objects of theory/queries (what `haff theory ... --json` prints), handed
// to Python as JSON text, which python/haff/theory.py parses. The gas and thermostat come as a
// dict of the keys of theory::queries::GasInputs; a missing key keeps the command line's default.
#include <optional>
#include <stdexcept>

#include <pybind11/stl.h>

#include "python/bindings/bindings.hpp"
#include "python/bindings/config.hpp"
#include "theory/queries/mixture.hpp"
#include "theory/queries/queries.hpp"
#include "validation/run_theory.hpp"

namespace py = pybind11;

namespace haff::python {

namespace {

namespace q = haff::theory::queries;

q::GasInputs gas_inputs(const py::dict& given) {
  q::GasInputs in;
  for (const auto& [key, value] : given) {
    const auto k = key.cast<std::string>();
    if (k == "d")
      in.d = value.cast<int>();
    else if (k == "n")
      in.n = value.cast<double>();
    else if (k == "sigma")
      in.sigma = value.cast<double>();
    else if (k == "mass")
      in.mass = value.cast<double>();
    else if (k == "A")
      in.A = value.cast<double>();
    else if (k == "N")
      in.N = value.cast<long long>();
    else if (k == "noise_variance")
      in.noise_variance = value.cast<double>();
    else if (k == "sonine")
      in.sonine = value.cast<std::string>();
    else
      throw std::invalid_argument("unknown gas parameter '" + k +
                                  "': use d, n, sigma, mass, A, N, noise_variance, sonine");
  }
  return in;
}

// The inputs of `haff theory mixture` by their Python names (the options without "--", with "_"
// for "-"); a missing key keeps the command line's default.
q::MixtureInputs mixture_inputs(const py::dict& given) {
  q::MixtureInputs in;
  for (const auto& [key, value] : given) {
    const auto k = key.cast<std::string>();
    if (k == "d")
      in.d = value.cast<int>();
    else if (k == "n")
      in.n = value.cast<double>();
    else if (k == "mass_ratio")
      in.mass_ratio = value.cast<double>();
    else if (k == "size_ratio")
      in.size_ratio = value.cast<double>();
    else if (k == "x1")
      in.x1 = value.cast<double>();
    else if (k == "r")
      in.r = value.cast<double>();
    else if (k == "r11")
      in.r11 = value.cast<double>();
    else if (k == "r22")
      in.r22 = value.cast<double>();
    else if (k == "r12")
      in.r12 = value.cast<double>();
    else if (k == "mass")
      in.mass = value.cast<double>();
    else if (k == "sigma")
      in.sigma = value.cast<double>();
    else if (k == "A")
      in.A = value.cast<double>();
    else if (k == "N")
      in.N = value.cast<long long>();
    else if (k == "noise_variance")
      in.noise_variance = value.cast<double>();
    else if (k == "force_reference_mass")
      in.force_reference_mass = value.cast<double>();
    else
      throw std::invalid_argument("unknown mixture parameter '" + k +
                                  "': use d, n, mass_ratio, size_ratio, x1, r, r11, r22, r12, mass, sigma, A, N, "
                                  "noise_variance, force_reference_mass");
  }
  return in;
}

std::string text(const nlohmann::json& j) {
  return j.dump();
}

// What a run configuration fixes for the theory (validation/run_theory.hpp), as JSON: the keys of
// the gas dict, r, T0, the box and the rule's own parameters (null when the rule has none).
nlohmann::json run_parameters(const Config& config) {
  const auto p = validation::run_theory_parameters(config.resolved());
  auto optional = [](const std::optional<double>& x) { return x ? nlohmann::json(*x) : nlohmann::json(nullptr); };
  nlohmann::json gas = p.gas.inputs();
  gas.erase("sonine");  // not a property of the run: the approximation stays the caller's choice
  return {{"gas", gas},         {"r", p.r},          {"T0", p.T0},
          {"box", p.box},       {"rule", p.rule},    {"beta", optional(p.beta)},
          {"q", optional(p.q)}, {"b", optional(p.b)}};
}

}  // namespace

void bind_theory(py::module_& m) {
  m.def("theory_defaults", [] { return text(q::GasInputs{}.inputs()); });
  m.def(
      "theory_steady", [](const py::dict& gas, double r) { return text(q::steady(gas_inputs(gas), r)); },
      py::arg("gas"), py::arg("r"));
  m.def(
      "theory_a2", [](int d, const std::vector<double>& r) { return text(q::a2(d, r)); }, py::arg("d"), py::arg("r"));
  m.def(
      "theory_ode",
      [](const py::dict& gas, double r, double T0, const std::vector<double>& tau, const std::vector<double>& t,
         const std::string& a2_evolution, double a2_initial) {
        return text(q::ode(gas_inputs(gas), r, T0, {tau, t}, a2_evolution, a2_initial));
      },
      py::arg("gas"), py::arg("r"), py::arg("T0"), py::arg("tau"), py::arg("t"), py::arg("a2_evolution"),
      py::arg("a2_initial"));
  m.def(
      "theory_haff",
      [](const py::dict& gas, double r, double T0, const std::vector<double>& tau, const std::vector<double>& t) {
        return text(q::haff(gas_inputs(gas), r, T0, {tau, t}));
      },
      py::arg("gas"), py::arg("r"), py::arg("T0"), py::arg("tau"), py::arg("t"));
  m.def(
      "theory_vacf",
      [](const py::dict& gas, double r, double T0, const std::string& model, const std::string& closure,
         const std::vector<double>& tau_w,
         const std::vector<double>& tau) { return text(q::vacf(gas_inputs(gas), r, T0, model, closure, tau_w, tau)); },
      py::arg("gas"), py::arg("r"), py::arg("T0"), py::arg("model"), py::arg("closure"), py::arg("tau_w"),
      py::arg("tau"));
  m.def(
      "theory_run_parameters", [](const Config& config) { return text(run_parameters(config)); }, py::arg("config"));
  m.def(
      "theory_table",
      [](const py::dict& gas, const std::vector<double>& r, std::optional<double> L) {
        return text(q::table(gas_inputs(gas), r, L));
      },
      py::arg("gas"), py::arg("r"), py::arg("L") = py::none());
  m.def(
      "theory_structure",
      [](const py::dict& gas, double r, int n2_max, int extra, double k_max, const std::vector<double>& tau) {
        return text(q::structure(gas_inputs(gas), r, {n2_max, extra, k_max}, tau));
      },
      py::arg("gas"), py::arg("r"), py::arg("n2_max"), py::arg("extra"), py::arg("k_max"), py::arg("tau"));
  m.def(
      "theory_rough",
      [](const py::dict& gas, double r, double beta, double q_inertia, double T0, double T_rot0,
         const std::vector<double>& tau, bool heated) {
        haff::theory::RoughParameters p;
        p.r = r;
        p.beta = beta;
        p.q = q_inertia;
        return text(q::rough(gas_inputs(gas), p, {T0, T_rot0, tau, heated}));
      },
      py::arg("gas"), py::arg("r"), py::arg("beta"), py::arg("q"), py::arg("T0"), py::arg("T_rot0"), py::arg("tau"),
      py::arg("heated"));
  m.def(
      "theory_viscoelastic",
      [](const py::dict& gas, double b, double T0, double a2_initial, const std::string& law,
         const std::vector<double>& t) {
        return text(q::viscoelastic(gas_inputs(gas), {b, T0, a2_initial, law}, t));
      },
      py::arg("gas"), py::arg("b"), py::arg("T0"), py::arg("a2_initial"), py::arg("law"), py::arg("t"));
  m.def("theory_log_times", &q::log_times, py::arg("t_min"), py::arg("t_max"), py::arg("per_decade"));
  m.def(
      "theory_shear",
      [](const py::dict& gas, double r, const std::string& model, const std::string& density_model,
         std::optional<double> a, std::optional<double> T) {
        return text(q::shear(gas_inputs(gas), r, {model, density_model, a, T}));
      },
      py::arg("gas"), py::arg("r"), py::arg("model"), py::arg("density_model"), py::arg("a") = py::none(),
      py::arg("T") = py::none());
  m.def(
      "theory_stability",
      [](const py::dict& gas, double r, std::optional<double> L) { return text(q::stability(gas_inputs(gas), r, L)); },
      py::arg("gas"), py::arg("r"), py::arg("L") = py::none());
  m.def(
      "theory_mixture", [](const py::dict& inputs) { return text(q::mixture(mixture_inputs(inputs))); },
      py::arg("inputs"));
}

}  // namespace haff::python
