#pragma once
// Rough spheres (D = 3) and disks (D = 2): constant normal restitution r and constant tangential
// restitution beta in [-1, 1], after Huthmann & Zippelius, Phys. Rev. E 56, R6275 (1997) and
// Luding, Huthmann, McNamara & Zippelius, Phys. Rev. E 58, 3416 (1998).
//
// Each particle carries an angular velocity omega (3 components in 3D, the scalar spin about the
// normal of the plane in 2D) and the moment of inertia I = q m sigma^2 / 4 (q = 2/5: solid
// spheres). The rule keeps the spin as the surface speed w = sigma omega / 2, so that it needs
// neither sigma nor m and a particle's rotational energy is q m |w|^2 / 2.
//
// With n = r / |r| the unit vector from j to i, u = v_i - v_j and g = u + n x (w_i + w_j) the
// relative velocity of the two surfaces at the contact point, a collision maps
//   g.n -> -r g.n,  g_t -> -beta g_t  (g_t = g - (g.n) n).
// The impulse J on i (j receives -J) that does so, with eta = q (1 + beta) / (2 (1 + q)), is
//   J / m = -(1 + r)/2 (u.n) n - eta g_t,
// and both particles' spins change by the same torque, w_i, w_j += (eta / q) n x g_t. beta = -1
// (eta = 0) is the smooth sphere: the normal part is the engine's own impulse (paper Eq. (1)),
// computed in the same order, and nothing else changes, so trajectories equal those of
// ConstantRestitution bit for bit. r = beta = 1 conserves translational plus rotational energy;
// linear and angular momentum (orbital about any point plus I omega) are conserved for all r,
// beta (tests/md/rules/test_rough_spheres.cpp).

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "md/common/permute.hpp"
#include "md/common/state_arrays.hpp"
#include "md/common/vec.hpp"
#include "md/common/view.hpp"
#include "md/rules/collision_law.hpp"
#include "md/rules/rule.hpp"

namespace haff::md {

// production.beta, the tangential restitution (-1: smooth, which the elastic equilibration is, so
// that it conserves energy and leaves the spins at 0), and system.inertia_q, the moment of inertia
// I = q m sigma^2 / 4 (0.4: solid spheres).
inline constexpr ParameterKey tangential_restitution_key{"production.beta", Need::required, "0.4", -1.0, -1.0};
inline constexpr ParameterKey inertia_key{"system.inertia_q", Need::optional, "0.5", 0.4};

template <int D>
struct RoughSpheres {
  static_assert(D == 2 || D == 3);
  static constexpr const char* name = "rough";
  static constexpr bool reads_time = false;
  static constexpr std::array keys{restitution_key, tangential_restitution_key, inertia_key};
  // Spin components per particle.
  static constexpr int spin_components = D == 3 ? 3 : 1;

  double r = 1.0;
  double beta = -1.0;
  double q = 0.4;
  std::vector<double> w;  // per particle, spin_components each, memory order

  explicit RoughSpheres(double restitution = 1.0, double tangential_restitution = -1.0, double inertia_q = 0.4)
      : r(restitution), beta(tangential_restitution), q(inertia_q) {
    validate();
  }
  explicit RoughSpheres(const RuleParameters& p)
      : RoughSpheres(p[restitution_key], p[tangential_restitution_key], p[inertia_key]) {}
  void validate() const {
    check_restitution(r);
    if (!(beta >= -1.0 && beta <= 1.0))
      throw std::invalid_argument(fmt::format("the tangential restitution beta must lie in [-1, 1], got {}", beta));
    if (!(q > 0.0 && q <= 1.0))
      throw std::invalid_argument(
          fmt::format("the inertia factor q (I = q m sigma^2 / 4) must lie in (0, 1], got {}", q));
  }
  void set_restitution(double value) {
    r = value;
    validate();
  }
  void set_tangential_restitution(double value) {
    beta = value;
    validate();
  }
  void set_parameters(const RuleParameters& p) {
    r = p[restitution_key];
    beta = p[tangential_restitution_key];
    q = p[inertia_key];
    validate();
  }

