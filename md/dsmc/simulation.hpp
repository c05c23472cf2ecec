#pragma once
// Direct simulation Monte Carlo (Bird's method) of the homogeneous Boltzmann-Enskog equation:
// N particles, no positions, pairs collide at random at the rates of md/dsmc/kernels.hpp.
//
// Algorithm (docs/dsmc.md has the derivation and why it is exact):
//  - Majorant frequency scheme [M. S. Ivanov & S. V. Rogasinsky, Sov. J. Numer. Anal. Math.
//    Modelling 3, 453 (1988); the no-time-counter scheme of G. A. Bird, Molecular Gas Dynamics and
//    the Direct Simulation of Gas Flows, OUP 1994, sec. 11.1, with exact Poisson times]: candidate
//    pairs arrive as a Poisson process whose rate bounds the total collision rate, and a candidate
//    collides with probability (its rate) / (its bound) (thinning). The accepted collisions are then
//    exactly the jump process of the N-particle Kac master equation, whose one-particle marginal
//    obeys the Boltzmann equation as N -> infinity (molecular chaos).
//  - Hard spheres: w_ij ∝ |g_ij| <= |v_i| + |v_j|, bounded in two parts split at a speed s_c
//    (md/dsmc/majorant.hpp); the bound u_max on the largest speed is raised whenever a collision or
//    kick creates a faster particle and recomputed exactly when the gas has cooled by 10% since the
//    last refresh or after Parameters::refresh_tau collisions per particle. The Maxwell kernel
//    needs no bound: every candidate collides.
//  - Time: the candidate times are t_base + E/R with E = -ln(u_1 u_2 ... u_k) for the k-th
//    candidate since t_base, so a candidate costs one multiplication; a logarithm is taken only
//    when a time is needed (a sample, a stop, a tracked position) or when R changes. A candidate
//    lies beyond the next time mark t_m exactly when the running product falls below
//    exp(-R (t_m - t_base)).
//  - Thermostats act at their own times (global kicks at t = k dt, per-particle Poisson kicks)
//    through the engine's interface (md/thermostats/none.hpp); with no geometry a kick needs no
//    re-prediction, only a new speed bound.
//  - Observers (md/common/observer.hpp) are sampled at their tau and t points with the engine's
//    semantics, through a View<D> that reads the velocity records in place (tracked positions
//    are folded into the box at the sample, md/dsmc/folded_positions.hpp). tau = 2 (collisions) / N.
//
//  - Uniform shear flow (start_shear): the records hold the peculiar velocities at a common reference
//    time, streamed exactly between collisions (md/dsmc/shear_streaming.hpp); views and collisions
//    see V(t).
//
//  - Collision rules (md/rules/): the rule decides the restitution of each collision through the
//    same concept as in the engine (md/rules/rule.hpp), and a ContactRule (rough spheres) applies
//    the whole change at the sampled impact direction through its contact hook, with its
//    per-particle state (spins) held by the rule in identity order and saved in the checkpoint.
//    The candidate selection is unchanged: the pair rate depends on the normal relative velocity
//    of the centres only (spins do not change when two spheres touch).
//
// Template parameters: the dimension, the kernel (HardSphereKernel<D>, MaxwellKernel<D>), the
// thermostat and the collision rule; the collision loop has no virtual calls. The instances the
// run driver dispatches to are compiled once (md/dsmc/instances.hpp).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "md/common/box.hpp"
#include "md/common/counters.hpp"
#include "md/common/marks.hpp"
#include "md/common/observer.hpp"
#include "md/common/state_arrays.hpp"
#include "md/common/stop.hpp"
#include "md/common/vec.hpp"
#include "md/common/view.hpp"
#include "md/dsmc/folded_positions.hpp"
#include "md/dsmc/kernels.hpp"
#include "md/dsmc/majorant.hpp"
#include "md/dsmc/parameters.hpp"
#include "md/dsmc/random_stream.hpp"
#include "md/dsmc/shear_streaming.hpp"
#include "md/rules/collision_law.hpp"
#include "md/rules/constant_restitution.hpp"
#include "md/rules/rule.hpp"
#include "md/thermostats/none.hpp"
#include "md/thermostats/thermostat.hpp"

