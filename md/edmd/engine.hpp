#pragma once
// The event-driven engine: identical hard spheres (D = 3) or disks (D = 2) in a periodic box.
//
// Algorithm (docs/engine.md has the full account and the invariants that make it exact):
//  - Lazy particles: velocities are always current; a position is stored at the particle's local
//    time and brought up to date only when the particle has an event (or on the fly, for a pair
//    check or an observer).
//  - Cells of edge >= sigma; a particle's cell changes only at its crossing events.
//  - One event per particle: the earliest collision found among the pairs it has checked since its
//    velocity last changed, or its next cell crossing, whichever is earlier. A crossing checks only
//    the layer of cells that just became adjacent and keeps the earlier collision candidate.
//  - A collision prediction records the partner's velocity-change count; a popped collision whose
//    partner has changed since is void, and the particle predicts afresh (lazy invalidation).
//  - A bucketed calendar queue with a total order on (time, particle index).
//
// The engine is a template on the dimension, the collision rule (md/rules/) and the thermostat
// (md/thermostats/): the hot loop has no virtual calls. Observers (md/observers/) are called
// only at their sample points. md/edmd/engine.cpp instantiates the standard combinations. The
// frame around the event loop (marks, observers, collapse, checkpoint header, the loop itself) is
// the windowed scheme's too (md/edmd/frame.hpp); the collision law is md/rules/collision_law.hpp.

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "md/common/box.hpp"
#include "md/common/counters.hpp"
#include "md/common/cpu_time.hpp"
#include "md/common/huge_buffer.hpp"
#include "md/common/initial_state.hpp"
#include "md/common/observer.hpp"
#include "md/common/permute.hpp"
#include "md/common/state_arrays.hpp"
#include "md/common/stop.hpp"
#include "md/common/vec.hpp"
#include "md/common/view.hpp"
#include "md/edmd/calendar.hpp"
#include "md/edmd/cells.hpp"
#include "md/edmd/frame.hpp"
#include "md/edmd/options.hpp"
#include "md/edmd/particles.hpp"
#include "md/edmd/predict.hpp"
#include "md/rules/collision_law.hpp"
#include "md/thermostats/none.hpp"

namespace haff::md {

// What the cell scheme reports beyond md::Counters (scheme_stats()): its grid and the CPU time of
// global thermostat actions, the kick itself (positions brought up to date, velocities kicked,
// centre of mass summed) and the prediction of every particle's events that follows. Not part of
// the saved state.
struct CellSchemeStats {
  static constexpr const char* scheme = "cells";
  double cell_edge = 0.0;
  std::uint64_t timed_global_actions = 0;
  double kick_seconds = 0.0;
  double predict_seconds = 0.0;
};

template <int D, class Rule, class Thermostat = NoThermostat<D>>
class Engine : public EventFrame<D, Rule, Thermostat> {
  using Frame = EventFrame<D, Rule, Thermostat>;
  friend Frame;

 public:
  Engine(const InitialState<D>& init, Rule rule, Thermostat thermostat = {}, EngineOptions options = {})
      : Frame(init, std::move(rule), std::move(thermostat), options, std::size_t{1} << 31, "cells") {
    allocate();
    for (std::size_t i = 0; i < n_; ++i) {
      Particle<D>& q = hot(i);
      for (int k = 0; k < D; ++k) {
        q.x[k] = box_.wrap(init.positions[i][k], k);
        q.v[k] = init.velocities[i][k];
        slot(i).cell[k] = grid_.coordinate_of(q.x[k], k);
      }
      slot(i).cell_lin = grid_.linear(slot(i).cell);
      blk_[i].slot.id = static_cast<std::uint32_t>(i);
    }
    rule_.resize(n_);
    rebuild_cell_lists();
    this->reject_overlap(check_overlaps());
    next_reorder_ = reorder_interval();
    predict_all();
  }

  // Restores an engine saved by save_state(); the rule and thermostat objects are overwritten by
  // their saved state. Continues bit for bit where the saved engine stood.
  Engine(const StateArrays& s, Rule rule, Thermostat thermostat = {}, EngineOptions options = {})
      : Frame(std::move(rule), std::move(thermostat), options) {
    load_state(s);
  }

  // --- running -----------------------------------------------------------------------------------
  RunResult run(const StopCondition& stop) { return this->run_events(*this, stop); }

  // Starts the production clock: t and tau (and all counters) restart from 0, all stored times
  // shift by -t. The paper's protocol calls this after the elastic equilibration.
  void reset_clock();
  // Thermostat actions start at the current time (the first global action at now + dt).
  void start_thermostat() {
    thermo_.start(now_, ids_in_memory_order());
    refresh_horizon_and_repredict();
  }
  void stop_thermostat() {
    thermo_.stop();
    refresh_horizon_and_repredict();
  }

