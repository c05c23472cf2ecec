#pragma once
// The reduced state of uniform shear flow (system.boundary = "lees-edwards", shear rate a; flow
// along x, gradient along y) at each sample point, in the units of the kinetic theory
// (docs/theory.md section 15; theory/shear.hpp):
//   [0] a*    = a / nu_0(T),
//   [1] eta*  = -P_xy / (a eta_0(T)), P_xy of pressure_tensor (kinetic + collisional),
//   [2] eta*_k = the same with the kinetic P_xy only (pressure_tensor_kinetic),
//   [3] zeta* = zeta / nu_0(T), zeta = (energy dissipated per unit time) / ((d/2) N T), over the
//       interval since the previous sample (the first: since production began),
// with T the temperature of the centre-of-mass (peculiar) velocities at the sample, n = N/V and the
// dilute elastic first-Sonine units (theory/closed_form/transport.hpp)
//   3D: eta_0 = (5/(16 sigma^2)) sqrt(m T/pi),  nu_0 = n T/eta_0 = (16/5) sqrt(pi) n sigma^2 sqrt(T/m);
//   2D: eta_0 = (1/(2 sigma)) sqrt(m T/pi),     nu_0 = 2 sqrt(pi) n sigma sqrt(T/m).
// Steady state: a P_xy = -(d/2) n T zeta exactly, i.e. a*^2 eta* = (d/2) zeta* (with the P_xy whose
// work heats the gas: the total in EDMD, the kinetic one in DSMC, md/observers/pressure_tensor.hpp).
// The interval values ([1] collisional part, [3]) are NaN when no time elapsed; eta* is NaN without
// shear (a = 0; the configuration refuses shear_state there).

#include <string>
#include <vector>

#include "md/observers/centre_of_mass.hpp"
#include "md/observers/one_time_recorder.hpp"
#include "theory/closed_form/transport.hpp"

namespace haff::md {

template <int D>
class ShearStateRecorder final : public OneTimeRecorder<D> {
 public:
  static constexpr std::size_t values = 4;
  ShearStateRecorder(Clock clock, std::vector<double> points, double shear_rate)
      : OneTimeRecorder<D>(clock, std::move(points), values), a_(shear_rate) {}

  [[nodiscard]] bool wants_collisions() const override { return true; }
  void start(const View<D>& view) override {
    started_ = true;
    previous_ = view.time();
    loss_ = view.counters().energy_loss;
    virial_xy_ = 0.0;
  }
  void on_collision(const CollisionEvent<D>& c) override { virial_xy_ += c.separation[0] * c.impulse[1]; }

 protected:
  void measure(const View<D>& view, double* out) override {
    if (!started_) throw std::logic_error("shear state recorder: a sample before start()");
    const auto N = static_cast<double>(view.size());
    const double volume = view.box().volume(), m = view.mass();
    const Vec<D> V = mean_velocity(view);
    double s2 = 0.0, sxy = 0.0;
    for (std::size_t i = 0; i < view.size(); ++i) {
      const Vec<D> c = relative_velocity(view, i, V);
      s2 += norm2<D>(c);
      sxy += c[0] * c[1];
    }
    const double T = m * s2 / (D * N);
    const double n = N / volume;
    const double eta0 = theory::closed_form::elastic_shear_viscosity(D, view.sigma(), m, T);
    const double nu0 = theory::closed_form::reference_collision_frequency(D, n, view.sigma(), m, T);
    const double kinetic_xy = m * sxy / volume;
    const double span = view.time() - previous_;
    const double loss = view.counters().energy_loss;
    out[0] = a_ / nu0;
    out[2] = a_ > 0.0 ? -kinetic_xy / (a_ * eta0) : not_sampled;
    if (span > 0.0) {
      out[1] = a_ > 0.0 ? -(kinetic_xy + virial_xy_ / (volume * span)) / (a_ * eta0) : not_sampled;
      out[3] = (loss - loss_) / span / (0.5 * D * N * T) / nu0;
    } else {
      out[1] = out[3] = not_sampled;
    }
    previous_ = view.time();
    loss_ = loss;
    virial_xy_ = 0.0;
  }
  void save_extra(StateArrays& s, const std::string& prefix) const override {
    s.put(prefix + "/accumulators", std::vector<double>{started_ ? 1.0 : 0.0, previous_, loss_, virial_xy_});
  }
  void load_extra(const StateArrays& s, const std::string& prefix) override {
    const auto& a = s.get<double>(prefix + "/accumulators", 4);
    started_ = a[0] != 0.0;
    previous_ = a[1];
    loss_ = a[2];
    virial_xy_ = a[3];
  }

 private:
  double a_;
  bool started_ = false;
  double previous_ = 0.0;   // time of the previous sample
  double loss_ = 0.0;       // counters().energy_loss then
  double virial_xy_ = 0.0;  // sum of r_x J_y since then
};

}  // namespace haff::md
