#pragma once
// The windowed event-driven engine: exact hard-sphere dynamics without cell crossings.
//
// Time is cut into windows [T, T + W). At a window start every particle's swept box over the
// window (md/edmd/windows/swept_grid.hpp) is binned into a uniform grid, and every pair that shares a
// cell is tested once with the exact contact time (md/edmd/windows/pair_arithmetic.hpp). Each particle
// keeps its earliest contact inside the window; predictions are invalidated lazily by velocity
// change counters, as in the cell engine (md/edmd/engine.hpp). The window's events are processed in
// time order from a calendar (md/edmd/calendar.hpp). After a velocity change a particle's new path
// for the rest of the window gets a new box, which is added to the grid and tested against the
// occupants of its cells: a pair whose paths meet is tested by whichever partner got its
// current box last. There are no crossing events; a particle's cells are recomputed only at the
// next window start, and a fast particle simply covers more cells. To keep that number bounded,
// a box covers at most a fixed travel; a particle that gets further within the window has a
// re-box event at the end of its box, where it gets the next box.
//
// Exactness: positions are stored at each particle's last velocity change and never advanced at
// window starts, so contact times do not depend on the window history. A brute-force O(N^2)
// reference with the same arithmetic (md/edmd/windows/reference.hpp) produces the same collisions in
// the same order with bit-identical times (tests/md/edmd/windows/).
//
// The interface is the cell engine's (construction from an InitialState, run(stop), reset_clock(),
// start/stop_thermostat(), observers, view(), counters(), scheme_stats(), save/load state), so the
// run driver uses either: both run in the same frame (md/edmd/frame.hpp: the event loop, marks,
// observers, collapse detection, checkpoint header) and apply the same collision law
// (md/rules/collision_law.hpp).

#include <algorithm>
#include <array>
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
#include "md/edmd/box_limits.hpp"
#include "md/edmd/calendar.hpp"
#include "md/edmd/frame.hpp"
#include "md/edmd/options.hpp"
#include "md/edmd/windows/pair_arithmetic.hpp"
#include "md/edmd/windows/pair_filter.hpp"
#include "md/edmd/windows/swept_grid.hpp"
#include "md/edmd/windows/window_choice.hpp"
#include "md/thermostats/none.hpp"

namespace haff::md::windows {

struct WindowOptions {
  // Window length in mean free times at the current temperature (0: the default).
  double window_mean_free_times = 0.0;
  // A fixed window length in time units instead (0: follow the temperature).
  double window = 0.0;
  // Grid cell edge (0: chosen from the density and the window).
  double cell_edge = 0.0;
  // Travel covered by one box along an axis, in cell edges; a particle that gets further within a
  // window has a re-box event.
  double box_travel_cells = 2.0;
  // Sort the particle arrays by cell every this many windows (0: never).
  std::uint32_t reorder_every_windows = 4;
  // End a window early when the overflow entries exceed this many per particle.
  double max_overflow_per_particle = 8.0;
};

// What the windowed scheme reports beyond md::Counters (scheme_stats()). Saved with the state
// except the CPU time.
struct WindowSchemeStats {
  static constexpr const char* scheme = "windows";
  double cell_edge = 0.0;
  std::uint64_t windows = 0;       // windows started so far
  double window_length = 0.0;      // the current window's
  std::uint64_t reboxes = 0;       // re-box events so far
  std::uint64_t pair_tests = 0;    // exact contact-time solves
  std::uint64_t filter_tests = 0;  // candidate pairs put to the filter before them
  double rebuild_seconds = 0.0;    // CPU time of window starts
};

template <int D, class Rule, class Thermostat = NoThermostat<D>>
class Engine : public EventFrame<D, Rule, Thermostat> {
  using Frame = EventFrame<D, Rule, Thermostat>;
  friend Frame;

 public:
  Engine(const InitialState<D>& init, Rule rule, Thermostat thermostat = {}, EngineOptions options = {},
         WindowOptions windows = {})
      : Frame(init, std::move(rule), std::move(thermostat), options, grid_entry::max_particles, "windows"),
        wopt_(windows) {
    allocate();
    for (std::size_t i = 0; i < n_; ++i) {
      Body<D>& b = bodies_[i];
      for (int k = 0; k < D; ++k) {
        b.x[k] = box_.wrap(init.positions[i][k], k);
        b.v[k] = init.velocities[i][k];
      }
      ids_[i] = static_cast<std::uint32_t>(i);
    }
    rule_.resize(n_);
    this->reject_overlap(check_overlaps());
    start_window(now_);
  }