namespace haff::md::dsmc {

// Book-keeping of the collision scheme beyond md::Counters (never reset by reset_clock()).
struct SchemeStats {
  static constexpr const char* scheme = "dsmc";
  std::uint64_t candidates = 0;       // candidate pairs tested
  std::uint64_t rate_changes = 0;     // candidate rate changed by a faster particle or more fast ones
  std::uint64_t bound_refreshes = 0;  // exact recomputations of the hard-sphere majorant
};

// One particle: its velocity and, for the hard-sphere majorant, its index in the list of fast
// particles (-1: not fast). 32 bytes, aligned, so that a candidate reads one cache line per
// particle.
template <int D>
struct alignas(32) ParticleRecord {
  Vec<D> v{};
  std::int32_t fast = -1;
};

template <int D, class Kernel, class Thermostat = NoThermostat<D>, class Rule = ConstantRestitution>
class Simulation {
  static_assert(ThermostatFor<Thermostat, D>,
                "Thermostat must model md::ThermostatFor (md/thermostats/thermostat.hpp)");
  static_assert(CollisionRule<Rule>, "Rule must model md::CollisionRule (md/rules/rule.hpp)");

 public:
  static constexpr int dimension = D;
  using kernel_type = Kernel;
  using thermostat_type = Thermostat;
  using rule_type = Rule;

  // `velocities` in identity order (e.g. md::draw_velocities, which sets the momentum to zero).
  // The rule is built from parameters.restitution (Rule(RuleParameters) with r set).
  Simulation(const std::vector<Vec<D>>& velocities, const Parameters& parameters, Thermostat thermostat = {})
      : Simulation(velocities, parameters, std::move(thermostat), rule_from(parameters)) {}
  // With a rule of its own (parameters.restitution is then not read by the collisions).
  Simulation(const std::vector<Vec<D>>& velocities, const Parameters& parameters, Thermostat thermostat, Rule rule)
      : p_(parameters),
        rng_(parameters.seed, parameters.realisation),
        thermo_(std::move(thermostat)),
        rule_(std::move(rule)) {
    p_.validate(Kernel::kind == KernelKind::maxwell);
    n_ = velocities.size();
    if (n_ < 2) throw std::invalid_argument(fmt::format("the particle number N must be at least 2, got {}", n_));
    if (n_ >= (std::size_t{1} << 31)) throw std::invalid_argument("the particle number N must be below 2^31");
    q_.resize(n_);
    for (std::size_t i = 0; i < n_; ++i) {
      for (double c : velocities[i])
        if (!std::isfinite(c)) throw std::invalid_argument("initial state: a velocity is not finite");
      q_[i].v = velocities[i];
    }
    setup();
    if (!p_.mixture.empty()) setup_mixture();
    rule_.resize(n_);
    fill_pairs();
    energy_ = kinetic_energy();  // V_ref = 0 until the first refresh
    refresh_bound();
    set_rate();
  }

  // Restores a simulation saved by save_state() (same kernel, thermostat and rule types); it
  // continues bit for bit. The thermostat's and the rule's state are overwritten by the saved ones.
  explicit Simulation(const StateArrays& s, Thermostat thermostat = {}, Rule rule = Rule(RuleParameters{}))
      : thermo_(std::move(thermostat)), rule_(std::move(rule)) {
    load_state(s);
  }

  // --- running -----------------------------------------------------------------------------------
  RunResult run(const StopCondition& stop);

