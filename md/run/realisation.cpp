#include "md/run/realisation.hpp"

#include <algorithm>
#include <chrono>
#include <memory>
#include <string>
#include <tuple>
#include <utility>

#include <fmt/format.h>

#include "md/edmd/collapse.hpp"
#include "md/init/initial_state.hpp"
#include "md/run/engine_types.hpp"

namespace haff::md::run {

const char* name(Phase p) {
  return p == Phase::equilibration ? "equilibration" : "production";
}

Interrupted::Interrupted(std::int64_t r)
    : std::runtime_error(fmt::format("realisation {} was interrupted", r)), realisation(r) {}

void insert(io::EnsembleResults& results, const RealisationResult& r) {
  if (r.observables.size() != results.observables.size() || r.dynamics.size() != results.dynamics.size())
    throw std::invalid_argument(fmt::format("realisation {}: records do not match the layout", r.realisation));
  for (std::size_t k = 0; k < r.observables.size(); ++k) {
    results.observables[k].values.insert(r.realisation, r.observables[k].values);
    results.observables[k].other_clock.insert(r.realisation, r.observables[k].other_clock);
  }
  for (std::size_t k = 0; k < r.dynamics.size(); ++k)
    results.dynamics[k].values.insert(r.realisation, r.dynamics[k].values);
}

namespace {

StopCondition production_stop(const config::ProductionConfig& p) {
  StopCondition s;
  if (p.tau_max) s.tau = *p.tau_max;
  if (p.t_max) s.time = *p.t_max;
  if (p.collisions_max) s.collisions = static_cast<std::uint64_t>(*p.collisions_max);
  return s;
}

// Production progress in [0, 1]: the largest share of whichever ends are set.
double production_share(const config::ProductionConfig& p, double tau, double t, std::uint64_t collisions) {
  double f = 0.0;
  if (p.tau_max) f = std::max(f, tau / *p.tau_max);
  if (p.t_max) f = std::max(f, t / *p.t_max);
  if (p.collisions_max) f = std::max(f, static_cast<double>(collisions) / static_cast<double>(*p.collisions_max));
  return std::clamp(f, 0.0, 1.0);
}

// Work of each phase in collisions per particle (the cost of a run is about proportional to its
// collisions); with only t_max known, production counts as long as the equilibration.
double production_weight(const config::RunConfig& c) {
  if (c.production.tau_max) return *c.production.tau_max;
  if (c.production.collisions_max)
    return 2.0 * static_cast<double>(*c.production.collisions_max) / static_cast<double>(c.system.N);
  return std::max(c.equilibration.tau, 1.0);
}

// One realisation on any solver: EngineType is Engine<D, Rule, Thermostat> or
// dsmc::Simulation<D, Kernel, Thermostat>, built and reconfigured through SolverOps.
template <class EngineType>
class RealisationRun {
 public:
  using Ops = SolverOps<EngineType>;
  static constexpr int D = Ops::dimension;

  RealisationRun(const RunPlan& plan, std::int64_t realisation, const RealisationOptions& options)
      : plan_(plan), c_(plan.config), r_(realisation), options_(options), started_(Clock::now()) {
    const auto N = static_cast<std::size_t>(c_.system.N);
    chunk_ = options.chunk_events > 0 ? options.chunk_events : std::clamp<std::uint64_t>(N / 2, 10'000, 500'000);
    if (options.resume)
      restore(*options.resume);
    else
      build();
    const auto [collisions, events] = totals_so_far();
    baseline_collisions_ = collisions;
    baseline_events_ = events;
  }

  RealisationResult run() {
    if (phase_ == Phase::equilibration) {
      if (c_.equilibration.tau > 0.0) run_phase(StopCondition::at_tau(c_.equilibration.tau));
      equilibration_collisions_ = engine_->counters().collisions;
      equilibration_events_ = engine_->counters().events;
      // The paper's protocol: production starts from the equilibrated state with the clock at 0.
      engine_->reset_clock();
      Ops::start_production(*engine_, c_);
      engine_->start_thermostat();
      phase_ = Phase::production;
      make_recorders();
      const View<D> view = engine_->view();
      for (auto& rec : recorders_) rec->start(view);
      if (snapshots_) snapshots_->start(view);
    }
    run_phase(production_stop(c_.production));
    return result();
  }

 private:
  using Clock = std::chrono::steady_clock;

  void build() {
    engine_ = Ops::build(c_, r_);
    phase_ = Phase::equilibration;
  }