  Engine(const StateArrays& s, Rule rule, Thermostat thermostat = {}, EngineOptions options = {},
         WindowOptions windows = {})
      : Frame(std::move(rule), std::move(thermostat), options), wopt_(windows) {
    load_state(s);
  }

  // --- running -----------------------------------------------------------------------------------
  RunResult run(const StopCondition& stop) { return this->run_events(*this, stop); }
  void reset_clock();
  void start_thermostat() {
    thermo_.start(now_, ids_);
    start_window(now_);
  }
  void stop_thermostat() {
    thermo_.stop();
    start_window(now_);
  }
  // --- inspection (the rest is the frame's) --------------------------------------------------------
  [[nodiscard]] View<D> view() const { return view_at(now_); }
  [[nodiscard]] const SweptGrid<D>& swept_grid() const { return grid_; }
  [[nodiscard]] WindowSchemeStats scheme_stats() const {
    return {grid_.edge()[0], windows_,        window_end_ - window_start_, reboxes_, pair_tests_,
            filter_tests_,   rebuild_seconds_};
  }
  [[nodiscard]] std::size_t memory_bytes() const;
  [[nodiscard]] OverlapReport check_overlaps(double tolerance = 1e-10) const;

  // --- checkpoints -------------------------------------------------------------------------------
  [[nodiscard]] StateArrays save_state() const;

 private:
  // Per-particle event state: the best collision candidate in the window, the end of the current
  // box, the calendar key and links, and the cells of the current box.
  struct Slot {
    double collision = never;
    double horizon = never;  // end of the current box (<= window end)
    double key = never;      // calendar time
    std::uint32_t partner = no_particle;
    std::uint32_t partner_count = 0;
    std::int32_t calendar_next = -1;
    std::int32_t calendar_bucket = calendar_absent;
    BoxCells<D> cells{};
  };
  struct SlotLinks {
    Slot* s = nullptr;
    [[nodiscard]] double time(std::uint32_t i) const { return s[i].key; }
    std::int32_t& next(std::uint32_t i) { return s[i].calendar_next; }
    std::int32_t& bucket(std::uint32_t i) { return s[i].calendar_bucket; }
  };

  using Frame::box_, Frame::sigma_, Frame::sigma2_, Frame::mass_, Frame::n_, Frame::rule_, Frame::thermo_,
      Frame::options_, Frame::now_, Frame::ctr_, Frame::total_events_, Frame::collapse_, Frame::marks_;

  // --- the frame's hooks (md/edmd/frame.hpp) ----------------------------------------------------------
  // With the window's calendar empty, nothing comes before the window's end.
  [[nodiscard]] NextEvent next_event() {
    const std::uint32_t i = queue_.top();
    if (i == Calendar<SlotLinks>::none) return {no_particle, window_end_};
    return {i, slots_[i].key};
  }
  void process(const NextEvent& e) {
    queue_.pop();
    dispatch(e.particle, e.time);
  }
  // Dead overflow entries pile up where particles collide often (clusters): start afresh.
  void after_event() {
    if (grid_.overflow_entries() > overflow_limit_) start_window(now_);
  }
  void on_empty() { start_window(window_end_); }
  [[nodiscard]] std::uint32_t id(std::uint32_t i) const { return ids_[i]; }
  [[nodiscard]] std::uint32_t partner(std::uint32_t i) const { return slots_[i].partner; }

  [[nodiscard]] double number_density() const { return static_cast<double>(n_) / box_.volume(); }
  [[nodiscard]] double window_mean_free_times() const {
    return wopt_.window_mean_free_times > 0.0 ? wopt_.window_mean_free_times : default_window_mean_free_times;
  }

