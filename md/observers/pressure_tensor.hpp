#pragma once
// The pressure tensor of the hard-sphere gas at each sample point [Irving & Kirkwood, J. Chem.
// Phys. 18, 817 (1950); M. P. Allen and D. J. Tildesley, Computer Simulation of Liquids, OUP 1987,
// sec. 2.4]:
//   P_ab = (m / V) sum_i c_ia c_ib  +  (1 / (V (t - t_prev))) sum_collisions r_ij,a J_i,b,
// c = v - V_cm the velocities in the centre-of-mass frame (in a sheared DSMC run the peculiar
// velocities, md/dsmc/shear_streaming.hpp), at the sample; J_i the impulse on i and r_ij = x_i - x_j
// at contact, over the interval since the previous sample of the grid (the first: since production
// began; NaN when no time elapsed). tr P / d is the pressure of observables/pressure (whose kinetic
// part is a time average). Smooth spheres give a symmetric collisional part; rough spheres' tangential
// impulses may add an antisymmetric one. Values row-major, [a][b].
//
// The kinetic part alone (collisional = false) is pressure_tensor_kinetic: the whole momentum flux of
// DSMC's homogeneous Boltzmann-Enskog equation, whose collisions exchange momentum at one point (the
// collisional part DSMC reports is that of its collisions' contact vectors, without the shear
// displacement of the partners; docs/dsmc.md).

#include <string>
#include <vector>

#include "md/observers/centre_of_mass.hpp"
#include "md/observers/one_time_recorder.hpp"

namespace haff::md {

template <int D>
class PressureTensorRecorder final : public OneTimeRecorder<D> {
 public:
  PressureTensorRecorder(Clock clock, std::vector<double> points, bool collisional)
      : OneTimeRecorder<D>(clock, std::move(points), D * D), collisional_(collisional) {}

  [[nodiscard]] bool wants_collisions() const override { return collisional_; }
  void start(const View<D>& view) override {
    started_ = true;
    previous_ = view.time();
    virial_.assign(D * D, 0.0);
  }
  void on_collision(const CollisionEvent<D>& c) override {
    for (int a = 0; a < D; ++a)
      for (int b = 0; b < D; ++b) virial_[D * a + b] += c.separation[a] * c.impulse[b];
  }

 protected:
  void measure(const View<D>& view, double* out) override {
    const double volume = view.box().volume();
    const Vec<D> V = mean_velocity(view);
    double k[D * D] = {};
    for (std::size_t i = 0; i < view.size(); ++i) {
      const Vec<D> c = relative_velocity(view, i, V);
      for (int a = 0; a < D; ++a)
        for (int b = 0; b < D; ++b) k[D * a + b] += c[a] * c[b];
    }
    for (int ab = 0; ab < D * D; ++ab) out[ab] = view.mass() * k[ab] / volume;
    if (collisional_) {
      if (!started_) throw std::logic_error("pressure tensor recorder: a sample before start()");
      const double span = view.time() - previous_;
      for (int ab = 0; ab < D * D; ++ab) {
        out[ab] = span > 0.0 ? out[ab] + virial_[ab] / (volume * span) : not_sampled;
        virial_[ab] = 0.0;
      }
      previous_ = view.time();
    }
  }
  void save_extra(StateArrays& s, const std::string& prefix) const override {
    if (!collisional_) return;
    std::vector<double> a{started_ ? 1.0 : 0.0, previous_};
    a.insert(a.end(), virial_.begin(), virial_.end());
    s.put(prefix + "/accumulators", std::move(a));
  }
  void load_extra(const StateArrays& s, const std::string& prefix) override {
    if (!collisional_) return;
    const auto& a = s.get<double>(prefix + "/accumulators", 2 + D * D);
    started_ = a[0] != 0.0;
    previous_ = a[1];
    virial_.assign(a.begin() + 2, a.end());
  }

 private:
  bool collisional_;
  bool started_ = false;
  double previous_ = 0.0;                                         // time of the previous sample
  std::vector<double> virial_ = std::vector<double>(D * D, 0.0);  // sum of r_a J_b since then
};

}  // namespace haff::md