  // --- inspection (the rest is the frame's) --------------------------------------------------------
  [[nodiscard]] View<D> view() const { return view_at(now_); }
  [[nodiscard]] const CellGrid<D>& grid() const { return grid_; }
  [[nodiscard]] CellSchemeStats scheme_stats() const {
    CellSchemeStats s = timing_;
    s.cell_edge = grid_.edge[0];
    return s;
  }
  // Bytes held by the per-particle and per-cell arrays.
  [[nodiscard]] std::size_t memory_bytes() const;

  // O(N) check over neighbouring cells: the closest pair at the current time, flagged when closer
  // than sigma (1 - tolerance). Round-off leaves touching pairs within ~1e-15 of sigma.
  [[nodiscard]] OverlapReport check_overlaps(double tolerance = 1e-10) const;

  // --- checkpoints -------------------------------------------------------------------------------
  [[nodiscard]] StateArrays save_state() const;

 private:
  using Frame::box_, Frame::sigma_, Frame::sigma2_, Frame::mass_, Frame::n_, Frame::rule_, Frame::thermo_,
      Frame::options_, Frame::now_, Frame::ctr_, Frame::total_events_, Frame::collapse_, Frame::marks_;

  // --- the frame's hooks (md/edmd/frame.hpp) ----------------------------------------------------------
  [[nodiscard]] NextEvent next_event() {
    const std::uint32_t i = queue_.top();
    if (i == Calendar<BlockLinks>::none) return {};
    return {i, slot(i).time};
  }
  void process(const NextEvent& e) {
    queue_.pop();
    // Memory latency dominates at large N: start fetching the particles of the next events.
    queue_.upcoming(3, [&](std::uint32_t j) { prefetch(&blk_[j].hot); });
    dispatch(e.particle, e.time);
  }
  void after_event() {
    if (total_events_ >= next_reorder_) reorder();
  }
  void on_empty() {}  // never called: nothing comes before `never`
  [[nodiscard]] std::uint32_t id(std::uint32_t i) const { return blk_[i].slot.id; }
  [[nodiscard]] std::uint32_t partner(std::uint32_t i) const { return slot(i).partner; }

  // ------------------------------------------------------------------------------------------------

  void allocate() {
    const double density = static_cast<double>(n_) / box_.volume();
    const double edge = options_.cell_edge > 0.0 ? options_.cell_edge : default_cell_edge<D>(density, sigma_);
    grid_ = CellGrid<D>::make(box_, sigma_, edge);
    build_axis_tables();
    blk_ = BlockArray<D>(n_);
    image_.assign(n_, std::array<std::int32_t, D>{});
    queue_ = Calendar<BlockLinks>(BlockLinks{blk_.data()}, static_cast<std::uint32_t>(n_));
    head_.assign(static_cast<std::size_t>(grid_.total()), -1);
    this->configure_collapse();
  }

  [[nodiscard]] std::uint64_t reorder_interval() const {
    if (!(options_.reorder_events_per_particle > 0.0)) return std::numeric_limits<std::uint64_t>::max();
    return static_cast<std::uint64_t>(options_.reorder_events_per_particle * static_cast<double>(n_)) + 1;
  }

  Particle<D>& hot(std::uint32_t i) { return blk_[i].hot; }
  const Particle<D>& hot(std::uint32_t i) const { return blk_[i].hot; }
  EventSlot<D>& slot(std::uint32_t i) { return blk_[i].slot; }
  const EventSlot<D>& slot(std::uint32_t i) const { return blk_[i].slot; }
  [[nodiscard]] std::vector<std::uint32_t> ids_in_memory_order() const {
    std::vector<std::uint32_t> ids(n_);
    for (std::uint32_t i = 0; i < n_; ++i) ids[i] = blk_[i].slot.id;
    return ids;
  }

  [[nodiscard]] View<D> view_at(double t) const {
    View<D> v(block_arrays<D>(blk_.data(), image_.data()), n_, box_, sigma_, mass_, t, ctr_);
    if constexpr (requires { rule_.spins(); }) v.set_spins(rule_.spins());
    return v;
  }

  // Brings particle i's stored position to time t.
  void sync(std::uint32_t i, double t) {
    Particle<D>& q = hot(i);
    const double dt = t - q.t;
    for (int k = 0; k < D; ++k) q.x[k] += q.v[k] * dt;
    q.t = t;
  }

  [[nodiscard]] std::int32_t cell_index(std::uint32_t i) const { return slot(i).cell_lin; }