  void allocate(const std::array<std::int32_t, D>* restored_cells = nullptr) {
    overflow_limit_ = static_cast<std::size_t>(wopt_.max_overflow_per_particle * static_cast<double>(n_));
    for (int k = 0; k < D; ++k) {
      if (!box_edge_fits_windows(box_.edge[k], sigma_))
        throw std::invalid_argument(
            fmt::format("box edge {} along axis {} is shorter than 2.5 diameters: too small for the windowed engine",
                        box_.edge[k], k));
      inverse_box_[k] = 1.0 / box_.edge[k];
    }
    if (restored_cells == nullptr) {
      const double edge = wopt_.cell_edge > 0.0
                              ? wopt_.cell_edge
                              : default_window_cell_edge<D>(window_mean_free_times(), number_density(), sigma_);
      grid_ = SweptGrid<D>(box_, edge);
    } else {
      grid_ = SweptGrid<D>(box_, *restored_cells);
    }
    for (int k = 0; k < D; ++k) {
      // A box's travel stays below (L/2 - sigma)/2 so the image of a touching pair is the nearest
      // one throughout the box's span (md/edmd/windows/pair_arithmetic.hpp).
      travel_cap_[k] =
          std::min(std::max(wopt_.box_travel_cells, 0.25) * grid_.edge()[k], 0.45 * (0.5 * box_.edge[k] - sigma_));
      guard_[k] = 1e-9 * box_.edge[k];
    }
    filter_geometry_ = FilterGeometry<D>(box_, sigma_);
    bodies_.assign(n_, Body<D>{});
    slots_.assign(n_, Slot{});
    filters_.assign(n_, FilterRecord<D>{});
    ids_.assign(n_, 0);
    image_.assign(n_, std::array<std::int32_t, D>{});
    queue_ = Calendar<SlotLinks>(SlotLinks{slots_.data()}, static_cast<std::uint32_t>(n_));
    this->configure_collapse();
  }

  [[nodiscard]] View<D> view_at(double t) const {
    const auto* base = reinterpret_cast<const std::byte*>(bodies_.data());
    constexpr std::size_t stride = sizeof(Body<D>);
    ParticleArrays<D> a{base + offsetof(Body<D>, v),
                        stride,
                        base + offsetof(Body<D>, x),
                        stride,
                        base + offsetof(Body<D>, t),
                        stride,
                        reinterpret_cast<const std::byte*>(ids_.data()),
                        sizeof(std::uint32_t),
                        image_.data()};
    View<D> v(a, n_, box_, sigma_, mass_, t, ctr_);
    if constexpr (requires { rule_.spins(); }) v.set_spins(rule_.spins());
    return v;
  }

  // --- boxes ----------------------------------------------------------------------------------------
  // End of the box that starts at time s: the window end, or earlier when the particle would
  // travel further than the cap along some axis.
  [[nodiscard]] double box_end(const Body<D>& b, double s) const {
    double h = window_end_;
    for (int k = 0; k < D; ++k) {
      const double speed = std::abs(b.v[k]);
      if (speed > 0.0) h = std::min(h, s + travel_cap_[k] / speed);
    }
    return h;
  }
  // Cells of the box swept over [s, h].
  [[nodiscard]] BoxCells<D> box_cells(const Body<D>& b, double s, double h) const {
    Vec<D> lo, hi;
    for (int k = 0; k < D; ++k) {
      const double vk = b.v[k];
      const double a = b.x[k] + (vk == 0.0 ? 0.0 : vk * (s - b.t));
      const double e = b.x[k] + (vk == 0.0 ? 0.0 : vk * (h - b.t));
      const double half = 0.5 * sigma_ + guard_[k];
      lo[k] = std::min(a, e) - half;
      hi[k] = std::max(a, e) + half;
    }
    return grid_.cells_of(lo, hi);
  }
  // Particle i's box from time s: its end, cells and filter record.
  void make_box(std::uint32_t i, double s) {
    Slot& e = slots_[i];
    const Body<D>& b = bodies_[i];
    e.horizon = box_end(b, s);
    e.cells = box_cells(b, s, e.horizon);
    filters_[i] = filter_record<D>(b.x, b.v, b.t, s, e.horizon, window_start_);
  }
  // A new box for particle i from time s (mid-window): entered into the grid's overflow.
  void new_box(std::uint32_t i, double s) {
    make_box(i, s);
    grid_.insert(i, slots_[i].cells);
  }