  // Restarts the production clock: t, tau and the counters from 0 (the pending candidate and the
  // thermostat's schedule shift with the clock).
  void reset_clock();
  // Thermostat actions from the current time on (the first global action at now + dt).
  void start_thermostat();
  void stop_thermostat();
  // Uniform shear flow at rate a > 0 from the current time on: the velocities are then the
  // peculiar ones, streamed V_x -= a V_y dt between collisions (md/dsmc/shear_streaming.hpp). Not
  // with a thermostat nor with tracked positions.
  void start_shear(double a);
  [[nodiscard]] double shear_rate() const { return shear_.rate; }
  // The restitution may change between runs (elastic equilibration, then production): the rule's
  // (md/run/solvers.hpp sets a rule's further production parameters through rule()).
  void set_restitution(double r) {
    Parameters q = p_;
    q.restitution = r;
    q.validate(Kernel::kind == KernelKind::maxwell);
    rule_.set_restitution(r);
    p_ = q;
    if (mixture_) std::fill(p_.mixture.restitution.begin(), p_.mixture.restitution.end(), r);
  }
  // A mixture's restitution of every pair of species (row-major S x S, symmetric).
  void set_restitution_matrix(const std::vector<double>& r) {
    if (!mixture_) throw std::logic_error("set_restitution_matrix: the simulation has one species");
    MixtureParameters m = p_.mixture;
    m.restitution = r;
    m.validate(n_);
    p_.mixture = std::move(m);
  }
  [[nodiscard]] bool is_mixture() const { return mixture_; }
  // The species of particle i (0 with one species).
  [[nodiscard]] std::size_t species(std::size_t i) const { return mixture_ ? species_[i] : 0; }
  [[nodiscard]] Rule& rule() { return rule_; }
  [[nodiscard]] const Rule& rule() const { return rule_; }

  void add_observer(Observer<D>& o) { marks_.add_observer(o); }
  void clear_observers() { marks_.clear_observers(); }

  // --- inspection ----------------------------------------------------------------------------------
  // View of the current state (time(): the last collision or mark reached).
  [[nodiscard]] View<D> view() { return view_at(now_); }
  [[nodiscard]] std::size_t size() const { return n_; }
  [[nodiscard]] double time() const { return now_; }
  [[nodiscard]] double tau() const { return 2.0 * static_cast<double>(ctr_.collisions) / static_cast<double>(n_); }
  [[nodiscard]] const Counters& counters() const { return ctr_; }
  [[nodiscard]] const SchemeStats& scheme_stats() const { return stats_; }
  // The stored velocity record (sheared: the peculiar velocity at the last rebase, not at time()).
  [[nodiscard]] const Vec<D>& velocity(std::size_t i) const { return q_[i].v; }
  // Velocities in identity order at time() (a copy).
  [[nodiscard]] std::vector<Vec<D>> velocities() const {
    std::vector<Vec<D>> out(n_);
    const double s = shear_.on() ? shear_.strain(now_) : 0.0;
    for (std::size_t i = 0; i < n_; ++i) {
      out[i] = q_[i].v;
      if (s != 0.0) ShearStreaming::stream<D>(out[i], s);
    }
    return out;
  }
  [[nodiscard]] const Parameters& parameters() const { return p_; }
  [[nodiscard]] const Thermostat& thermostat() const { return thermo_; }
  [[nodiscard]] const Box<D>& box() const { return box_; }
  // Candidate rate R of the majorant scheme (candidates per unit time).
  [[nodiscard]] double candidate_rate() const { return rate_; }
  // The hard-sphere majorant (speed bound, split speed, fast particles).
  [[nodiscard]] const SpeedSplitMajorant& majorant() const { return majorant_; }

  // --- checkpoints ---------------------------------------------------------------------------------
  [[nodiscard]] StateArrays save_state() const;

 private:
  // ------------------------------------------------------------------------------------------------
  static Rule rule_from(const Parameters& p) {
    RuleParameters rp;
    rp.set(restitution_key.path, p.restitution);
    return Rule(rp);
  }
  void setup() {
    threshold_n_ = RandomStream::rejection_threshold(static_cast<std::uint32_t>(n_));
    threshold_n1_ = RandomStream::rejection_threshold(static_cast<std::uint32_t>(n_ - 1));
    pairs_head_ = 0;
    if constexpr (Kernel::rate_depends_on_g)
      rate_constant_ = p_.chi * p_.number_density * total_cross_section<D>(p_.sigma);  // K = chi n sigma_T
    else
      rate_constant_ = 0.5 * static_cast<double>(n_) * p_.maxwell_frequency;  // N(N-1)/2 pairs x omega/(N-1)
    box_ = cubic_box_for_density<D>(n_, p_.number_density);
    if (p_.track_positions) {
      x_.assign(n_, Vec<D>{});
      tx_.assign(n_, now_);
    }
    refresh_interval_ = std::max<std::uint64_t>(
        1, static_cast<std::uint64_t>(std::ceil(p_.refresh_tau * static_cast<double>(n_) / 2.0)));
  }

