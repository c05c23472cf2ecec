#pragma once
// Uniform shear flow in DSMC (md/dsmc/simulation.hpp): the homogeneous Boltzmann-Enskog equation in
// the peculiar velocities V = v - u(y), u_x = a y, is
//     d_t f - a V_y d f / d V_x = J[f, f],
// so between collisions every particle streams linearly, V_x(t) = V_x(t0) - a (t - t0) V_y(t0),
// the other components fixed [Garzo & Santos, Kinetic Theory of Gases in Shear Flows, Kluwer
// 2003, ch. 2; docs/theory.md section 15].
//
// Exactly, without a time step: the records hold w = V(t0) at a common reference time t0, which
// collisions leave alone, and V(t) = A(s) w with A(s) = I - s e_x e_y^T and the strain
// s = a (t - t0). A collision at time t maps both partners to V(t), applies the rule there and maps
// them back, w = A(s)^-1 V = V + s V_y e_x. The pair rate ~ |g(t)| = |A(s) g_w| <= ||A(s)|| |g_w|
// is bounded by kappa |g_w|, kappa = ||A(s_max)||_2 = (s_max + sqrt(s_max^2 + 4))/2, as long as
// s <= s_max: the candidates of the unsheared majorant scheme (which bounds |g_w|) come kappa times
// faster and a candidate accepted there is accepted again with probability |g(t)|/(kappa |g_w|)
// (thinning of a time-dependent rate below a constant bound, exact). Every s_max/a in time the
// records are brought to V (t0 moves up, a "rebase"), the majorant is refreshed and the Poisson
// process restarts at the new rate (exact by memorylessness). s_max = 1/4 costs kappa = 1.133
// candidates per candidate and one pass over the particles per quarter strain.

#include <cmath>
#include <limits>

#include "md/common/vec.hpp"

namespace haff::md::dsmc {

struct ShearStreaming {
  // Largest strain between two rebases.
  static constexpr double max_strain = 0.25;

  double rate = 0.0;                                        // a; 0: no shear
  double base = 0.0;                                        // t0, the time of the records' w
  double window = std::numeric_limits<double>::infinity();  // s_max / a
  double bound = 1.0;                                       // kappa (1 without shear)

  [[nodiscard]] bool on() const { return rate > 0.0; }
  [[nodiscard]] double strain(double t) const { return rate * (t - base); }
  [[nodiscard]] double next_rebase() const { return base + window; }

  void start(double a, double t) {
    rate = a;
    base = t;
    window = max_strain / a;
    // The strain at base + window rounds to s_max within a few ulps: the margin covers it.
    bound = norm_bound(max_strain * (1.0 + 1e-9));
  }

  // ||A(s)||_2 = (|s| + sqrt(s^2 + 4)) / 2, the largest singular value of [[1, -s], [0, 1]].
  [[nodiscard]] static double norm_bound(double s) { return 0.5 * (std::abs(s) + std::sqrt(s * s + 4.0)); }
  // w -> V(t) and back.
  template <int D>
  static void stream(Vec<D>& v, double s) {
    v[0] -= s * v[1];
  }
  template <int D>
  static void unstream(Vec<D>& v, double s) {
    v[0] += s * v[1];
  }
};

}  // namespace haff::md::dsmc