  // --- pair tests ----------------------------------------------------------------------------------
  [[nodiscard]] std::uint32_t next_stamp() {
    if (++stamp_ == 0) {
      for (auto& b : bodies_) b.stamp = 0;
      stamp_ = 1;
    }
    return stamp_;
  }
  // Offers the collision of a and b at t to a (ties to the lower partner index).
  bool offer(std::uint32_t a, std::uint32_t b, double t) {
    Slot& e = slots_[a];
    if (t < e.collision || (t == e.collision && b < e.partner)) {
      e.collision = t;
      e.partner = b;
      e.partner_count = bodies_[b].count;
      return true;
    }
    return false;
  }
  // Tests pair (i, j) at now_; offers a contact before both boxes end to both.
  void test_pair(std::uint32_t i, std::uint32_t j, bool reschedule) {
    ++pair_tests_;
    // Only i's event slot is read before the solve (j's is another cache miss, needed only when
    // a contact is found): the contact must also come before j's box ends.
    const double t = pair_contact_time<D>(bodies_[i], bodies_[j], now_, slots_[i].horizon, box_, inverse_box_, sigma2_);
    if (t == never || !(t < slots_[j].horizon)) return;
    offer(i, j, t);
    if (offer(j, i, t) && reschedule) schedule(j);
  }
  // The candidate partners of i's current box that pass the filter (md/edmd/windows/pair_filter.hpp),
  // as grid entries at the front of candidates_; returns their number. A narrow box comes once
  // (the first bits of the grid entries, md/edmd/windows/swept_grid.hpp); a wide box, or a
  // partner with several boxes, may come more than once. The appends are branch-free (which
  // entry passes is data the branch predictor cannot learn), and each partner's filter record is
  // prefetched as its entry is read, so the filter loop finds it in cache.
  std::size_t gather_candidates(std::uint32_t i) {
    const BoxCells<D>& cells = slots_[i].cells;
    const std::uint32_t all = grid_.is_wide(cells) ? 0u : grid_entry::all_first<D>;
    std::size_t m = 0;
    const auto keep = [&](std::uint32_t* out, std::uint32_t e, std::uint32_t need) {
      const std::uint32_t j = grid_entry::index(e);
      const bool once = (e & need) == need || (e & grid_entry::wide) != 0;
      out[m] = e;
      __builtin_prefetch(&filters_[j]);
      m += static_cast<std::size_t>(once & (j != i));
    };
    grid_.for_each_cell(cells, [&](std::int32_t c, std::uint32_t firsts) {
      // Along the axes where the cell is not i's first, it must be the partner's first.
      const std::uint32_t need = all & ~firsts;
      if (candidates_.size() < m + grid_.binned_in(c)) candidates_.resize(2 * (m + grid_.binned_in(c)) + 64);
      std::uint32_t* out = candidates_.data();
      for (const std::uint32_t *p = grid_.begin_of(c), *end = grid_.end_of(c); p != end; ++p) keep(out, *p, need);
      grid_.for_each_overflow(c, [&](std::uint32_t e) {
        if (candidates_.size() <= m) candidates_.resize(2 * m + 64);
        keep(candidates_.data(), e, need);
      });
    });
    filter_tests_ += m;
    const FilterRecord<D> fi = filters_[i];
    std::uint32_t* out = candidates_.data();
    std::size_t kept = 0;
    for (std::size_t q = 0; q < m; ++q) {
      const std::uint32_t e = out[q];
      out[kept] = e;
      kept += static_cast<std::size_t>(may_touch<D>(fi, filters_[grid_entry::index(e)], filter_geometry_));
    }
    return kept;
  }
  // Tests i against every occupant of its current box's cells (each once).
  void scan(std::uint32_t i) {
    const std::size_t m = gather_candidates(i);
    const std::uint32_t s = next_stamp();
    bodies_[i].stamp = s;
    for (std::size_t q = 0; q < m; ++q) {
      const std::uint32_t j = grid_entry::index(candidates_[q]);
      Body<D>& b = bodies_[j];
      if (b.stamp == s) continue;
      b.stamp = s;
      test_pair(i, j, true);
    }
  }
  // Window start: every pair of boxes that shares a cell, once (md/edmd/windows/engine_impl.hpp).
  void test_window_pairs();
  void test_cell_pairs(std::int32_t cell);
  void scan_wide_box(std::uint32_t i);