  void restore(const StateArrays& s) {
    if (s.scalar<std::int64_t>("run/realisation") != r_)
      throw std::runtime_error(fmt::format("checkpoint state of realisation {} given to realisation {}",
                                           s.scalar<std::int64_t>("run/realisation"), r_));
    engine_ = Ops::restore(s, c_, r_);
    phase_ = s.scalar<std::int64_t>("run/phase") == 0 ? Phase::equilibration : Phase::production;
    const auto& eq = s.get<std::uint64_t>("run/equilibration", 2);
    equilibration_collisions_ = eq[0];
    equilibration_events_ = eq[1];
    wall_before_ = s.scalar<double>("run/wall_s");
    if (phase_ == Phase::production) {
      make_recorders();
      for (std::size_t k = 0; k < recorders_.size(); ++k) recorders_[k]->load(s, "recorder/" + std::to_string(k));
      if (snapshots_) snapshots_->load(s, "recorder/snapshots");
    }
  }

  void make_recorders() {
    for (const auto& p : plan_.recorders) {
      recorders_.push_back(p.entry->make<D>(p.setup));
      engine_->add_observer(*recorders_.back());
    }
    if (r_ == c_.ensemble.first && !plan_.snapshots.empty()) {
      snapshots_ = std::make_unique<SnapshotRecorder<D>>(md::Clock::tau, plan_.snapshots);
      engine_->add_observer(*snapshots_);
    }
  }

  void run_phase(const StopCondition& stop) {
    for (;;) {
      StopCondition chunk = stop;
      chunk.events = engine_->counters().events + chunk_;
      const double time_before = engine_->time();
      const std::uint64_t collisions_before = engine_->counters().collisions;
      try {
        if (engine_->run(chunk).reason != StopReason::events) return;
      } catch (const InelasticCollapse& e) {
        throw e.with_advice(collapse_advice(time_before, collisions_before));
      }
      poll();
    }
  }

  // What to do about an inelastic collapse (the engines say only what they saw): the TC model,
  // unless the run already uses it or the viscoelastic rule.
  [[nodiscard]] std::string collapse_advice(double time_before, std::uint64_t collisions_before) const {
    if (phase_ == Phase::production && c_.production.rule == config::CollisionRule::named("viscoelastic"))
      return viscoelastic_collapse_advice();
    if (phase_ == Phase::production && c_.production.rule == config::CollisionRule::named("tc"))
      return tc_collapse_advice(time_before, collisions_before);
    return "Use the TC model (rule \"tc\") or a larger restitution coefficient.";
  }

  // The viscoelastic rule collapses only when the damping is strong at every accessible speed.
  [[nodiscard]] std::string viscoelastic_collapse_advice() const {
    return fmt::format(
        "With production.rule = \"viscoelastic\" (production.viscoelastic_b = {}): lower "
        "production.viscoelastic_b or add the TC model with production.t_c{}.",
        c_.production.viscoelastic_b.value_or(0.0),
        c_.production.t_c ? fmt::format(" (now {}, too small)", *c_.production.t_c) : "");
  }

  // Under the TC model a collapse means that t_c is too short for this density and restitution:
  // the advice gives a t_c from the mean time between two collisions of a particle, measured over
  // the last chunk of events (or the whole production phase when that chunk had none).
  [[nodiscard]] std::string tc_collapse_advice(double time_before, std::uint64_t collisions_before) const {
    const double N = static_cast<double>(c_.system.N);
    const auto collisions = engine_->counters().collisions;
    double interval = collisions > collisions_before ? N * (engine_->time() - time_before) /
                                                           (2.0 * static_cast<double>(collisions - collisions_before))
                                                     : 0.0;
    if (!(interval > 0.0) && collisions > 0) interval = N * engine_->time() / (2.0 * static_cast<double>(collisions));
    const double tc = c_.production.t_c.value_or(0.0);
    std::string advice = fmt::format(
        "production.t_c = {} is too small for this density and restitution (production.r = {}): the measured "
        "mean time between two collisions of a particle is {:.4g}",
        tc, c_.production.r, interval);
    // 10^-3 collision intervals leaves a dilute gas all but unchanged; beyond a tenth of the
    // interval the TC model changes the gas it is meant to protect.
    const double suggested = std::max(10.0 * tc, 1e-3 * interval);
    if (interval > 0.0 && suggested <= 0.1 * interval)
      advice += fmt::format("; try production.t_c = {:.3g}", suggested);
    else
      advice += "; a t_c that prevents this collapse would change the gas: raise production.r instead";
    return advice + ".";
  }

  // Collisions and events of both phases so far.
  [[nodiscard]] std::pair<std::uint64_t, std::uint64_t> totals_so_far() const {
    const bool production = phase_ == Phase::production;
    return {engine_->counters().collisions + (production ? equilibration_collisions_ : 0),
            engine_->counters().events + (production ? equilibration_events_ : 0)};
  }

  [[nodiscard]] double wall_s() const {
    return wall_before_ + std::chrono::duration<double>(Clock::now() - started_).count();
  }