  [[nodiscard]] double restitution(std::uint32_t, std::uint32_t, double, double) const { return r; }

  [[nodiscard]] ContactChange<D> contact(std::uint32_t i, std::uint32_t j, double, const Vec<D>& rij, double r2,
                                         double bn, Vec<D>& vi, Vec<D>& vj) {
    double* wi = &w[static_cast<std::size_t>(i) * spin_components];
    double* wj = &w[static_cast<std::size_t>(j) * spin_components];
    const double inv = 1.0 / std::sqrt(r2);
    Vec<D> n, u, g;
    for (int k = 0; k < D; ++k) {
      n[k] = rij[k] * inv;
      u[k] = vi[k] - vj[k];
    }
    // g = u + n x W, W = w_i + w_j; in 2D W is along the plane's normal: n x W = W (n_y, -n_x).
    if constexpr (D == 3) {
      const double W0 = wi[0] + wj[0], W1 = wi[1] + wj[1], W2 = wi[2] + wj[2];
      g[0] = u[0] + (n[1] * W2 - n[2] * W1);
      g[1] = u[1] + (n[2] * W0 - n[0] * W2);
      g[2] = u[2] + (n[0] * W1 - n[1] * W0);
    } else {
      const double W = wi[0] + wj[0];
      g[0] = u[0] + n[1] * W;
      g[1] = u[1] - n[0] * W;
    }
    const double gn = dot<D>(g, n);
    Vec<D> gt;
    for (int k = 0; k < D; ++k) gt[k] = g[k] - gn * n[k];

    ContactChange<D> c;
    c.restitution = r;
    // The normal part is the collision law's (md/rules/collision_law.hpp).
    c.f = normal_impulse_factor(r, bn, r2);
    apply_normal_impulse<D>(c.f, rij, vi, vj);
    const double eta = q * (1.0 + beta) / (2.0 * (1.0 + q));
    for (int k = 0; k < D; ++k) {
      c.tangential[k] = -eta * gt[k];
      vi[k] += c.tangential[k];
      vj[k] -= c.tangential[k];
    }
    // Translational energy of the relative motion m |u|^2 / 4 loses m eta (u.g_t - eta |g_t|^2).
    c.tangential_loss = eta * (dot<D>(u, gt) - eta * norm2<D>(gt));
    const double s = eta / q;
    if constexpr (D == 3) {
      const double t0 = s * (n[1] * gt[2] - n[2] * gt[1]);
      const double t1 = s * (n[2] * gt[0] - n[0] * gt[2]);
      const double t2 = s * (n[0] * gt[1] - n[1] * gt[0]);
      wi[0] += t0;
      wi[1] += t1;
      wi[2] += t2;
      wj[0] += t0;
      wj[1] += t1;
      wj[2] += t2;
    } else {
      const double t = s * (n[0] * gt[1] - n[1] * gt[0]);
      wi[0] += t;
      wj[0] += t;
    }
    return c;
  }

  void on_collision(std::uint32_t, std::uint32_t, double) {}
  void resize(std::size_t n) { w.assign(n * spin_components, 0.0); }
  void shift_time(double) {}
  void permute(const std::vector<std::uint32_t>& new_to_old) { permute_in_place(w, new_to_old, spin_components); }
  void save(StateArrays& s) const {
    s.put_scalar("rule/r", r);
    s.put_scalar("rule/beta", beta);
    s.put_scalar("rule/inertia_q", q);
    s.put("rule/spin", w, spin_components);
  }
  void load(const StateArrays& s, std::size_t n) {
    r = s.scalar<double>("rule/r");
    beta = s.scalar<double>("rule/beta");
    q = s.scalar<double>("rule/inertia_q");
    validate();
    w = s.get<double>("rule/spin", n, spin_components);
  }

  // Hint that particle i's spin is needed soon (the DSMC solver draws its pairs ahead of use).
  void prefetch(std::uint32_t i) const { __builtin_prefetch(&w[static_cast<std::size_t>(i) * spin_components], 1); }

  // For observers (md/common/view.hpp).
  [[nodiscard]] SpinArray spins() const { return SpinArray{w.data(), spin_components, q}; }
};

}  // namespace haff::md