  void rebuild_cell_lists() {
    std::fill(head_.begin(), head_.end(), -1);
    // Insert in decreasing index order so each list runs in increasing memory order.
    for (std::size_t k = n_; k-- > 0;) {
      const std::int32_t c = cell_index(static_cast<std::uint32_t>(k));
      hot(k).next = head_[c];
      head_[c] = static_cast<std::int32_t>(k);
    }
    rebuild_occupancy();
  }
  void cell_remove(std::uint32_t i, std::int32_t c) {
    std::int32_t* link = &head_[c];
    while (*link != static_cast<std::int32_t>(i)) link = &hot(*link).next;
    *link = hot(i).next;
    if (head_[c] < 0) occupied_[static_cast<std::size_t>(c) >> 6] &= ~(std::uint64_t{1} << (c & 63));
  }
  void cell_insert(std::uint32_t i, std::int32_t c) {
    hot(i).next = head_[c];
    head_[c] = static_cast<std::int32_t>(i);
    occupied_[static_cast<std::size_t>(c) >> 6] |= std::uint64_t{1} << (c & 63);
  }
  [[nodiscard]] bool is_occupied(std::int32_t c) const {
    return (occupied_[static_cast<std::size_t>(c) >> 6] >> (c & 63)) & 1u;
  }
  // Occupancy bits of the three consecutive cells c, c + 1, c + 2 (all in range), in one or two
  // word reads instead of three.
  [[nodiscard]] std::uint32_t occupied_run3(std::int32_t c) const {
    const auto w = static_cast<std::size_t>(c) >> 6;
    const unsigned offset = static_cast<unsigned>(c) & 63u;
    std::uint64_t bits = occupied_[w] >> offset;
    if (offset > 61) bits |= occupied_[w + 1] << (64 - offset);
    return static_cast<std::uint32_t>(bits & 7u);
  }
  // One bit per cell, set when its list is not empty: tens of kB to a few MB, so it stays in the
  // core's cache while the head array (32 times larger) would not; empty cells, about three in
  // four at n = 0.02, then cost no memory access at all.
  void rebuild_occupancy() {
    occupied_.assign((head_.size() + 63) / 64, 0);
    for (std::size_t c = 0; c < head_.size(); ++c)
      if (head_[c] >= 0) occupied_[c >> 6] |= std::uint64_t{1} << (c & 63);
  }

  // Neighbours of cell coordinate c along axis k, for offsets -1, 0, +1: their contribution to
  // the linear cell index, and the periodic shift that maps a neighbour's stored coordinate to the
  // image adjacent to c; and the cell's boundaries. Tabulated once per grid (a few kB).
  struct Axis {
    std::array<std::int32_t, 3> lin;
    std::array<double, 3> shift;
    double lower, upper;
    bool run;  // x only: the three neighbours are consecutive cells (no wrap), see scan_cells
  };
  // x - shift for the three neighbour offsets of an axis: a particle's position relative to each
  // neighbour cell's periodic image.
  static std::array<double, 3> shifted(double x, const Axis& a) {
    return {x - a.shift[0], x - a.shift[1], x - a.shift[2]};
  }
  // Base-3 digits of m < 27 (m = d0 + 3 d1 + 9 d2): the offset indices of neighbour cell m.
  static constexpr std::array<std::array<std::uint8_t, 3>, 27> digits3 = [] {
    std::array<std::array<std::uint8_t, 3>, 27> t{};
    for (int m = 0; m < 27; ++m)
      t[static_cast<std::size_t>(m)] = {static_cast<std::uint8_t>(m % 3), static_cast<std::uint8_t>((m / 3) % 3),
                                        static_cast<std::uint8_t>(m / 9)};
    return t;
  }();

  void build_axis_tables() {
    stride_[0] = 1;
    for (int k = 1; k < D; ++k) stride_[k] = stride_[k - 1] * grid_.count[k - 1];
    for (int k = 0; k < D; ++k) {
      const std::int32_t n = grid_.count[k];
      axis_table_[k].resize(static_cast<std::size_t>(n));
      for (std::int32_t c = 0; c < n; ++c) {
        Axis& a = axis_table_[k][static_cast<std::size_t>(c)];
        for (int o = 0; o < 3; ++o) {
          std::int32_t b = c + o - 1;
          double sh = 0.0;
          if (b < 0) {
            b += n;
            sh = -box_.edge[k];
          } else if (b >= n) {
            b -= n;
            sh = box_.edge[k];
          }
          a.lin[o] = b * stride_[k];
          a.shift[o] = sh;
        }
        a.lower = grid_.lower(c, k);
        a.upper = grid_.upper(c, k);
        a.run = k == 0 && a.lin[0] + 1 == a.lin[1] && a.lin[1] + 1 == a.lin[2];
      }
    }
  }
  [[nodiscard]] const Axis& axis(int k, std::int32_t c) const { return axis_table_[k][static_cast<std::size_t>(c)]; }

  // Best collision candidate of particle i during a scan, in absolute time.
  struct Candidate {
    double time;
    std::uint32_t partner;
  };

  static void prefetch(const void* p) { __builtin_prefetch(p, 0, 3); }