  [[nodiscard]] double kinetic_energy() const {
    double s = 0.0;
    for (const auto& r : q_) s += norm2<D>(r.v);
    return 0.5 * p_.mass * s;
  }
  // |v|^2 in the frame of energy_.
  [[nodiscard]] double energy_speed2(const Vec<D>& v) const {
    if constexpr (Kernel::rate_depends_on_g)
      return majorant_.template relative_speed2<D>(v);
    else
      return norm2<D>(v);
  }
  [[nodiscard]] double temperature_estimate() const {
    return 2.0 * energy_ / (static_cast<double>(D) * static_cast<double>(n_) * p_.mass);
  }

  // The view reads the velocity records in place; tracked positions are folded into the box
  // once per state and time (several observers sampled at one point share them).
  [[nodiscard]] View<D> view_at(double t) {
    ParticleArrays<D> arrays = ParticleArrays<D>::velocities(&q_.data()->v, sizeof(ParticleRecord<D>));
    // Sheared: the view reads V(t), streamed into a buffer once per state and time.
    if (const double s = shear_.on() ? shear_.strain(t) : 0.0; s != 0.0) {
      if (!(sheared_filled_ && sheared_version_ == state_version_ && sheared_time_ == t)) {
        sheared_v_.resize(n_);
        for (std::size_t i = 0; i < n_; ++i) {
          sheared_v_[i] = q_[i].v;
          ShearStreaming::stream<D>(sheared_v_[i], s);
        }
        sheared_filled_ = true;
        sheared_version_ = state_version_;
        sheared_time_ = t;
      }
      arrays = ParticleArrays<D>::velocities(sheared_v_.data(), sizeof(Vec<D>));
    }
    if (p_.track_positions) {
      if (!(view_filled_ && view_version_ == state_version_ && view_time_ == t)) {
        folded_.fill([this](std::size_t i) -> const Vec<D>& { return q_[i].v; }, x_.data(), tx_.data(), n_, box_, t);
        view_filled_ = true;
        view_version_ = state_version_;
        view_time_ = t;
      }
      folded_.attach(arrays);
    }
    if (mixture_) {
      View<D> v(arrays, n_, box_, mean_sigma_, mean_mass_, t, ctr_);
      v.set_species(SpeciesArray{species_.data(), p_.mixture.mass.data(), S_});
      return v;
    }
    View<D> v(arrays, n_, box_, p_.sigma, p_.mass, t, ctr_);
    if constexpr (requires { rule_.spins(); }) v.set_spins(rule_.spins());
    return v;
  }

  // --- candidate pairs -----------------------------------------------------------------------------
  // A uniformly random pair i != j from two words.
  [[gnu::always_inline]] std::pair<std::uint32_t, std::uint32_t> draw_pair(std::uint32_t w0, std::uint32_t w1) {
    const auto n = static_cast<std::uint32_t>(n_);
    const std::uint32_t i = rng_.below_from(w0, n, threshold_n_);
    std::uint32_t j = rng_.below_from(w1, n - 1, threshold_n1_);
    j += j >= i ? 1u : 0u;
    return {i, j};
  }
  std::pair<std::uint32_t, std::uint32_t> draw_pair() {
    const std::uint32_t* w = rng_.take<2>();
    return draw_pair(w[0], w[1]);
  }
  // Uniform pairs are drawn `lookahead` candidates before they are tested and their records
  // prefetched: the pair does not depend on the state, and a candidate costs a few nanoseconds
  // against ~100 ns of memory latency once the N records outgrow the L2 cache.
  void fill_pairs() {
    for (auto& pq : pairs_) pq = draw_pair();
    pairs_head_ = 0;
  }
  [[gnu::always_inline]] std::pair<std::uint32_t, std::uint32_t> next_pair(std::uint32_t w0, std::uint32_t w1) {
    const auto pq = pairs_[pairs_head_];
    const auto fresh = draw_pair(w0, w1);
    pairs_[pairs_head_] = fresh;
    pairs_head_ = (pairs_head_ + 1) % lookahead;
    __builtin_prefetch(&q_[fresh.first], 1);
    __builtin_prefetch(&q_[fresh.second], 1);
    if constexpr (requires { rule_.prefetch(fresh.first); }) {
      rule_.prefetch(fresh.first);  // per-particle rule state (spins), in its own array
      rule_.prefetch(fresh.second);
    }
    return pq;
  }

