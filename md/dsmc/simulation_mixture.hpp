#pragma once
// Out-of-line members of dsmc::Simulation (md/dsmc/simulation.hpp) for a mixture of S >= 2 species
// (Parameters::mixture; docs/dsmc.md, "Mixtures"). A one-species simulation never enters them: its
// code path (simulation_impl.hpp) is the one-species solver's, bit for bit.
//
//  - Pair rates (hard spheres): w_ab = chi_IJ sigma_T(sigma_IJ) |g_ab| c_IJ for a of species I and b
//    of species J, sigma_IJ = (sigma_I + sigma_J)/2, with c_IJ = n/N for I != J and
//    n N_I / (N (N_I - 1)) for I = J: a particle of species I then collides with species J at the
//    Boltzmann-Enskog rate n_J chi_IJ sigma_T(sigma_IJ) <|g|> for every N (one species: the
//    1/(N - 1) of md/dsmc/kernels.hpp).
//  - Majorant per pair of species: |g_ab| <= |v_a - u| + |v_b - u| <= B_I + B_J, with u the
//    mass-averaged velocity at the last refresh and B_I a bound on |v - u| over species I. Class IJ
//    draws its candidates at the rate chi sigma_T W_IJ (B_I + B_J), W_IJ = n N_I N_J / N
//    (I != J) or n N_I^2 / (2N) (I = J), i.e. the sum of c_IJ over the class's pairs; a candidate
//    is a uniform pair of the class, accepted with probability |g| / (B_I + B_J) (thinning). The
//    bounds rise whenever a collision creates a faster particle (restarting the Poisson process,
//    exact by memorylessness) and are recomputed exactly on the one-species schedule (the gas
//    cooled or heated by 10%, or refresh_tau collisions per particle) and after every global kick.
//  - Maxwell kernel: every pair at omega / (N - 1), species-blind [the inelastic Maxwell mixture of
//    Ben-Naim & Krapivsky, Eur. Phys. J. E 8, 507 (2002)]: uniform pairs, always accepted.
//  - Collisions with the masses: the impulse (1 + r_IJ) mu_IJ (g.n) n, mu_IJ = m_I m_J/(m_I + m_J),
//    so a gets m_J/(m_I + m_J) and b m_I/(m_I + m_J) of (1 + r)(g.n) n; momentum is conserved
//    and the energy loss is mu (1 - r^2)(g.n)^2 / 2.
//  - White noise (thermostat.noise_scaling): the kick xi sqrt(A dt) of the thermostat's stream, scaled
//    by mbar/m_I ("force") or 1 ("velocity"), then the mass-averaged velocity removed.

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <tuple>
#include <type_traits>