  [[nodiscard]] RealisationProgress progress() const {
    RealisationProgress p;
    p.realisation = r_;
    p.phase = phase_;
    p.tau = engine_->tau();
    p.time = engine_->time();
    p.temperature = shown_temperature();
    const auto& ctr = engine_->counters();
    const bool production = phase_ == Phase::production;
    std::tie(p.collisions, p.events) = totals_so_far();
    p.collisions_here = p.collisions - baseline_collisions_;
    p.events_here = p.events - baseline_events_;
    const double weq = c_.equilibration.tau, wp = production_weight(c_);
    const double done =
        production ? weq + wp * production_share(c_.production, p.tau, p.time, ctr.collisions) : std::min(p.tau, weq);
    p.fraction = std::clamp(done / (weq + wp), 0.0, 1.0);
    return p;
  }

  // The temperature shown in progress reports. It costs an O(N) pass over the velocities, which at
  // DSMC's 0.1 us per collision would double a run if taken at every poll (every N/2 events): it
  // is refreshed at most once per second of wall time, and at a change of phase. Results never use
  // it (RealisationTotals measure afresh).
  [[nodiscard]] double shown_temperature() const {
    const auto now = Clock::now();
    if (!temperature_shown_ || temperature_phase_ != phase_ || now - temperature_at_ >= std::chrono::seconds(1)) {
      temperature_ = engine_->view().temperature();
      temperature_shown_ = true;
      temperature_phase_ = phase_;
      temperature_at_ = now;
    }
    return temperature_;
  }

  void poll() {
    if (options_.control == nullptr) return;
    const Request q = options_.control->poll(progress());
    if (q == Request::proceed) return;
    options_.control->deposit(r_, state());
    if (q == Request::stop) throw Interrupted(r_);
  }

  [[nodiscard]] StateArrays state() const {
    StateArrays s = engine_->save_state();
    s.put_scalar("run/realisation", r_);
    s.put_scalar("run/phase", std::int64_t{phase_ == Phase::production ? 1 : 0});
    s.put("run/equilibration", std::vector<std::uint64_t>{equilibration_collisions_, equilibration_events_});
    s.put_scalar("run/wall_s", wall_s());
    for (std::size_t k = 0; k < recorders_.size(); ++k) recorders_[k]->save(s, "recorder/" + std::to_string(k));
    if (snapshots_) snapshots_->save(s, "recorder/snapshots");
    return s;
  }

  RealisationResult result() const {
    RealisationResult out;
    out.realisation = r_;
    out.observables.resize(plan_.layout.observables.size());
    out.dynamics.resize(plan_.layout.dynamics.size());
    for (std::size_t k = 0; k < recorders_.size(); ++k) {
      const RecorderPlan& p = plan_.recorders[k];
      auto records = recorders_[k]->records();
      if (records.size() != p.count)
        throw std::logic_error(
            fmt::format("recorder {} gave {} records for {} series", p.entry->name, records.size(), p.count));
      for (std::size_t j = 0; j < p.count; ++j)
        (p.dynamics ? out.dynamics : out.observables)[p.first + j] = std::move(records[j]);
    }
    if (snapshots_) out.snapshots = snapshots_->frames();
    const View<D> v = engine_->view();
    auto& t = out.totals;
    t.production_collisions = engine_->counters().collisions;
    t.production_events = engine_->counters().events;
    t.collisions = t.production_collisions + equilibration_collisions_;
    t.events = t.production_events + equilibration_events_;
    t.tau = v.tau();
    t.time = v.time();
    t.temperature = v.temperature();
    t.wall_s = wall_s();
    out.collisions_here = t.collisions - baseline_collisions_;
    out.events_here = t.events - baseline_events_;
    return out;
  }

  const RunPlan& plan_;
  const config::RunConfig& c_;
  std::int64_t r_;
  RealisationOptions options_;
  std::uint64_t chunk_ = 0;
  std::unique_ptr<EngineType> engine_;
  Phase phase_ = Phase::equilibration;
  std::vector<std::unique_ptr<Recorder<D>>> recorders_;
  std::unique_ptr<SnapshotRecorder<D>> snapshots_;
  std::uint64_t equilibration_collisions_ = 0, equilibration_events_ = 0;
  std::uint64_t baseline_collisions_ = 0, baseline_events_ = 0;
  double wall_before_ = 0.0;
  Clock::time_point started_;
  mutable bool temperature_shown_ = false;  // shown_temperature()'s cache
  mutable Phase temperature_phase_ = Phase::equilibration;
  mutable double temperature_ = 0.0;
  mutable Clock::time_point temperature_at_{};
};

}  // namespace

RealisationResult run_realisation(const RunPlan& plan, std::int64_t realisation, const RealisationOptions& options) {
  return dispatch_simulation(
      plan.config, [&]<class Simulation>() { return RealisationRun<Simulation>(plan, realisation, options).run(); });
}

}  // namespace haff::md::run
