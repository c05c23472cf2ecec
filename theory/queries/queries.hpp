#pragma once
// The kinetic-theory predictions behind `haff theory <subcommand> --json` (steady, haff, ode, vacf,
// a2, stability, table, structure, rough, viscoelastic, shear),
// each as the JSON object that the command prints. The command line and the Python module
// (python/) both call these, so the keys and numbers of the two can never differ.
//
// Every function validates its inputs first and throws std::invalid_argument naming the bad
// parameter (by its option name, e.g. "--model").

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "theory/heating.hpp"
#include "theory/rough_spheres.hpp"
#include "theory/sonine.hpp"
#include "theory/statics.hpp"

namespace haff::theory::queries {

// The gas and thermostat every prediction starts from; defaults are the seed paper's (d = 3,
// n = 0.02, A = 0.001, N = 500000, sigma = m = 1, uniform kick of variance 1/12).
struct GasInputs {
  int d = 3;
  double n = 0.02;
  double sigma = 1.0;
  double mass = 1.0;
  double A = 0.001;
  long long N = 500000;
  double noise_variance = uniform_kick_variance;
  std::string sonine = "linear";  // none, linear, nonlinear

  [[nodiscard]] Gas gas() const;  // validated
  [[nodiscard]] WhiteNoiseHeating heating() const;
  [[nodiscard]] SonineApproximation approximation() const;
  // The "inputs" object every result carries.
  [[nodiscard]] nlohmann::json inputs() const;
};

// Heated steady state: Ts, a2, relaxation rates, collision statistics.
nlohmann::json steady(const GasInputs& in, double r);

// Sonine coefficient a2 of the HCS and of the white-noise state, linear and nonlinear, per r.
nlohmann::json a2(int d, const std::vector<double>& r);

// Sampling points of a temperature history: collision times `tau`, or real times `t` when
// `tau` is empty.
struct TimeGrid {
  std::vector<double> tau;
  std::vector<double> t;
};

// The temperature ODE (CVODE): T, t and a2 along tau (or tau, T, a2 along t); a2_evolution is
// "constant" or "relaxing" (from a2_initial).
nlohmann::json ode(const GasInputs& in, double r, double T0, const TimeGrid& grid,
                   const std::string& a2_evolution = "constant", double a2_initial = 0.0);

// Haff's law of free cooling (closed forms) in t and tau; only the gas part of `in` is used.
nlohmann::json haff(const GasInputs& in, double r, double T0, const TimeGrid& grid);

// Velocity autocorrelation C(tau_w, tau): decay rates and curves. model: hard-sphere (or
// hard-spheres) or maxwell; closure: standard, modified or none.
nlohmann::json vacf(const GasInputs& in, double r, double T0, const std::string& model, const std::string& closure,
                    const std::vector<double>& tau_w, const std::vector<double>& tau);

// Linear stability of the homogeneous cooling state; with a box edge L > 0 also the box's fate.
nlohmann::json stability(const GasInputs& in, double r, std::optional<double> L = std::nullopt);

// The paper's numbers for several r: Ts, a2 (thermostat and HCS), gamma, L_c, for the box edge L
// (default (N/n)^(1/d)).
nlohmann::json table(const GasInputs& in, const std::vector<double>& r, std::optional<double> L = std::nullopt);

// The wave numbers of `structure`: the box's with |n|^2 <= n2_max, then `extra` log-spaced ones up
// to k_max (1/sigma).
struct WaveNumbers {
  int n2_max = 9;
  int extra = 16;
  double k_max = 4.0 * 3.14159265358979323846;
};
// Structure factors of the heated gas (linear fluctuating hydrodynamics), correlation lengths, and
// for r < 1 the free-cooling S_perp(k_min, tau)/T at the collision times `tau`.
nlohmann::json structure(const GasInputs& in, double r, const WaveNumbers& waves, const std::vector<double>& tau);

// The curves of `rough`: T_tr and T_rot from (T0, T_rot0) at the collision times `tau`, heated by
// the white noise of `in` or freely cooling.
struct RoughCurves {
  double T0 = 1.0;
  double T_rot0 = 0.0;
  std::vector<double> tau;
  bool heated = false;
};
// Rough spheres (normal r, tangential beta, inertia q; p.d is taken from in.d): cooling-state
// ratios and rates, the heated state, and the curves.
nlohmann::json rough(const GasInputs& in, RoughParameters p, const RoughCurves& curves);

struct ViscoelasticInputs {
  double b = 0.0;  // material constant: r = R(b v_n^(1/5))
  double T0 = 1.0;
  double a2_initial = 0.0;
  std::string law = "exact";  // exact or series
};
// The default times of `viscoelastic`: 0, then per_decade log-spaced times from t_min to t_max.
std::vector<double> log_times(double t_min = 0.1, double t_max = 1e8, int per_decade = 4);
// Viscoelastic spheres: T(t), a2(t), tau(t), the late exponent, the leading-order law and, heated,
// the steady state.
nlohmann::json viscoelastic(const GasInputs& in, const ViscoelasticInputs& v, const std::vector<double>& times);

// Steady uniform shear flow (theory/shear.hpp). model: grad, grad-nonlinear or bgk;
// density_model: enskog, chi or boltzmann. With a shear rate a also the steady temperature and its
// dimensional rates ("steady"); with a and T the Navier-Stokes viscous heating at T
// ("viscous_heating", the elastic-limit check at r = 1). Only the gas part of GasInputs is used.
struct ShearOptions {
  std::string model = "grad";
  std::string density_model = "enskog";
  std::optional<double> a;
  std::optional<double> T;
};
nlohmann::json shear(const GasInputs& in, double r, const ShearOptions& options = {});

}  // namespace haff::theory::queries