  // Pair check of i with j: `origin` is i's position (synced to now_) minus the periodic shift of
  // j's cell, so that j's stored position needs no shift; improves `best`.
  void check_pair(const Vec<D>& origin, const Vec<D>& vi, std::uint32_t j, Candidate& best) const {
    const Particle<D>& pj = hot(j);
    const double dtj = now_ - pj.t;
    Vec<D> r, v;
    for (int k = 0; k < D; ++k) {
      v[k] = pj.v[k] - vi[k];
      r[k] = (pj.x[k] + pj.v[k] * dtj) - origin[k];
    }
    const double dt = contact_time_before<D>(r, v, sigma2_, best.time - now_);
    if (dt == never) return;
    const double t = now_ + dt;
    if (t < best.time || (t == best.time && j < best.partner)) best = Candidate{t, j};
  }

  // Scans M cells: the head of every non-empty cell is read and its first particle prefetched
  // before any pair is checked, so the memory accesses of different cells overlap instead of
  // queueing behind unpredictable "is this cell empty" branches. origin_of(k) gives i's position
  // minus the periodic shift of cell k (see check_pair). With Runs, the cells come in runs of three
  // consecutive indices (cell[3r + 1] = cell[3r] + 1, cell[3r + 2] = cell[3r] + 2: a row along x
  // that does not wrap), whose occupancy is read three bits at a time.
  template <int M, bool Runs, class OriginOf>
  void scan_cells(std::uint32_t i, std::uint32_t skip, const std::array<std::int32_t, M>& cell, OriginOf&& origin_of,
                  Candidate& best) const {
    std::uint32_t mask = 0;
    if constexpr (Runs) {
      static_assert(M % 3 == 0);
      for (int r = 0; r < M / 3; ++r) mask |= occupied_run3(cell[3 * r]) << (3 * r);
    } else {
      for (int k = 0; k < M; ++k) mask |= static_cast<std::uint32_t>(is_occupied(cell[k])) << k;
    }
    std::array<std::int32_t, M> first;
    for (std::uint32_t m = mask; m != 0; m &= m - 1) {
      const int k = std::countr_zero(m);
      first[k] = head_[cell[k]];
      prefetch(&blk_[first[k]].hot);
    }
    const Vec<D>& vi = hot(i).v;
    for (std::uint32_t m = mask; m != 0; m &= m - 1) {
      const int k = std::countr_zero(m);
      const Vec<D> origin = origin_of(k);
      for (std::int32_t js = first[k]; js >= 0; js = hot(js).next) {
        const auto j = static_cast<std::uint32_t>(js);
        if (j != i && j != skip) check_pair(origin, vi, j, best);
      }
    }
  }

  // Full prediction for i, synced to now_: the earliest collision over its 3^D neighbour cells
  // (up to the horizon) and its crossing.
  void predict(std::uint32_t i, std::uint32_t skip) {
    EventSlot<D>& e = slot(i);
    Candidate best{horizon_, no_particle};
    const Axis& ax = axis(0, e.cell[0]);
    const Axis& ay = axis(1, e.cell[1]);
    if constexpr (D == 3) {
      const Axis& az = axis(2, e.cell[2]);
      std::array<std::int32_t, 27> cell;
      int k = 0;
      for (int oz = 0; oz < 3; ++oz)
        for (int oy = 0; oy < 3; ++oy) {
          const std::int32_t row = az.lin[oz] + ay.lin[oy];
          for (int ox = 0; ox < 3; ++ox) cell[k++] = row + ax.lin[ox];
        }
      const Vec<3>& x = hot(i).x;
      const std::array<double, 3> sx = shifted(x[0], ax), sy = shifted(x[1], ay), sz = shifted(x[2], az);
      const auto origin = [&](int m) {
        const auto& d = digits3[static_cast<std::size_t>(m)];
        return Vec<3>{sx[d[0]], sy[d[1]], sz[d[2]]};
      };
      if (ax.run)
        scan_cells<27, true>(i, skip, cell, origin, best);
      else
        scan_cells<27, false>(i, skip, cell, origin, best);
    } else {
      std::array<std::int32_t, 9> cell;
      int k = 0;
      for (int oy = 0; oy < 3; ++oy)
        for (int ox = 0; ox < 3; ++ox) cell[k++] = ay.lin[oy] + ax.lin[ox];
      const Vec<2>& x = hot(i).x;
      const auto origin = [&](int m) { return Vec<2>{x[0] - ax.shift[m % 3], x[1] - ay.shift[m / 3]}; };
      if (ax.run)
        scan_cells<9, true>(i, skip, cell, origin, best);
      else
        scan_cells<9, false>(i, skip, cell, origin, best);
    }
    set_candidate(i, best);
    compute_crossing(i);
  }

  void set_candidate(std::uint32_t i, const Candidate& best) {
    EventSlot<D>& e = slot(i);
    if (best.partner == no_particle) {
      e.collision = never;
      e.partner = no_particle;
    } else {
      e.collision = best.time;
      e.partner = best.partner;
      e.partner_count = hot(best.partner).count;
    }
  }