  // --- the candidate clock ------------------------------------------------------------------------
  // Time of the pending candidate.
  [[nodiscard]] double candidate_time() const { return t_base_ - std::log(product_) / rate_; }
  // Restarts the product at the pending candidate's time (exact: what follows any time of a
  // Poisson process is a fresh Poisson process).
  void fold() {
    t_base_ = candidate_time();
    product_ = 1.0;
    set_threshold();
  }
  void set_threshold() { threshold_ = marks_.time() < never ? std::exp(-rate_ * (marks_.time() - t_base_)) : 0.0; }
  // The candidate rate for the current majorant. The pending candidate stays valid only while the
  // rate is unchanged, so a change restarts the process (restart_clock_at) at the current time.
  void set_rate() {
    if (mixture_) {
      rate_ = mixture_rate();
    } else if constexpr (Kernel::rate_depends_on_g) {
      const double ra = majorant_.rate_a(rate_constant_, n_);
      const double rb = majorant_.rate_b(rate_constant_);
      const double total = ra + rb;
      rate_ = total * shear_.bound;  // 1 without shear (md/dsmc/shear_streaming.hpp)
      share_a_ = total > 0.0 ? ra / total : 1.0;
      // The acceptance tests of md/dsmc/simulation_impl.hpp with the rescaling of U folded in.
      accept_a_ = 4.0 * majorant_.split_speed2() / (share_a_ * share_a_);
      two_s_ = 2.0 * majorant_.split_speed();
      accept_b_ = share_a_ < 1.0 ? majorant_.excess_bound() / (1.0 - share_a_) : 0.0;
      slots_ = majorant_.slots();
      threshold_slots_ = RandomStream::rejection_threshold(slots_);
    } else {
      rate_ = rate_constant_;
    }
    // All particles at rest (or a cooled-out gas): no candidate ever comes; the clock only
    // reaches time marks.
    at_rest_ = !(rate_ > 0.0);
    if (at_rest_) rate_ = std::numeric_limits<double>::min();
    set_threshold();
  }
  void restart_clock_at(double t) {
    t_base_ = t;
    product_ = 1.0;
    set_rate();
  }
  // Exact speed bound, new split speed and fast list (hard spheres).
  void refresh_bound() {
    if (mixture_) {
      mixture_refresh();
      return;
    }
    if constexpr (Kernel::rate_depends_on_g) {
      energy_ = 0.5 * p_.mass * majorant_.template refresh<D>(q_, temperature_estimate());
      refresh_energy_low_ = energy_ / refresh_cooling;
      refresh_energy_high_ = energy_ * refresh_cooling;
      next_refresh_ = total_collisions_ + refresh_interval_;
      ++stats_.bound_refreshes;
    }
  }
  // Due when the gas has cooled by 10% since the last refresh (the bound is then ~5% loose),
  // heated by as much (the split speed is then off its optimum), or after refresh_interval_
  // collisions.
  [[nodiscard]] bool refresh_due() const {
    return total_collisions_ >= next_refresh_ || energy_ < refresh_energy_low_ || energy_ > refresh_energy_high_;
  }