  [[nodiscard]] double event_key(std::uint32_t i) const {
    const Slot& e = slots_[i];
    double key = std::min(e.collision, e.horizon < window_end_ ? e.horizon : never);
    if constexpr (Thermostat::has_particle_events) {
      const double k = thermo_.particle_time(i);
      if (k < window_end_) key = std::min(key, k);
    }
    return key;
  }
  void schedule(std::uint32_t i) {
    Slot& e = slots_[i];
    if (e.calendar_bucket != calendar_absent) queue_.remove(i);
    const double key = event_key(i);
    if (key < never) {
      // A contact that round-off placed a hair before now is processed now.
      e.key = std::max(key, now_);
      queue_.insert(i);
    }
  }

  // --- windows ---------------------------------------------------------------------------------------
  void start_window(double T);
  void reorder();

  // --- events ----------------------------------------------------------------------------------------
  void dispatch(std::uint32_t i, double t) {
    now_ = t;
    ++ctr_.events;
    ++total_events_;
    Slot& e = slots_[i];
    // The event is the earliest of the particle's collision candidate, the end of its box and its
    // thermostat kick.
    const double rebox = e.horizon < window_end_ ? e.horizon : never;
    double kick = never;
    if constexpr (Thermostat::has_particle_events) kick = thermo_.particle_time(i);
    if (e.collision <= rebox && e.collision <= kick) {
      const std::uint32_t j = e.partner;
      if (bodies_[j].count == e.partner_count) {
        collide(i, j);
      } else {
        ++ctr_.invalid_collisions;
        e.collision = never;
        e.partner = no_particle;
        scan(i);
        schedule(i);
      }
      return;
    }
    if constexpr (Thermostat::has_particle_events) {
      if (kick <= rebox) {
        advance_and_fold<D>(bodies_[i], t, box_, image_[i]);
        thermo_.particle_kick(i, ids_[i], bodies_[i].v, t);
        ++bodies_[i].count;
        ++ctr_.particle_kicks;
        e.collision = never;
        e.partner = no_particle;
        new_box(i, t);
        scan(i);
        schedule(i);
        return;
      }
    }
    // Re-box: the path goes on beyond the current box.
    ++reboxes_;
    new_box(i, e.horizon);
    scan(i);
    schedule(i);
  }

  void collide(std::uint32_t i, std::uint32_t j) {
    if (collapse_.on_collision(now_, now_ - bodies_[i].t, now_ - bodies_[j].t))
      this->throw_instant_collapse(ids_[i], ids_[j]);
    const Impulse<D> imp =
        collide_bodies<D>(bodies_[i], bodies_[j], i, j, now_, box_, mass_, rule_, image_[i], image_[j]);
    if (imp.grazing)
      ++ctr_.grazing;
    else
      this->record_collision(i, j, imp.r, imp.r2, imp.outcome, [&](std::uint32_t k) { return ids_[k]; });
    for (const std::uint32_t p : {i, j}) {
      Slot& e = slots_[p];
      e.collision = never;
      e.partner = no_particle;
      new_box(p, now_);
    }
    scan(i);
    scan(j);
    schedule(i);
    schedule(j);
  }

  void global_action(double t);

  void load_state(const StateArrays& s);

  // ------------------------------------------------------------------------------------------------
  Vec<D> inverse_box_{};
  WindowOptions wopt_;
  std::size_t overflow_limit_ = 0;  // grid overflow entries that end a window early

  SweptGrid<D> grid_;
  Vec<D> travel_cap_{}, guard_{};
  HugeVector<Body<D>> bodies_;
  HugeVector<Slot> slots_;
  HugeVector<FilterRecord<D>> filters_;
  FilterGeometry<D> filter_geometry_;
  std::vector<std::uint32_t> candidates_;
  // Scratch of the window-start pass: one cell's filter records and its pairs to test.
  std::vector<FilterRecord<D>> cell_records_;
  std::vector<std::uint32_t> cell_pairs_;
  std::vector<std::uint32_t> wide_boxes_;
  std::vector<std::uint32_t> ids_;
  std::vector<std::array<std::int32_t, D>> image_;
  Calendar<SlotLinks> queue_;
  std::uint32_t stamp_ = 0;

  double window_start_ = 0.0, window_end_ = 0.0;
  std::uint64_t windows_ = 0, windows_since_reorder_ = 0;
  std::uint64_t events_at_window_start_ = 0;
  double last_event_rate_ = 0.0;
  std::uint64_t reboxes_ = 0, pair_tests_ = 0, filter_tests_ = 0;
  double rebuild_seconds_ = 0.0;
};

}  // namespace haff::md::windows

#include "md/edmd/windows/engine_impl.hpp"
