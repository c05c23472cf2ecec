#pragma once
// Out-of-line members of dsmc::Simulation (md/dsmc/simulation.hpp): the run loop, collisions,
// marks, thermostat actions, clock reset and checkpoint state. Included by simulation.hpp.

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <tuple>
#include <type_traits>

namespace haff::md::dsmc {

template <int D, class Kernel, class Thermostat, class Rule>
RunResult Simulation<D, Kernel, Thermostat, Rule>::run(const StopCondition& stop) {
  marks_.start(stop);
  refresh_marks();
  StopReason reason{};
  if (ctr_.collisions >= marks_.collisions() && on_collision_mark(reason)) return {reason};
  if (marks_.time() <= now_) {
    bool restarted = false;
    if (on_time_mark(reason, restarted)) return {reason};
  }
  if (ctr_.events >= stop.events) return {StopReason::events};
  if (mixture_) return run_mixture(stop);
  // The sheared loop is a loop of its own, so that a periodic run executes the same instructions
  // as without shear (shear starts and stops only between runs).
  return shear_.on() ? run_candidates<true>(stop) : run_candidates<false>(stop);
}

template <int D, class Kernel, class Thermostat, class Rule>
template <bool Sheared>
RunResult Simulation<D, Kernel, Thermostat, Rule>::run_candidates(const StopCondition& stop) {
  StopReason reason{};
  for (;;) {
    if (next_candidate(reason)) return {reason};
    ++ctr_.events;
    ++stats_.candidates;
    std::uint32_t i = 0, j = 0;
    Vec<D> g;
    double g2 = 0.0;
    bool accept = true;
    // Three words: the part and acceptance uniform, and two for the pair.
    const std::uint32_t* w = rng_.take<3>();
    if constexpr (Kernel::rate_depends_on_g) {
      // Part A or B of the majorant (md/dsmc/majorant.hpp), then thinning. One uniform picks the
      // part and, rescaled to [0, 1), is the acceptance uniform of that part (composition method;
      // the rescaled uniform keeps a resolution of 2^-32 / share, below 3e-9 for either part).
      const double U = RandomStream::to_uniform(w[0]);
      if (U < share_a_) {
        std::tie(i, j) = next_pair(w[1], w[2]);
        for (int k = 0; k < D; ++k) g[k] = q_[i].v[k] - q_[j].v[k];
        g2 = norm2<D>(g);
        // Accept with probability min(|g|, 2 s_c) / (2 s_c): (U / share)^2 (2 s_c)^2 < g^2.
        accept = U * U * accept_a_ < g2;
      } else {
        const double u = U - share_a_;  // uniform on [0, 1 - share)
        const std::int64_t f = majorant_.in_slot(rng_.below_from(w[1], slots_, threshold_slots_));
        accept = f >= 0;
        if (accept) {
          i = static_cast<std::uint32_t>(f);
          j = rng_.below_from(w[2], static_cast<std::uint32_t>(n_ - 1), threshold_n1_);
          j += j >= i ? 1u : 0u;
          for (int k = 0; k < D; ++k) g[k] = q_[i].v[k] - q_[j].v[k];
          g2 = norm2<D>(g);
          // Accept with probability (|g| - 2 s_c)^+ / (2 (u_max - s_c)), halved for two fast particles.
          accept = u * accept_b_ * (q_[j].fast >= 0 ? 2.0 : 1.0) < std::sqrt(g2) - two_s_;
        }
      }
    } else {
      std::tie(i, j) = next_pair(w[1], w[2]);
      for (int k = 0; k < D; ++k) g[k] = q_[i].v[k] - q_[j].v[k];
      g2 = norm2<D>(g);
    }
    double strain = 0.0;
    if constexpr (Sheared)
      if (accept) accept = sheared_acceptance(g, g2, strain);
    if (accept) {
      collide<Sheared>(i, j, g, g2, strain);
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

// Sheared: the candidate accepted by the scheme of the records' relative velocity g_w is accepted
// again with probability |g(t)| / (kappa |g_w|) (md/dsmc/shear_streaming.hpp); g becomes g(t).
template <int D, class Kernel, class Thermostat, class Rule>
bool Simulation<D, Kernel, Thermostat, Rule>::sheared_acceptance(Vec<D>& g, double& g2, double& strain) {
  now_ = candidate_time();
  strain = shear_.strain(now_);
  ShearStreaming::stream<D>(g, strain);
  const double gw2 = g2;
  g2 = norm2<D>(g);
  if constexpr (Kernel::rate_depends_on_g) {
    const double u = rng_.uniform_open();
    return u * u * shear_.bound * shear_.bound * gw2 < g2;
  } else {
    return true;  // the Maxwell rate does not depend on g
  }
}

// All records to V(t): the reference time moves to t, the majorant is recomputed for the new
// velocities and the candidate process restarts at its new rate (the caller restarts the clock).
template <int D, class Kernel, class Thermostat, class Rule>
void Simulation<D, Kernel, Thermostat, Rule>::rebase_shear(double t) {
  const double s = shear_.strain(t);
  if (s != 0.0)
    for (auto& r : q_) ShearStreaming::stream<D>(r.v, s);
  shear_.base = t;
  ++state_version_;
  if constexpr (Kernel::rate_depends_on_g)
    refresh_bound();
  else
    energy_ = kinetic_energy();
}

template <int D, class Kernel, class Thermostat, class Rule>
void Simulation<D, Kernel, Thermostat, Rule>::start_shear(double a) {
  if (!(a > 0.0) || !(a < 1e300))
    throw std::invalid_argument(fmt::format("the shear rate a must be positive and finite, got {}", a));
  if constexpr (Thermostat::has_global_actions || Thermostat::has_particle_events)
    throw std::invalid_argument(
        "uniform shear flow: a thermostat would act on the peculiar velocities; none is allowed");
  if (mixture_) throw std::invalid_argument("uniform shear flow: not available for a mixture yet");
  if (p_.track_positions)
    throw std::invalid_argument(
        "uniform shear flow: the free flights of peculiar velocities are no displacements; "
        "track_positions is not allowed");
  if (shear_.on()) rebase_shear(now_);
  shear_.start(a, now_);
  restart_clock_at(now_);
  pending_beyond_mark_ = false;
}

template <int D, class Kernel, class Thermostat, class Rule>
template <bool Sheared>
void Simulation<D, Kernel, Thermostat, Rule>::collide(std::uint32_t i, std::uint32_t j, const Vec<D>& g, double g2,
                                                      [[maybe_unused]] double strain) {
  const Impact<D> imp = Kernel::sample(g, g2, rng_);
  const bool observed = marks_.observes_collisions();
  if (p_.track_positions || observed || reads_collision_time<Rule>()) {
    now_ = candidate_time();
    if (p_.track_positions) {
      sync_position(i, now_);
      sync_position(j, now_);
    }
  }
  Vec<D>& a = q_[i].v;
  Vec<D>& b = q_[j].v;
  // Sheared: the rule acts on V(t) (md/dsmc/shear_streaming.hpp).
  if constexpr (Sheared) {
    ShearStreaming::stream<D>(a, strain);
    ShearStreaming::stream<D>(b, strain);
  }
  double e = 1.0, loss = 0.0, virial = 0.0;
  Vec<D> impulse{};  // on i (observers only)
  if constexpr (ContactRule<Rule, D>) {
    // The collision law (md/rules/collision_law.hpp) at the contact in the engine's terms: at
    // contact x_i - x_j = -sigma n, of which the rule reads the direction only; rij = -(g.n) n
    // has it (|rij| = |g.n|), and bn = rij . g < 0.
    Vec<D> rij;
    for (int k = 0; k < D; ++k) rij[k] = -imp.gn_n[k];
    const double r2 = norm2<D>(rij);
    if (!(r2 > 0.0)) {
      // g.n = 0 (an event of probability zero): no normal velocity, no direction, no collision.
      ++ctr_.grazing;
      if constexpr (Sheared) {
        ShearStreaming::unstream<D>(a, strain);
        ShearStreaming::unstream<D>(b, strain);
      }
      return;
    }
    const double bn = dot<D>(rij, g);
    const CollisionOutcome<D> c = collide_pair<D>(rule_, i, j, now_, rij, r2, bn, a, b, p_.mass);
    e = c.restitution;
    loss = c.loss;
    // The normal impulse on i is -m f rij = m f |g.n| n; its virial with x_i - x_j = -sigma n.
    virial = -p_.mass * c.f * p_.sigma * std::sqrt(r2);
    if (observed)
      for (int k = 0; k < D; ++k) impulse[k] = -p_.mass * c.f * rij[k] + p_.mass * c.tangential[k];
  } else {
    // Eq. (1) applied to the sampled (g.n) n directly (md/rules/collision_law.hpp says why this
    // branch keeps its own order of operations).
    const double gn = std::sqrt(imp.gn_abs2);
    e = rule_.restitution(i, j, now_, gn);
    const double f = 0.5 * (1.0 + e);
    for (int k = 0; k < D; ++k) {
      a[k] -= f * imp.gn_n[k];
      b[k] += f * imp.gn_n[k];
    }
    loss = 0.25 * p_.mass * (1.0 - e * e) * imp.gn_abs2;
    // J_i . (x_i - x_j) with x_i - x_j = -sigma n at contact: the engine's collisional virial.
    virial = p_.mass * f * p_.sigma * gn;
    if (observed)
      for (int k = 0; k < D; ++k) impulse[k] = -p_.mass * f * imp.gn_n[k];
    rule_.on_collision(i, j, now_);
  }
  if constexpr (Sheared) {
    ShearStreaming::unstream<D>(a, strain);
    ShearStreaming::unstream<D>(b, strain);
  }
  ++ctr_.collisions;
  ++total_collisions_;
  ++state_version_;
  // The translational energy loss (rough spheres: the tangential part may be negative, spin
  // energy turned into translation).
  ctr_.energy_loss += loss;
  energy_ -= loss;
  ctr_.virial += virial;
  if (observed) {
    const double gn = std::sqrt(imp.gn_abs2);
    CollisionEvent<D> c{now_, i, j, i, j, {}, {}, e, loss};
    for (int k = 0; k < D; ++k) {
      c.separation[k] = gn > 0.0 ? -p_.sigma * imp.gn_n[k] / gn : 0.0;
      c.impulse[k] = impulse[k];
    }
    marks_.notify(c);
  }
  if constexpr (Kernel::rate_depends_on_g) {
    bool restart = majorant_.template update<D>(q_, i);
    restart = majorant_.template update<D>(q_, j) || restart;
    if (restart) ++stats_.rate_changes;
    if (refresh_due()) {
      refresh_bound();
      restart = true;
    }
    if (restart) restart_clock_at(candidate_time());
  }
}

template <int D, class Kernel, class Thermostat, class Rule>
bool Simulation<D, Kernel, Thermostat, Rule>::on_collision_mark(StopReason& reason) {
  if (marks_.sample_at_collisions(
          ctr_.collisions, n_, [&] { return view_at(now_); }, reason))
    return true;
  refresh_marks();
  return false;
}

template <int D, class Kernel, class Thermostat, class Rule>
bool Simulation<D, Kernel, Thermostat, Rule>::on_time_mark(StopReason& reason, bool& restarted) {
  // Order at one instant, as in the engine: particle events, the thermostat's global action,
  // samples, stop.
  const double t = std::max(marks_.time(), now_);
  now_ = t;
  bool rate_changed = false;
  if constexpr (Thermostat::has_particle_events) particle_kicks_until(t, rate_changed);
  if constexpr (Thermostat::has_global_actions) {
    if (thermo_.next_global_time() <= t) {
      if (mixture_)
        global_action_mixture(t);
      else
        global_action(t);
      rate_changed = Kernel::rate_depends_on_g;
    }
  }
  if (shear_.on() && t >= shear_.next_rebase()) {
    rebase_shear(t);
    rate_changed = true;
  }
  if (rate_changed) {
    restart_clock_at(t);
    restarted = true;
  }
  if (marks_.sample_at_time(
          t, [&] { return view_at(t); }, reason))
    return true;
  refresh_marks();
  return false;
}

template <int D, class Kernel, class Thermostat, class Rule>
void Simulation<D, Kernel, Thermostat, Rule>::global_action(double t) {
  thermo_.begin_global(t);
  Vec<D> sum{};
  for (std::uint32_t i = 0; i < n_; ++i) {
    if (p_.track_positions) sync_position(i, t);
    thermo_.kick(i, q_[i].v);
    for (int k = 0; k < D; ++k) sum[k] += q_[i].v[k];
  }
  Vec<D> mean{};
  if (thermo_.removes_centre_of_mass())
    for (int k = 0; k < D; ++k) mean[k] = sum[k] / static_cast<double>(n_);
  // One more pass: the centre-of-mass removal, the energy and the majorant's fast list and bound
  // (raised if needed; the exact recomputation waits for its usual schedule).
  double e = 0.0;
  for (std::uint32_t i = 0; i < n_; ++i) {
    Vec<D>& v = q_[i].v;
    for (int k = 0; k < D; ++k) v[k] -= mean[k];
    e += energy_speed2(v);
    if constexpr (Kernel::rate_depends_on_g) {
      if (majorant_.template update<D>(q_, i)) ++stats_.rate_changes;
    }
  }
  energy_ = 0.5 * p_.mass * e;
  ++state_version_;
  thermo_.end_global();
  ++ctr_.global_actions;
}

template <int D, class Kernel, class Thermostat, class Rule>
void Simulation<D, Kernel, Thermostat, Rule>::particle_kicks_until(double t, bool& rate_changed) {
  const std::greater<> later;
  while (!heap_.empty() && heap_.front().first <= t) {
    std::pop_heap(heap_.begin(), heap_.end(), later);
    const auto [tk, i] = heap_.back();
    heap_.pop_back();
    if (p_.track_positions) sync_position(i, tk);
    const double before = energy_speed2(q_[i].v);
    thermo_.particle_kick(i, i, q_[i].v, tk);
    const double after = energy_speed2(q_[i].v);
    energy_ += 0.5 * p_.mass * (after - before);
    ++ctr_.particle_kicks;
    ++ctr_.events;
    ++state_version_;
    if constexpr (Kernel::rate_depends_on_g) {
      if (majorant_.template update<D>(q_, i)) {
        ++stats_.rate_changes;
        rate_changed = true;
      }
    }
    const double next = thermo_.particle_time(i);
    if (next < never) {
      heap_.emplace_back(next, i);
      std::push_heap(heap_.begin(), heap_.end(), later);
    }
  }
}

template <int D, class Kernel, class Thermostat, class Rule>
void Simulation<D, Kernel, Thermostat, Rule>::rebuild_heap() {
  heap_.clear();
  if constexpr (Thermostat::has_particle_events) {
    for (std::uint32_t i = 0; i < n_; ++i) {
      const double t = thermo_.particle_time(i);
      if (t < never) heap_.emplace_back(t, i);
    }
    std::make_heap(heap_.begin(), heap_.end(), std::greater<>{});
  }
}

template <int D, class Kernel, class Thermostat, class Rule>
void Simulation<D, Kernel, Thermostat, Rule>::start_thermostat() {
  std::vector<std::uint32_t> ids(n_);
  std::iota(ids.begin(), ids.end(), 0u);
  thermo_.start(now_, ids);
  rebuild_heap();
}

template <int D, class Kernel, class Thermostat, class Rule>
void Simulation<D, Kernel, Thermostat, Rule>::stop_thermostat() {
  thermo_.stop();
  heap_.clear();
}

template <int D, class Kernel, class Thermostat, class Rule>
void Simulation<D, Kernel, Thermostat, Rule>::reset_clock() {
  const double t0 = now_;
  t_base_ -= t0;
  shear_.base -= t0;
  for (auto& t : tx_) t -= t0;
  thermo_.shift_time(t0);
  rule_.shift_time(t0);
  rebuild_heap();
  now_ = 0.0;
  ctr_ = Counters{};
  ++state_version_;
}

// --- checkpoint state ------------------------------------------------------------------------------

template <int D, class Kernel, class Thermostat, class Rule>
StateArrays Simulation<D, Kernel, Thermostat, Rule>::save_state() const {
  StateArrays s;
  s.put_scalar("dsmc/dimension", std::int64_t{D});
  s.put_scalar("dsmc/kernel", static_cast<std::int64_t>(Kernel::kind));
  s.put_scalar("dsmc/N", static_cast<std::uint64_t>(n_));
  s.put("dsmc/parameters", std::vector<double>{p_.number_density, p_.sigma, p_.mass, p_.chi, p_.restitution,
                                               p_.maxwell_frequency, p_.refresh_tau, p_.track_positions ? 1.0 : 0.0});
  s.put("dsmc/seed", std::vector<std::uint64_t>{p_.seed, p_.realisation});
  s.put("dsmc/clock", std::vector<double>{rate_, t_base_, product_, now_, energy_, refresh_energy_low_,
                                          refresh_energy_high_, pending_beyond_mark_ ? 1.0 : 0.0});
  s.put("dsmc/majorant", majorant_.scalars());
  s.put("dsmc/fast", std::vector<std::uint64_t>(majorant_.fast_list().begin(), majorant_.fast_list().end()));
  save_counters(s, "dsmc", ctr_);
  s.put("dsmc/scheme", std::vector<std::uint64_t>{stats_.candidates, stats_.rate_changes, stats_.bound_refreshes,
                                                  total_collisions_, next_refresh_});
  const RandomStream::Position pos = rng_.position();
  s.put("dsmc/rng", std::vector<std::uint64_t>{pos.blocks, pos.used, pos.has_spare ? 1u : 0u});
  s.put("dsmc/rng_spare", std::vector<double>{pos.spare});
  std::vector<std::uint64_t> pairs;
  for (std::size_t k = 0; k < lookahead; ++k) {
    const auto& pq = pairs_[(pairs_head_ + k) % lookahead];
    pairs.push_back(pq.first);
    pairs.push_back(pq.second);
  }
  s.put("dsmc/pending_pairs", std::move(pairs), 2);
  std::vector<double> v(n_ * D);
  for (std::size_t i = 0; i < n_; ++i)
    for (int k = 0; k < D; ++k) v[D * i + k] = q_[i].v[k];
  s.put("particles/velocity", std::move(v), D);
  if (p_.track_positions) {
    std::vector<double> x(n_ * D);
    for (std::size_t i = 0; i < n_; ++i)
      for (int k = 0; k < D; ++k) x[D * i + k] = x_[i][k];
    s.put("particles/position", std::move(x), D);
    s.put("particles/local_time", tx_);
  }
  if (shear_.on()) s.put("dsmc/shear", std::vector<double>{shear_.rate, shear_.base, shear_.window, shear_.bound});
  if (mixture_) {
    const auto& m = p_.mixture;
    std::vector<double> par;
    for (const auto* column : {&m.mass, &m.sigma, &m.chi, &m.restitution})
      par.insert(par.end(), column->begin(), column->end());
    par.push_back(static_cast<double>(m.scaling));
    s.put("dsmc/mixture", std::move(par));
    s.put("dsmc/mixture_counts", std::vector<std::uint64_t>(m.count.begin(), m.count.end()));
    std::vector<double> bounds(u_ref_.begin(), u_ref_.end());
    bounds.insert(bounds.end(), bound_.begin(), bound_.end());
    s.put("dsmc/mixture_bounds", std::move(bounds));
    s.put("particles/species", std::vector<std::uint64_t>(species_.begin(), species_.end()));
  }
  thermo_.save(s);
  rule_.save(s);
  return s;
}

template <int D, class Kernel, class Thermostat, class Rule>
void Simulation<D, Kernel, Thermostat, Rule>::load_state(const StateArrays& s) {
  if (s.scalar<std::int64_t>("dsmc/dimension") != D)
    throw std::runtime_error("checkpoint: dsmc/dimension does not match this simulation");
  if (s.scalar<std::int64_t>("dsmc/kernel") != static_cast<std::int64_t>(Kernel::kind))
    throw std::runtime_error("checkpoint: dsmc/kernel does not match this simulation");
  n_ = static_cast<std::size_t>(s.scalar<std::uint64_t>("dsmc/N"));
  if (n_ < 2) throw std::runtime_error("checkpoint: dsmc/N must be at least 2");
  const auto& par = s.get<double>("dsmc/parameters", 8);
  p_.number_density = par[0];
  p_.sigma = par[1];
  p_.mass = par[2];
  p_.chi = par[3];
  p_.restitution = par[4];
  p_.maxwell_frequency = par[5];
  p_.refresh_tau = par[6];
  p_.track_positions = par[7] != 0.0;
  const auto& seed = s.get<std::uint64_t>("dsmc/seed", 2);
  p_.seed = seed[0];
  p_.realisation = seed[1];
  p_.validate(Kernel::kind == KernelKind::maxwell);
  const auto& v = s.get<double>("particles/velocity", n_, D);
  q_.assign(n_, ParticleRecord<D>{});
  for (std::size_t i = 0; i < n_; ++i)
    for (int k = 0; k < D; ++k) q_[i].v[k] = v[D * i + k];
  const auto& clock = s.get<double>("dsmc/clock", 8);
  now_ = clock[3];
  setup();
  mixture_ = false;
  if (s.has("dsmc/mixture_counts")) {
    const auto& counts = s.get<std::uint64_t>("dsmc/mixture_counts");
    const std::size_t S = counts.size();
    const auto& mix = s.get<double>("dsmc/mixture", 2 * S + 2 * S * S + 1);
    MixtureParameters m;
    m.mass.assign(mix.begin(), mix.begin() + static_cast<std::ptrdiff_t>(S));
    m.sigma.assign(mix.begin() + static_cast<std::ptrdiff_t>(S), mix.begin() + static_cast<std::ptrdiff_t>(2 * S));
    m.chi.assign(mix.begin() + static_cast<std::ptrdiff_t>(2 * S),
                 mix.begin() + static_cast<std::ptrdiff_t>(2 * S + S * S));
    m.restitution.assign(mix.begin() + static_cast<std::ptrdiff_t>(2 * S + S * S),
                         mix.begin() + static_cast<std::ptrdiff_t>(2 * S + 2 * S * S));
    m.scaling = static_cast<NoiseScaling>(static_cast<int>(mix.back()));
    for (auto c : counts) m.count.push_back(static_cast<std::uint32_t>(c));
    m.validate(n_);
    p_.mixture = std::move(m);
    setup_mixture();
    const auto& species = s.get<std::uint64_t>("particles/species", n_);
    for (std::size_t i = 0; i < n_; ++i)
      if (species[i] != species_[i])
        throw std::runtime_error("checkpoint: particles/species does not match the counts");
    const auto& bounds = s.get<double>("dsmc/mixture_bounds", D + S);
    for (int k = 0; k < D; ++k) u_ref_[k] = bounds[static_cast<std::size_t>(k)];
    for (std::size_t k = 0; k < S; ++k) bound_[k] = bounds[D + k];
  }
  const auto& fast = s.get<std::uint64_t>("dsmc/fast");
  for (auto f : fast)
    if (f >= n_) throw std::runtime_error("checkpoint: dsmc/fast out of range");
  majorant_.restore(s.get<double>("dsmc/majorant", SpeedSplitMajorant::scalar_count),
                    std::vector<std::uint32_t>(fast.begin(), fast.end()), q_);
  if (s.has("dsmc/shear")) {
    const auto& sh = s.get<double>("dsmc/shear", 4);
    if (!(sh[0] > 0.0) || !(sh[3] >= 1.0)) throw std::runtime_error("checkpoint: dsmc/shear is not a shear state");
    shear_ = ShearStreaming{sh[0], sh[1], sh[2], sh[3]};
  }
  set_rate();
  rate_ = clock[0];
  t_base_ = clock[1];
  product_ = clock[2];
  energy_ = clock[4];
  refresh_energy_low_ = clock[5];
  refresh_energy_high_ = clock[6];
  pending_beyond_mark_ = clock[7] != 0.0;
  ctr_ = load_counters(s, "dsmc");
  const auto& sc = s.get<std::uint64_t>("dsmc/scheme", 5);
  stats_ = SchemeStats{sc[0], sc[1], sc[2]};
  total_collisions_ = sc[3];
  next_refresh_ = sc[4];
  const auto& rp = s.get<std::uint64_t>("dsmc/rng", 3);
  rng_ = RandomStream(p_.seed, p_.realisation);
  rng_.restore(RandomStream::Position{rp[0], static_cast<std::uint32_t>(rp[1]), rp[2] != 0,
                                      s.get<double>("dsmc/rng_spare", 1)[0]});
  const auto& pairs = s.get<std::uint64_t>("dsmc/pending_pairs", lookahead, 2);
  for (std::size_t k = 0; k < lookahead; ++k) {
    if (pairs[2 * k] >= n_ || pairs[2 * k + 1] >= n_ || pairs[2 * k] == pairs[2 * k + 1])
      throw std::runtime_error("checkpoint: dsmc/pending_pairs out of range");
    pairs_[k] = {static_cast<std::uint32_t>(pairs[2 * k]), static_cast<std::uint32_t>(pairs[2 * k + 1])};
  }
  pairs_head_ = 0;
  if (p_.track_positions) {
    const auto& x = s.get<double>("particles/position", n_, D);
    for (std::size_t i = 0; i < n_; ++i)
      for (int k = 0; k < D; ++k) x_[i][k] = x[D * i + k];
    tx_ = s.get<double>("particles/local_time", n_);
  }
  thermo_.load(s, n_);
  rule_.resize(n_);
  if (std::is_same_v<Rule, ConstantRestitution> && !s.has("rule/r"))
    rule_.set_restitution(p_.restitution);  // saved before the rule was part of the state
  else
    rule_.load(s, n_);
  rebuild_heap();
  ++state_version_;
}

}  // namespace haff::md::dsmc