  // Draws candidates until one lies before the next time mark, handling the marks passed on the
  // way. Returns true when the run must stop (reason set). A candidate found beyond a mark at
  // which the run stops stays pending (pending_beyond_mark_) and is tested when the run goes on,
  // so that stopping never changes the trajectory.
  bool next_candidate(StopReason& reason) {
    for (;;) {
      if (at_rest_ && !(marks_.time() < never)) {
        reason = StopReason::no_more_events;
        return true;
      }
      if (!pending_beyond_mark_) product_ *= rng_.uniform_open();
      if (product_ >= threshold_) {
        pending_beyond_mark_ = false;
        // Keep the product away from underflow: fold every ~350 candidates.
        if (product_ < fold_limit) fold();
        return false;
      }
      // The candidate lies beyond the mark: the marks come first.
      pending_beyond_mark_ = true;
      bool restarted = false;
      do {
        if (on_time_mark(reason, restarted)) {
          if (restarted) pending_beyond_mark_ = false;  // the rate changed: the candidate is void
          return true;
        }
      } while (product_ < threshold_);
      if (restarted) pending_beyond_mark_ = false;  // draw afresh at the new rate
    }
  }

  // g: the relative velocity at the collision; strain: the shear strain since the records' time
  // (read only when Sheared).
  template <bool Sheared>
  RunResult run_candidates(const StopCondition& stop);
  template <bool Sheared>
  void collide(std::uint32_t i, std::uint32_t j, const Vec<D>& g, double g2, double strain);
  bool sheared_acceptance(Vec<D>& g, double& g2, double& strain);
  void rebase_shear(double t);
  // --- a mixture (md/dsmc/simulation_mixture.hpp) ---
  void setup_mixture();
  RunResult run_mixture(const StopCondition& stop);
  void collide_mixture(std::uint32_t i, std::uint32_t j, const Vec<D>& g, double g2);
  void global_action_mixture(double t);
  void mixture_refresh();
  [[nodiscard]] double mixture_rate();
  [[nodiscard]] bool mixture_raise_bound(std::uint32_t i) {
    const std::uint8_t s = species_[i];
    double w2 = 0.0;
    for (int k = 0; k < D; ++k) w2 += (q_[i].v[k] - u_ref_[k]) * (q_[i].v[k] - u_ref_[k]);
    if (!(w2 > bound_[s] * bound_[s])) return false;
    bound_[s] = std::sqrt(w2);
    return true;
  }
  bool on_collision_mark(StopReason& reason);
  bool on_time_mark(StopReason& reason, bool& restarted);
  void global_action(double t);
  void particle_kicks_until(double t, bool& rate_changed);
  void sync_position(std::uint32_t i, double t) {
    for (int k = 0; k < D; ++k) x_[i][k] += q_[i].v[k] * (t - tx_[i]);
    tx_[i] = t;
  }
  void rebuild_heap();

  // md/common/marks.hpp: the same marks as the engine's, plus the next particle kick of a Poisson
  // thermostat.
  void refresh_marks() {
    double action = never;
    if constexpr (Thermostat::has_global_actions) action = thermo_.next_global_time();
    if constexpr (Thermostat::has_particle_events)
      if (!heap_.empty()) action = std::min(action, heap_.front().first);
    // Sheared: the next rebase of the streaming (md/dsmc/shear_streaming.hpp) is a time mark too.
    if (shear_.on() && !at_rest_) action = std::min(action, shear_.next_rebase());
    marks_.refresh(n_, action);
    set_threshold();
  }

  void load_state(const StateArrays& s);

  static constexpr double never = std::numeric_limits<double>::infinity();
  static constexpr double fold_limit = 0x1.0p-500;
  static constexpr double refresh_cooling = 1.1;
  static constexpr std::size_t lookahead = 16;