  // Time at which i (at its local time) leaves its cell, and through which face.
  void compute_crossing(std::uint32_t i) {
    const Particle<D>& q = hot(i);
    EventSlot<D>& e = slot(i);
    double best = never;
    int face = 0;
    for (int k = 0; k < D; ++k) {
      const Axis& a = axis(k, e.cell[k]);
      const double vk = q.v[k];
      if (vk > 0.0) {
        const double dt = (a.upper - q.x[k]) / vk;
        if (dt < best) {
          best = dt;
          face = 2 * k + 1;
        }
      } else if (vk < 0.0) {
        const double dt = (a.lower - q.x[k]) / vk;
        if (dt < best) {
          best = dt;
          face = 2 * k;
        }
      }
    }
    // Round-off can leave x a hair beyond the face it is moving towards: cross now.
    e.crossing = q.t + (best > 0.0 ? best : 0.0);
    e.crossing_face = static_cast<std::int8_t>(face);
  }

  [[nodiscard]] double event_key(std::uint32_t i) const {
    const EventSlot<D>& e = slot(i);
    double key = std::min(e.collision, e.crossing);
    if constexpr (Thermostat::has_particle_events) key = std::min(key, thermo_.particle_time(i));
    return key;
  }
  // Files i's (new) event in the calendar: events beyond the horizon and `never` stay out.
  void schedule(std::uint32_t i) {
    EventSlot<D>& e = slot(i);
    if (e.calendar_bucket != calendar_absent) queue_.remove(i);
    const double key = event_key(i);
    if (key <= horizon_ && key < never) {
      e.time = key;
      queue_.insert(i);
    }
  }

  // Predicts every particle afresh (start, restore, thermostat actions) and rebuilds the calendar.
  void predict_all() {
    for (std::uint32_t i = 0; i < n_; ++i) sync(i, now_);
    predict_all_pairs();
    rebuild_queue();
  }

  // Offers the collision of i and j at time t to both: each keeps it if it is earlier than its
  // candidate (ties to the lower partner index, as in a particle-by-particle prediction).
  void offer(std::uint32_t a, std::uint32_t b, double t) {
    EventSlot<D>& e = slot(a);
    if (t < e.collision || (t == e.collision && b < e.partner)) {
      e.collision = t;
      e.partner = b;
      e.partner_count = hot(b).count;
    }
  }

