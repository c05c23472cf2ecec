#include <cmath>
#include <limits>

#include "theory/collision_frequency.hpp"
#include "theory/heating.hpp"
#include "theory/queries/queries.hpp"

namespace haff::theory::queries {

namespace {
// JSON has no NaN: an undefined value (the smooth limit's HCS ratio) is null.
nlohmann::json number_or_null(double x) {
  return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
}
}  // namespace

nlohmann::json rough(const GasInputs& in, RoughParameters p, const RoughCurves& curves) {
  p.d = in.d;
  const auto gas = in.gas();
  const RoughCoolingState hcs = rough_cooling_state(p);
  const RoughSonineState sonine = rough_sonine_cooling_state(p);
  const double H = heating_rate(in.heating(), gas.mass);
  const double ratio_heated = rough_heated_ratio(p);
  const double omega_1 = collision_frequency_unit_temperature(gas);
  const RoughHistory h = integrate_rough(p, gas, curves.T0, curves.T_rot0, curves.tau, curves.heated ? H : 0.0);
  nlohmann::json j = {
      {"T_rot_over_T_tr", number_or_null(hcs.ratio)},
      {"T_rot_over_T_tr_heated", ratio_heated},
      {"cooling_rate", hcs.cooling_rate},
      {"cooling_rate_t", hcs.cooling_rate * omega_1 * std::sqrt(curves.T0)},
      {"relaxation_rate", hcs.relaxation_rate},
      {"T_rot_over_T_tr_sonine", number_or_null(sonine.ratio)},
      {"a20_sonine", number_or_null(sonine.a20)},
      {"a02_sonine", number_or_null(sonine.a02)},
      {"a11_sonine", number_or_null(sonine.a11)},
      {"cooling_rate_sonine", sonine.cooling_rate},
      {"vacf_rate", rough_vacf_rate(p)},
      {"spin_autocorrelation_rate", rough_spin_autocorrelation_rate(p)},
      {"eta", tangential_coupling(p)},
      {"tau", h.tau},
      {"t", h.t},
      {"T_tr", h.T_tr},
      {"T_rot", h.T_rot},
      {"heated", curves.heated},
      {"r", p.r},
      {"beta", p.beta},
      {"q", p.q},
      {"inputs", in.inputs()},
  };
  double Ts = std::numeric_limits<double>::quiet_NaN();
  if (H > 0.0 && hcs.cooling_rate > 0.0) Ts = rough_heated_temperature(p, gas, H);
  j["T_tr_heated"] = number_or_null(Ts);
  j["T_rot_heated"] = number_or_null(Ts * ratio_heated);
  return j;
}

}  // namespace haff::theory::queries