  Parameters p_;
  std::size_t n_ = 0;
  std::vector<ParticleRecord<D>> q_;
  std::vector<Vec<D>> x_;  // free-flight positions at local times tx_ (track_positions only)
  std::vector<double> tx_;
  RandomStream rng_;
  Thermostat thermo_;
  Rule rule_;
  Box<D> box_{};
  FoldedPositions<D> folded_;
  ShearStreaming shear_;
  std::vector<Vec<D>> sheared_v_;  // V(t) for the view (sheared runs)
  std::uint64_t sheared_version_ = 0;
  double sheared_time_ = 0.0;
  bool sheared_filled_ = false;
  // Velocity changes so far (collisions, kicks, clock resets): the folded positions are current
  // while their version and time match.
  std::uint64_t state_version_ = 0, view_version_ = 0;
  double view_time_ = 0.0;
  bool view_filled_ = false;
  std::uint32_t threshold_n_ = 0, threshold_n1_ = 0;
  std::array<std::pair<std::uint32_t, std::uint32_t>, lookahead> pairs_{};
  std::size_t pairs_head_ = 0;

  // Candidate clock: the pending candidate is at t_base_ - ln(product_) / rate_.
  double rate_constant_ = 0.0;  // hard spheres: K = chi n sigma_T; Maxwell: the candidate rate N omega / 2
  double rate_ = 0.0;
  double t_base_ = 0.0;
  double product_ = 1.0;
  double threshold_ = 0.0;  // exp(-rate_ (next time mark - t_base_))
  double now_ = 0.0;
  bool pending_beyond_mark_ = false;  // product_ holds a drawn candidate not yet tested
  bool at_rest_ = false;              // the candidate rate is zero

  // Hard spheres: the two-part majorant and the constants of its acceptance tests.
  SpeedSplitMajorant majorant_;
  double share_a_ = 1.0;   // fraction of candidates from part A
  double accept_a_ = 0.0;  // (2 s_c / share_a)^2
  double two_s_ = 0.0;     // 2 s_c
  double accept_b_ = 0.0;  // 2 (u_max - s_c) / (1 - share_a)
  std::uint32_t slots_ = 1, threshold_slots_ = 0;
  // Kinetic energy relative to the majorant's reference velocity (hard spheres; the lab frame for
  // the Maxwell kernel), followed through collisions (whose loss is the same in every frame) and
  // kicks: it decides the refreshes and scales the speed histogram, which a centre-of-mass
  // velocity larger than the thermal speed must not blur (md/dsmc/majorant.hpp).
  double energy_ = 0.0;
  double refresh_energy_low_ = 0.0;     // energy at the last refresh / refresh_cooling
  double refresh_energy_high_ = 0.0;    // energy at the last refresh * refresh_cooling
  std::uint64_t total_collisions_ = 0;  // never reset: schedules the refreshes
  std::uint64_t refresh_interval_ = 1;
  std::uint64_t next_refresh_ = 1;

  Counters ctr_;
  SchemeStats stats_;

  // Per-particle thermostat events: a binary min-heap of (time, particle), one entry per particle.
  std::vector<std::pair<double, std::uint32_t>> heap_;

  // A mixture (p_.mixture): each particle's species, and the candidate classes of the majorant
  // scheme, one per pair of species (docs/dsmc.md, "Mixtures").
  struct PairClass {
    std::uint8_t a = 0, b = 0;  // species, a <= b
    double weight = 0.0;        // chi_ab sigma_T(sigma_ab) W_ab: the class's rate per unit of |g| bound
    double sigma = 0.0;         // sigma_ab
    double cumulative = 0.0;    // sum of the rates of the classes up to this one
  };
  bool mixture_ = false;
  std::size_t S_ = 1;
  std::vector<std::uint8_t> species_;                                  // per particle, identity order
  std::vector<std::uint32_t> first_;                                   // first particle of each species
  std::vector<std::uint32_t> threshold_species_, threshold_species1_;  // Lemire thresholds of N_s and N_s - 1
  std::vector<PairClass> classes_;
  std::vector<double> bound_;  // per species: a bound on |v - u_ref| (hard spheres)
  Vec<D> u_ref_{};             // the mass-averaged velocity at the last refresh
  double mean_mass_ = 1.0, mean_sigma_ = 1.0;

  MarkSchedule<D> marks_;
};

}  // namespace haff::md::dsmc

#include "md/dsmc/simulation_impl.hpp"
#include "md/dsmc/simulation_mixture.hpp"