  // Predicts every particle (all synced to now_) by visiting each pair of particles in
  // neighbouring cells once, cell by cell: half the pair checks of predicting particle by
  // particle, in memory order after a reorder. Used at the start and after every global
  // thermostat action, where it is the dominant cost of a kick.
  // With `schedule_all`, the calendar (already reset) receives every particle's event in the
  // final pass, which touches every particle anyway.
  void predict_all_pairs(const Vec<D>* remove_velocity = nullptr, bool schedule_all = false) {
    for (std::uint32_t i = 0; i < n_; ++i) {
      if (remove_velocity != nullptr)
        for (int k = 0; k < D; ++k) hot(i).v[k] -= (*remove_velocity)[k];
      EventSlot<D>& e = slot(i);
      e.collision = horizon_;
      e.partner = no_particle;
      compute_crossing(i);
    }
    // Forward half of the neighbour offsets (index 1 = offset 0): lexicographically positive.
    constexpr int forward = D == 3 ? 13 : 4;
    std::array<std::array<int, 3>, forward> off{};
    {
      int m = 0;
      for (int oz = (D == 3 ? 0 : 1); oz <= (D == 3 ? 2 : 1); ++oz)
        for (int oy = 0; oy < 3; ++oy)
          for (int ox = 0; ox < 3; ++ox) {
            const int dz = oz - 1, dy = oy - 1, dx = ox - 1;
            if (dz > 0 || (dz == 0 && dy > 0) || (dz == 0 && dy == 0 && dx > 0)) off[m++] = {ox, oy, oz};
          }
    }
    const std::int32_t nx = grid_.count[0];
    const std::int32_t rows = static_cast<std::int32_t>(grid_.total() / nx);
    for (std::int32_t row = 0; row < rows; ++row) {
      const std::int32_t cy = row % grid_.count[1];
      const std::int32_t cz = D == 3 ? row / grid_.count[1] : 0;
      const Axis& ay = axis(1, cy);
      const Axis* az = D == 3 ? &axis(D - 1, cz) : nullptr;
      // Occupied cells of this row, found word by word in the bitmap.
      const std::int32_t first = row * nx, last = first + nx;
      for (std::int32_t w = first >> 6; w <= (last - 1) >> 6; ++w) {
        std::uint64_t bits = occupied_[static_cast<std::size_t>(w)];
        const std::int32_t lo = std::max(first, w << 6), hi = std::min(last, (w + 1) << 6);
        if (lo > (w << 6)) bits &= ~std::uint64_t{0} << (lo - (w << 6));
        if (hi < ((w + 1) << 6)) bits &= (std::uint64_t{1} << (hi - (w << 6))) - 1;
        for (; bits != 0; bits &= bits - 1) {
          const std::int32_t lin = (w << 6) + std::countr_zero(bits);
          const Axis& ax = axis(0, lin - first);
          // The forward neighbour cells that hold particles, and their shifts.
          std::array<std::int32_t, forward> fcell;
          std::array<std::uint8_t, forward> fo;
          int nf = 0;
          for (int m = 0; m < forward; ++m) {
            std::int32_t f = ax.lin[off[m][0]] + ay.lin[off[m][1]];
            if constexpr (D == 3) f += az->lin[off[m][2]];
            fcell[nf] = f;
            fo[nf] = static_cast<std::uint8_t>(m);
            nf += is_occupied(f) ? 1 : 0;
          }
          for (std::int32_t is = head_[lin]; is >= 0; is = hot(is).next) {
            const auto i = static_cast<std::uint32_t>(is);
            const Particle<D>& pi = hot(i);
            for (std::int32_t js = pi.next; js >= 0; js = hot(js).next)
              pair_at_start(i, static_cast<std::uint32_t>(js), pi.x);
            for (int q = 0; q < nf; ++q) {
              const auto& o = off[fo[q]];
              Vec<D> origin;
              origin[0] = pi.x[0] - ax.shift[o[0]];
              origin[1] = pi.x[1] - ay.shift[o[1]];
              if constexpr (D == 3) origin[2] = pi.x[2] - az->shift[o[2]];
              for (std::int32_t js = head_[fcell[q]]; js >= 0; js = hot(js).next)
                pair_at_start(i, static_cast<std::uint32_t>(js), origin);
            }
          }
        }
      }
    }
    for (std::uint32_t i = 0; i < n_; ++i) {
      EventSlot<D>& e = slot(i);
      if (e.partner == no_particle) e.collision = never;
      if (schedule_all) {
        e.calendar_bucket = calendar_absent;
        schedule(i);
      }
    }
  }
  // Pair check in predict_all_pairs(): both particles synced to now_; origin as in check_pair.
  void pair_at_start(std::uint32_t i, std::uint32_t j, const Vec<D>& origin) {
    const Particle<D>& pi = hot(i);
    const Particle<D>& pj = hot(j);
    Vec<D> r, v;
    for (int k = 0; k < D; ++k) {
      r[k] = pj.x[k] - origin[k];
      v[k] = pj.v[k] - pi.v[k];
    }
    const double limit = std::max(slot(i).collision, slot(j).collision) - now_;
    const double dt = contact_time_before<D>(r, v, sigma2_, limit);
    if (dt == never) return;
    const double t = now_ + dt;
    offer(i, j, t);
    offer(j, i, t);
  }
  void rebuild_queue() {
    // Bucket width ~ 2 / (event rate): the mean time to a particle's next event over N.
    double sum = 0.0;
    std::size_t finite = 0;
    for (std::uint32_t i = 0; i < n_; ++i) {
      const double k = event_key(i);
      if (k <= horizon_ && k < never) {
        sum += k - now_;
        ++finite;
      }
    }
    double width = finite > 0 && sum > 0.0 ? 2.0 * sum / static_cast<double>(finite) / static_cast<double>(n_) : 1.0;
    if (collapse_.event_interval == 0.0 && finite > 0) collapse_.event_interval = sum / static_cast<double>(finite);
    if (measured_rate_ > 0.0) width = 2.0 / measured_rate_;
    queue_.reset(now_, width);
    for (std::uint32_t i = 0; i < n_; ++i) slot(i).calendar_bucket = calendar_absent;
    for (std::uint32_t i = 0; i < n_; ++i) schedule(i);
  }
  void refresh_horizon_and_repredict() {
    if constexpr (Thermostat::has_global_actions && Thermostat::global_action_changes_all) {
      horizon_ = thermo_.next_global_time();
    } else {
      horizon_ = never;
    }
    predict_all();
    this->refresh_marks();
  }

  // --- events ----------------------------------------------------------------------------------------
  void dispatch(std::uint32_t i, double t) {
    now_ = t;
    ++ctr_.events;
    ++total_events_;
    EventSlot<D>& e = slot(i);
    if (e.collision <= e.crossing && e.collision == t) {
      const std::uint32_t j = e.partner;
      if (hot(j).count == e.partner_count) {
        collide(i, j);
      } else {
        ++ctr_.invalid_collisions;
        sync(i, t);
        predict(i, no_particle);
        schedule(i);
      }
    } else if (e.crossing == t) {
      cross(i);
    } else {
      if constexpr (Thermostat::has_particle_events) {
        sync(i, t);
        thermo_.particle_kick(i, blk_[i].slot.id, hot(i).v, t);
        ++hot(i).count;
        ++ctr_.particle_kicks;
        predict(i, no_particle);
        schedule(i);
      }
    }
  }

