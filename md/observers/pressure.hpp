#pragma once
// The pressure of the hard-sphere gas over each sampling interval [t_prev, t], the kinetic part
// plus the collisional (virial) part [M. P. Allen and D. J. Tildesley, Computer Simulation of
// Liquids, OUP 1987, sec. 2.4 and 3.6.2]:
//   p = n <T> + (1 / (d V (t - t_prev))) sum_collisions J_i . r_ij,
// n = N/V, <T> the time average of the centre-of-mass temperature over the interval, J_i the
// impulse on i and r_ij = x_i - x_j at contact (each collision once). Values per sample:
//   [0] p, [1] the kinetic part n <T>, [2] the collisional part, [3] Z = p / (n <T>),
// the compressibility factor; Enskog's equation of state for the (inelastic) hard-sphere gas is
// Z = 1 + 2^(d-2) (1 + r) phi chi(phi) [e.g. Brilliantov & Poeschel, Kinetic Theory of Granular
// Gases, OUP 2004, ch. 6], tested in tests/md/observers/.
//
// <T> is exact without a thermostat: T changes only at collisions, each lowering the
// centre-of-mass kinetic energy by the energy it dissipates, which the per-collision hook
// reports, so T(t) is integrated piecewise. Energy that reaches the gas between collisions (a
// thermostat's kicks) is not seen by the hook; it is found at the next sample as the difference
// between the measured T and the integrated one and taken to have entered at a constant rate over
// the interval (exact on average for white-noise driving at a fixed rate). The first sample of a
// grid measures from the start of production; a sample with no time elapsed (tau = 0) is NaN.

#include <stdexcept>
#include <string>
#include <vector>

#include "md/observers/centre_of_mass.hpp"
#include "md/observers/one_time_recorder.hpp"

namespace haff::md {

template <int D>
class PressureRecorder final : public OneTimeRecorder<D> {
 public:
  static constexpr std::size_t values = 4;
  PressureRecorder(Clock clock, std::vector<double> points) : OneTimeRecorder<D>(clock, std::move(points), values) {}

  [[nodiscard]] bool wants_collisions() const override { return true; }
  void start(const View<D>& view) override {
    started_ = true;
    n_ = view.size();
    previous_ = last_event_ = view.time();
    temperature_ = temperature_of(view);
  }
  void on_collision(const CollisionEvent<D>& c) override {
    if (!started_) throw std::logic_error("pressure recorder: a collision before start()");
    virial_ += dot<D>(c.impulse, c.separation);
    integral_ += temperature_ * (c.t - last_event_);
    last_event_ = c.t;
    temperature_ -= 2.0 * c.energy_loss / (D * static_cast<double>(n_));
  }

 protected:
  void measure(const View<D>& view, double* out) override {
    if (!started_) throw std::logic_error("pressure recorder: a sample before start()");
    const double t = view.time();
    const double measured = temperature_of(view);
    const double span = t - previous_;
    if (span > 0.0) {
      integral_ += temperature_ * (t - last_event_);
      integral_ += 0.5 * (measured - temperature_) * span;  // energy not seen by the hook
      const double volume = view.box().volume();
      const double kinetic = static_cast<double>(n_) / volume * integral_ / span;
      const double collisional = virial_ / (D * volume * span);
      out[0] = kinetic + collisional;
      out[1] = kinetic;
      out[2] = collisional;
      out[3] = (kinetic + collisional) / kinetic;
    } else {
      for (std::size_t k = 0; k < values; ++k) out[k] = not_sampled;
    }
    previous_ = t;
    last_event_ = t;
    temperature_ = measured;
    integral_ = 0.0;
    virial_ = 0.0;
  }
  void save_extra(StateArrays& s, const std::string& prefix) const override {
    s.put(prefix + "/accumulators", std::vector<double>{started_ ? 1.0 : 0.0, static_cast<double>(n_), previous_,
                                                        last_event_, temperature_, integral_, virial_});
  }
  void load_extra(const StateArrays& s, const std::string& prefix) override {
    const auto& a = s.get<double>(prefix + "/accumulators", 7);
    started_ = a[0] != 0.0;
    n_ = static_cast<std::size_t>(a[1]);
    previous_ = a[2];
    last_event_ = a[3];
    temperature_ = a[4];
    integral_ = a[5];
    virial_ = a[6];
  }

 private:
  static double temperature_of(const View<D>& view) {
    const Vec<D> V = mean_velocity(view);
    double s = 0.0;
    if (view.has_species()) {  // a mixture: sum_s x_s T_s
      for (std::size_t i = 0; i < view.size(); ++i) s += view.mass(i) * norm2<D>(relative_velocity(view, i, V));
      return s / (D * static_cast<double>(view.size()));
    }
    for (std::size_t i = 0; i < view.size(); ++i) s += norm2<D>(relative_velocity(view, i, V));
    return view.mass() * s / (D * static_cast<double>(view.size()));
  }

  bool started_ = false;
  std::size_t n_ = 0;
  double previous_ = 0.0;     // time of the previous sample
  double last_event_ = 0.0;   // time up to which T has been integrated
  double temperature_ = 0.0;  // T since last_event_, as integrated
  double integral_ = 0.0;     // integral of T dt since the previous sample
  double virial_ = 0.0;       // sum of J_i . r_ij since the previous sample
};

}  // namespace haff::md
