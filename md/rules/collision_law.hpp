#pragma once
// The collision law: what a collision does to the two velocities, written once for both event-
// driven schemes (md/edmd/engine.hpp, md/edmd/windows/) and the windowed scheme's brute-force
// reference. The rule (md/rules/rule.hpp) decides the restitution, or, as a ContactRule (rough
// spheres), applies the whole change; this law applies the paper's Eq. (1) otherwise and says in
// both cases what the collision did, for the counters and the observers.
//
// Paper Eq. (1), equal masses m, r = x_i - x_j at contact, n = r / |r|, e the restitution:
//   v_i' = v_i - (1 + e)/2 [(v_i - v_j).n] n,  v_j' = v_j + (1 + e)/2 [(v_i - v_j).n] n,
// i.e. v_i -= f r, v_j += f r with f = (1 + e)/2 (r.v_ij) / r^2, and the relative motion loses
// the kinetic energy m (1 - e^2) [(v_i - v_j).n]^2 / 4.
//
// Where mixtures go: with masses m_i, m_j each partner takes its own share of the impulse,
// f_i = m_j / (m_i + m_j) (1 + e) (r.v_ij) / r^2 and f_j = m_i / (m_i + m_j) (1 + e) (r.v_ij) / r^2
// (the 1/2 of normal_impulse_factor is that share for m_i = m_j), and m/4 in the loss becomes half
// the reduced mass m_i m_j / (2 (m_i + m_j)). A pair-dependent contact distance sigma_ij enters
// only through r (|r| = sigma_ij at contact): the law reads r, never sigma. The DSMC solver
// (md/dsmc/simulation_impl.hpp) samples the impact direction instead of a contact: its rough
// branch is this law's (the contact built from (g.n) n); its smooth branch applies Eq. (1) to
// (g.n) n directly, the same formula in an order of operations of its own, which its stored
// references keep.

#include <cmath>
#include <cstdint>

#include "md/common/vec.hpp"
#include "md/rules/rule.hpp"

namespace haff::md {

// f of Eq. (1): v_i -= f r, v_j += f r, for restitution e, bn = r.(v_i - v_j) and r2 = |r|^2.
[[nodiscard]] inline double normal_impulse_factor(double e, double bn, double r2) {
  return 0.5 * (1.0 + e) * bn / r2;
}

template <int D>
inline void apply_normal_impulse(double f, const Vec<D>& r, Vec<D>& vi, Vec<D>& vj) {
  for (int k = 0; k < D; ++k) {
    vi[k] -= f * r[k];
    vj[k] += f * r[k];
  }
}

// Kinetic energy the normal part of a collision removes: m (1 - e^2) (r.v_ij)^2 / (4 r^2).
[[nodiscard]] inline double normal_energy_loss(double mass, double e, double bn, double r2) {
  return 0.25 * mass * (1.0 - e * e) * bn * bn / r2;
}

// What one collision did.
template <int D>
struct CollisionOutcome {
  double restitution = 1.0;  // normal restitution applied
  double f = 0.0;            // the normal part: v_i -= f r, v_j += f r
  Vec<D> tangential{};       // rough particles: v_i += tangential, v_j -= tangential on top
  double loss = 0.0;         // translational kinetic energy removed (negative when spin turns into translation)
};

// The collision of particles i and j (memory indices) at time t, at an approaching contact:
// r = x_i - x_j (minimum image), r2 = |r|^2, bn = r.(v_i - v_j) < 0. Changes v_i and v_j (and the
// rule's own state), then tells the rule the collision happened.
template <int D, class Rule>
[[nodiscard]] inline CollisionOutcome<D> collide_pair(Rule& rule, std::uint32_t i, std::uint32_t j, double t,
                                                      const Vec<D>& r, double r2, double bn, Vec<D>& vi, Vec<D>& vj,
                                                      double mass) {
  CollisionOutcome<D> out;
  if constexpr (ContactRule<Rule, D>) {
    const ContactChange<D> c = rule.contact(i, j, t, r, r2, bn, vi, vj);
    out.restitution = c.restitution;
    out.f = c.f;
    out.tangential = c.tangential;
    out.loss = normal_energy_loss(mass, c.restitution, bn, r2) + mass * c.tangential_loss;
  } else {
    out.restitution = rule.restitution(i, j, t, bn / std::sqrt(r2));
    out.f = normal_impulse_factor(out.restitution, bn, r2);
    apply_normal_impulse<D>(out.f, r, vi, vj);
    out.loss = normal_energy_loss(mass, out.restitution, bn, r2);
  }
  rule.on_collision(i, j, t);
  return out;
}

}  // namespace haff::md