  void collide(std::uint32_t i, std::uint32_t j) {
    if (collapse_.on_collision(now_, now_ - hot(i).t, now_ - hot(j).t)) this->throw_instant_collapse(id(i), id(j));
    sync(i, now_);
    sync(j, now_);
    Particle<D>& a = hot(i);
    Particle<D>& b = hot(j);
    Vec<D> r, dv;
    for (int k = 0; k < D; ++k) {
      r[k] = box_.minimum_image(a.x[k] - b.x[k], k);
      dv[k] = a.v[k] - b.v[k];
    }
    const double bn = dot<D>(r, dv);  // < 0 when approaching
    if (!(bn < 0.0)) {
      // Tangent contact after round-off: no normal velocity, no impulse, not a collision.
      ++ctr_.grazing;
      predict(i, j);
      schedule(i);
      return;
    }
    const double r2 = norm2<D>(r);
    const CollisionOutcome<D> c = collide_pair<D>(rule_, i, j, now_, r, r2, bn, a.v, b.v, mass_);
    ++a.count;
    ++b.count;
    this->record_collision(i, j, r, r2, c, [&](std::uint32_t k) { return id(k); });
    predict(i, j);
    predict(j, i);
    schedule(i);
    schedule(j);
  }

  void cross(std::uint32_t i) {
    // One specialisation per face, so the axes are compile-time constants.
    if constexpr (D == 3) {
      switch (slot(i).crossing_face) {
        case 0:
          cross_face<0, false>(i);
          break;
        case 1:
          cross_face<0, true>(i);
          break;
        case 2:
          cross_face<1, false>(i);
          break;
        case 3:
          cross_face<1, true>(i);
          break;
        case 4:
          cross_face<2, false>(i);
          break;
        default:
          cross_face<2, true>(i);
          break;
      }
    } else {
      switch (slot(i).crossing_face) {
        case 0:
          cross_face<0, false>(i);
          break;
        case 1:
          cross_face<0, true>(i);
          break;
        case 2:
          cross_face<1, false>(i);
          break;
        default:
          cross_face<1, true>(i);
          break;
      }
    }
  }

  template <int K, bool Up>
  void cross_face(std::uint32_t i) {
    constexpr int O = Up ? 2 : 0;  // offset index of the neighbour in the direction of motion
    ++ctr_.crossings;
    sync(i, now_);
    Particle<D>& q = hot(i);
    EventSlot<D>& e = slot(i);
    // Move to the next cell along K; wrapping around the box folds the position by one box edge.
    const Axis& old_k = axis(K, e.cell[K]);
    cell_remove(i, e.cell_lin);
    e.cell_lin += old_k.lin[O] - old_k.lin[1];
    if (old_k.shift[O] != 0.0) {
      q.x[K] -= old_k.shift[O];
      image_[i][K] += Up ? 1 : -1;
    }
    e.cell[K] = Up ? (e.cell[K] + 1 == grid_.count[K] ? 0 : e.cell[K] + 1)
                   : (e.cell[K] == 0 ? grid_.count[K] - 1 : e.cell[K] - 1);
    cell_insert(i, e.cell_lin);
    // Scan the layer of cells adjacent to the new cell and not to the old one: offset O along K.
    // The candidate found so far is kept (valid or not: a stale one is caught when it pops).
    const Candidate before =
        e.partner == no_particle ? Candidate{horizon_, no_particle} : Candidate{e.collision, e.partner};
    Candidate best = before;
    const Axis& ak = axis(K, e.cell[K]);
    if constexpr (D == 3) {
      constexpr int U = K == 0 ? 1 : 0, W = K == 2 ? 1 : 2;
      const Axis& au = axis(U, e.cell[U]);
      const Axis& aw = axis(W, e.cell[W]);
      std::array<std::int32_t, 9> cell;
      const std::int32_t layer = ak.lin[O];
      const std::array<std::int32_t, 3> lu = au.lin, lw = aw.lin;  // local copies: no reloads
      for (int ow = 0; ow < 3; ++ow)
        for (int ou = 0; ou < 3; ++ou) cell[3 * ow + ou] = layer + lw[ow] + lu[ou];
      const double xk = q.x[K] - ak.shift[O];
      const std::array<double, 3> su = shifted(q.x[U], au), sw = shifted(q.x[W], aw);
      const auto origin = [&](int m) {
        const auto& d = digits3[static_cast<std::size_t>(m)];
        Vec<3> o;
        o[K] = xk;
        o[U] = su[d[0]];
        o[W] = sw[d[1]];
        return o;
      };
      // Crossing along y or z: the layer is three rows along x (read as runs unless they wrap).
      if (U == 0 && au.run)
        scan_cells<9, true>(i, no_particle, cell, origin, best);
      else
        scan_cells<9, false>(i, no_particle, cell, origin, best);
    } else {
      constexpr int U = 1 - K;
      const Axis& au = axis(U, e.cell[U]);
      std::array<std::int32_t, 3> cell;
      for (int ou = 0; ou < 3; ++ou) cell[ou] = ak.lin[O] + au.lin[ou];
      const auto origin = [&](int m) {
        Vec<2> o;
        o[K] = q.x[K] - ak.shift[O];
        o[U] = q.x[U] - au.shift[m];
        return o;
      };
      if (U == 0 && au.run)
        scan_cells<3, true>(i, no_particle, cell, origin, best);
      else
        scan_cells<3, false>(i, no_particle, cell, origin, best);
    }
    // Only a strictly better candidate replaces the old one; then its partner's count is recorded
    // afresh. An unchanged candidate keeps the count recorded when it was found.
    if (best.time != before.time || best.partner != before.partner) set_candidate(i, best);
    compute_crossing(i);
    schedule(i);
  }