namespace haff::md::dsmc {

template <int D, class Kernel, class Thermostat, class Rule>
void Simulation<D, Kernel, Thermostat, Rule>::setup_mixture() {
  const MixtureParameters& m = p_.mixture;
  m.validate(n_);
  if constexpr (!std::is_same_v<Rule, ConstantRestitution>)
    throw std::invalid_argument("a mixture has constant restitution per pair of species (no other rule yet)");
  if constexpr (Thermostat::has_particle_events)
    throw std::invalid_argument("a mixture is heated by global kicks only (thermostat white_noise)");
  mixture_ = true;
  S_ = m.size();
  species_.assign(n_, 0);
  first_.assign(S_, 0);
  threshold_species_.assign(S_, 0);
  threshold_species1_.assign(S_, 0);
  std::uint32_t next = 0;
  double mass = 0.0, sigma = 0.0;
  for (std::size_t s = 0; s < S_; ++s) {
    first_[s] = next;
    for (std::uint32_t k = 0; k < m.count[s]; ++k) species_[next + k] = static_cast<std::uint8_t>(s);
    next += m.count[s];
    threshold_species_[s] = RandomStream::rejection_threshold(m.count[s]);
    if (m.count[s] > 1) threshold_species1_[s] = RandomStream::rejection_threshold(m.count[s] - 1);
    mass += static_cast<double>(m.count[s]) * m.mass[s];
    sigma += static_cast<double>(m.count[s]) * m.sigma[s];
  }
  mean_mass_ = mass / static_cast<double>(n_);
  mean_sigma_ = sigma / static_cast<double>(n_);
  classes_.clear();
  const double n = p_.number_density, N = static_cast<double>(n_);
  for (std::size_t a = 0; a < S_; ++a)
    for (std::size_t b = a; b < S_; ++b) {
      const double Na = m.count[a], Nb = m.count[b];
      const double W = a == b ? n * Na * Na / (2.0 * N) : n * Na * Nb / N;
      if (a == b && m.count[a] < 2) continue;  // no pair within a species of one particle
      PairClass c;
      c.a = static_cast<std::uint8_t>(a);
      c.b = static_cast<std::uint8_t>(b);
      c.sigma = 0.5 * (m.sigma[a] + m.sigma[b]);
      c.weight = m.chi[a * S_ + b] * total_cross_section<D>(c.sigma) * W;
      classes_.push_back(c);
    }
  bound_.assign(S_, 0.0);
  u_ref_ = Vec<D>{};
}

template <int D, class Kernel, class Thermostat, class Rule>
double Simulation<D, Kernel, Thermostat, Rule>::mixture_rate() {
  if constexpr (!Kernel::rate_depends_on_g) {
    return rate_constant_;
  } else {
    double total = 0.0;
    for (auto& c : classes_) {
      total += c.weight * (bound_[c.a] + bound_[c.b]);
      c.cumulative = total;
    }
    return total;
  }
}

template <int D, class Kernel, class Thermostat, class Rule>
void Simulation<D, Kernel, Thermostat, Rule>::mixture_refresh() {
  if constexpr (Kernel::rate_depends_on_g) {
    const auto& mass = p_.mixture.mass;
    Vec<D> P{};
    double M = 0.0;
    for (std::size_t i = 0; i < n_; ++i) {
      const double m = mass[species_[i]];
      for (int k = 0; k < D; ++k) P[k] += m * q_[i].v[k];
      M += m;
    }
    for (int k = 0; k < D; ++k) u_ref_[k] = P[k] / M;
    std::fill(bound_.begin(), bound_.end(), 0.0);
    double e = 0.0;
    for (std::size_t i = 0; i < n_; ++i) {
      double w2 = 0.0;
      for (int k = 0; k < D; ++k) w2 += (q_[i].v[k] - u_ref_[k]) * (q_[i].v[k] - u_ref_[k]);
      const std::uint8_t s = species_[i];
      bound_[s] = std::max(bound_[s], w2);
      e += mass[s] * w2;
    }
    for (auto& b : bound_) b = std::sqrt(b);
    energy_ = 0.5 * e;
    refresh_energy_low_ = energy_ / refresh_cooling;
    refresh_energy_high_ = energy_ * refresh_cooling;
    next_refresh_ = total_collisions_ + refresh_interval_;
    ++stats_.bound_refreshes;
  }
}

template <int D, class Kernel, class Thermostat, class Rule>
RunResult Simulation<D, Kernel, Thermostat, Rule>::run_mixture(const StopCondition& stop) {
  StopReason reason{};
  for (;;) {
    if (next_candidate(reason)) return {reason};
    ++ctr_.events;
    ++stats_.candidates;
    std::uint32_t i = 0, j = 0;
    Vec<D> g;
    double g2 = 0.0;
    bool accept = true;
    if constexpr (Kernel::rate_depends_on_g) {
      // Four words: the class, the two partners and the acceptance uniform.
      const std::uint32_t* w = rng_.take<4>();
      const double U = RandomStream::to_uniform(w[0]) * classes_.back().cumulative;
      std::size_t k = 0;
      while (k + 1 < classes_.size() && !(U < classes_[k].cumulative)) ++k;
      const PairClass& c = classes_[k];
      const auto& count = p_.mixture.count;
      i = first_[c.a] + rng_.below_from(w[1], count[c.a], threshold_species_[c.a]);
      if (c.a == c.b) {
        j = first_[c.a] + rng_.below_from(w[2], count[c.a] - 1, threshold_species1_[c.a]);
        j += j >= i ? 1u : 0u;
      } else {
        j = first_[c.b] + rng_.below_from(w[2], count[c.b], threshold_species_[c.b]);
      }
      for (int d = 0; d < D; ++d) g[d] = q_[i].v[d] - q_[j].v[d];
      g2 = norm2<D>(g);
      // Accept with probability |g| / (B_a + B_b).
      const double u = RandomStream::to_uniform(w[3]) * (bound_[c.a] + bound_[c.b]);
      accept = u * u < g2;
    } else {
      const std::uint32_t* w = rng_.take<2>();
      std::tie(i, j) = draw_pair(w[0], w[1]);
      for (int d = 0; d < D; ++d) g[d] = q_[i].v[d] - q_[j].v[d];
      g2 = norm2<D>(g);
    }
    if (accept) {
      collide_mixture(i, j, g, g2);
      if (ctr_.collisions >= marks_.collisions()) {
        now_ = candidate_time();
        if (on_collision_mark(reason)) return {reason};
      }
    }
    if (ctr_.events >= stop.events) {
      now_ = candidate_time();
      return {StopReason::events};
    }
  }
}

template <int D, class Kernel, class Thermostat, class Rule>
void Simulation<D, Kernel, Thermostat, Rule>::collide_mixture(std::uint32_t i, std::uint32_t j, const Vec<D>& g,
                                                              double g2) {
  const Impact<D> imp = Kernel::sample(g, g2, rng_);
  const bool observed = marks_.observes_collisions();
  if (p_.track_positions || observed) {
    now_ = candidate_time();
    if (p_.track_positions) {
      sync_position(i, now_);
      sync_position(j, now_);
    }
  }
  const MixtureParameters& m = p_.mixture;
  const std::size_t a = species_[i], b = species_[j];
  const double ma = m.mass[a], mb = m.mass[b];
  const double e = m.restitution[a * S_ + b];
  const double mu = ma * mb / (ma + mb);
  const double fa = (1.0 + e) * mb / (ma + mb), fb = (1.0 + e) * ma / (ma + mb);
  Vec<D>& va = q_[i].v;
  Vec<D>& vb = q_[j].v;
  for (int k = 0; k < D; ++k) {
    va[k] -= fa * imp.gn_n[k];
    vb[k] += fb * imp.gn_n[k];
  }
  const double gn = std::sqrt(imp.gn_abs2);
  const double sigma = 0.5 * (m.sigma[a] + m.sigma[b]);
  const double loss = 0.5 * mu * (1.0 - e * e) * imp.gn_abs2;
  rule_.on_collision(i, j, now_);
  ++ctr_.collisions;
  ++total_collisions_;
  ++state_version_;
  ctr_.energy_loss += loss;
  energy_ -= loss;
  // J_i . (x_i - x_j) with x_i - x_j = -sigma_ab n and J_i = -mu (1 + r) (g.n) n.
  ctr_.virial += mu * (1.0 + e) * sigma * gn;
  if (observed) {
    CollisionEvent<D> c{now_, i, j, i, j, {}, {}, e, loss};
    for (int k = 0; k < D; ++k) {
      c.separation[k] = gn > 0.0 ? -sigma * imp.gn_n[k] / gn : 0.0;
      c.impulse[k] = -mu * (1.0 + e) * imp.gn_n[k];
    }
    marks_.notify(c);
  }
  if constexpr (Kernel::rate_depends_on_g) {
    bool restart = mixture_raise_bound(i);
    restart = mixture_raise_bound(j) || restart;
    if (restart) ++stats_.rate_changes;
    if (refresh_due()) {
      mixture_refresh();
      restart = true;
    }
    if (restart) restart_clock_at(candidate_time());
  }
}

template <int D, class Kernel, class Thermostat, class Rule>
void Simulation<D, Kernel, Thermostat, Rule>::global_action_mixture(double t) {
  const MixtureParameters& m = p_.mixture;
  thermo_.begin_global(t);
  Vec<D> P{};
  double M = 0.0;
  for (std::uint32_t i = 0; i < n_; ++i) {
    if (p_.track_positions) sync_position(i, t);
    const std::size_t s = species_[i];
    // The thermostat's kick sqrt(A dt) xi of particle i, then scaled for its species.
    Vec<D> kick{};
    thermo_.kick(i, kick);
    const double scale = m.scaling == NoiseScaling::force ? mean_mass_ / m.mass[s] : 1.0;
    Vec<D>& v = q_[i].v;
    for (int k = 0; k < D; ++k) {
      v[k] += scale * kick[k];
      P[k] += m.mass[s] * v[k];
    }
    M += m.mass[s];
  }
  if (thermo_.removes_centre_of_mass())
    for (std::uint32_t i = 0; i < n_; ++i)
      for (int k = 0; k < D; ++k) q_[i].v[k] -= P[k] / M;
  ++state_version_;
  thermo_.end_global();
  ++ctr_.global_actions;
  mixture_refresh();  // the exact bounds (hard spheres; the kick was a pass over every particle anyway)
}

}  // namespace haff::md::dsmc