  void global_action(double t) {
    const double cpu0 = thread_cpu_seconds();
    now_ = t;
    thermo_.begin_global(t);
    Vec<D> sum{};
    double sum2 = 0.0;
    for (std::uint32_t i = 0; i < n_; ++i) {
      sync(i, t);
      Particle<D>& q = hot(i);
      thermo_.kick(blk_[i].slot.id, q.v);
      ++q.count;
      for (int k = 0; k < D; ++k) sum[k] += q.v[k];
      sum2 += norm2<D>(q.v);
    }
    // The centre-of-mass velocity is removed in the first pass of the prediction that follows,
    // which reads every particle anyway.
    Vec<D> mean{};
    if (thermo_.removes_centre_of_mass())
      for (int k = 0; k < D; ++k) mean[k] = sum[k] / static_cast<double>(n_);
    thermo_.end_global();
    ++ctr_.global_actions;
    const double cpu1 = thread_cpu_seconds();
    if constexpr (Thermostat::global_action_changes_all) horizon_ = thermo_.next_global_time();
    // Calendar width from the rate of the last step.
    const double span = t - last_global_time_;
    if (span > 0.0 && total_events_ > events_at_last_global_)
      measured_rate_ = static_cast<double>(total_events_ - events_at_last_global_) / span;
    last_global_time_ = t;
    events_at_last_global_ = total_events_;
    // The prediction pass visits neighbouring cells in memory order; it stays cache-friendly only
    // while particles are near their sorted position, so re-sort once they have moved about half a
    // cell (at the rms speed) since the last sort.
    const double v_rms = std::sqrt(sum2 / static_cast<double>(n_));
    const double min_edge = *std::min_element(grid_.edge.begin(), grid_.edge.end());
    if ((t - last_reorder_time_) * v_rms >= 0.5 * min_edge) reorder(false);
    // The calendar is empty here (every event up to the horizon has been processed) unless the
    // thermostat leaves some particles alone; it is rebuilt in the prediction's last pass.
    queue_.reset(now_, measured_rate_ > 0.0 ? 2.0 / measured_rate_ : queue_.bucket_width());
    predict_all_pairs(&mean, true);
    ++timing_.timed_global_actions;
    timing_.kick_seconds += cpu1 - cpu0;
    timing_.predict_seconds += thread_cpu_seconds() - cpu1;
  }

  // Sorts the particle arrays by cell (counting sort, stable within a cell) for memory locality.
  void reorder(bool rebuild_calendar = true);

  void load_state(const StateArrays& s);

  // ------------------------------------------------------------------------------------------------
  CellGrid<D> grid_{};
  std::array<std::int32_t, D> stride_{};  // linear-index stride of each axis
  std::array<std::vector<Axis>, D> axis_table_;
  BlockArray<D> blk_;
  HugeVector<std::int32_t> head_;
  HugeVector<std::uint64_t> occupied_;
  // Calendar links live in the particle blocks.
  struct BlockLinks {
    ParticleBlock<D>* b = nullptr;
    [[nodiscard]] double time(std::uint32_t i) const { return b[i].slot.time; }
    std::int32_t& next(std::uint32_t i) { return b[i].slot.calendar_next; }
    std::int32_t& bucket(std::uint32_t i) { return b[i].slot.calendar_bucket; }
  };
  std::vector<std::array<std::int32_t, D>> image_;  // periodic images crossed, for unwrapped positions
  Calendar<BlockLinks> queue_;

  double horizon_ = never;          // predictions beyond it are not needed (next global thermostat action)
  std::uint64_t next_reorder_ = 0;  // in total events
  double last_reorder_time_ = 0.0;
  double measured_rate_ = 0.0;
  double last_global_time_ = 0.0;
  std::uint64_t events_at_last_global_ = 0;

  CellSchemeStats timing_{};  // the CPU times of scheme_stats()
};

}  // namespace haff::md

#include "md/edmd/engine_impl.hpp"
