#pragma once
// Out-of-line members of windows::Engine (md/edmd/windows/engine.hpp): window starts, reordering,
// global thermostat actions, the overlap checker and checkpoint state. Included by engine.hpp; do
// not include directly.

#include <algorithm>
#include <cmath>
#include <string>

namespace haff::md::windows {

template <int D, class Rule, class Thermostat>
void Engine<D, Rule, Thermostat>::start_window(double T) {
  const double cpu0 = thread_cpu_seconds();
  if (windows_ > 0 && T > window_start_)
    last_event_rate_ = static_cast<double>(total_events_ - events_at_window_start_) / (T - window_start_);
  now_ = T;
  double sum2 = 0.0;
  for (const Body<D>& b : bodies_) sum2 += norm2<D>(b.v);
  const double temperature = mass_ * sum2 / (D * static_cast<double>(n_));
  double W = wopt_.window > 0.0
                 ? wopt_.window
                 : window_length_for<D>(window_mean_free_times(), number_density(), sigma_, temperature, mass_);
  window_start_ = T;
  window_end_ = T + W;
  if (!(window_end_ > T)) window_end_ = std::nextafter(T, never);
  if constexpr (Thermostat::has_global_actions) {
    const double g = thermo_.next_global_time();
    if (g > T) window_end_ = std::min(window_end_, g);
  }
  if (wopt_.reorder_every_windows > 0 && ++windows_since_reorder_ >= wopt_.reorder_every_windows) {
    reorder();
    windows_since_reorder_ = 0;
  }
  for (std::uint32_t i = 0; i < n_; ++i) {
    Slot& e = slots_[i];
    e.collision = never;
    e.partner = no_particle;
    make_box(i, T);
  }
  grid_.build(n_, [&](std::size_t i) -> const BoxCells<D>& { return slots_[i].cells; });
  test_window_pairs();
  const double width = last_event_rate_ > 0.0 ? 2.0 / last_event_rate_ : (W < never ? 2.0 * W / n_ : 1.0);
  queue_.reset(T, width);
  for (std::uint32_t i = 0; i < n_; ++i) {
    slots_[i].calendar_bucket = calendar_absent;
    schedule(i);
  }
  ++windows_;
  events_at_window_start_ = total_events_;
  rebuild_seconds_ += thread_cpu_seconds() - cpu0;
}

// Pairs of narrow boxes are taken cell by cell, each in the one shared cell its entries' first bits
// name (md/edmd/windows/swept_grid.hpp): a cell's entries and their filter records are read once
// for all its pairs, from memory that the cell order of the particles keeps close together. Pairs
// with a wide box are taken from the wide box's side, by the lower index when both are wide.
// Every pair is solved as (lower index, higher index), as the brute-force reference does.
template <int D, class Rule, class Thermostat>
void Engine<D, Rule, Thermostat>::test_window_pairs() {
  wide_boxes_.clear();
  for (std::uint32_t i = 0; i < n_; ++i)
    if (grid_.is_wide(slots_[i].cells)) wide_boxes_.push_back(i);
  const auto cells = static_cast<std::int32_t>(grid_.cells());
  for (std::int32_t c = 0; c < cells; ++c) {
    if (c + 1 < cells) __builtin_prefetch(grid_.begin_of(c + 1));
    if (grid_.binned_in(c) >= 2) test_cell_pairs(c);
  }
  for (const std::uint32_t i : wide_boxes_) scan_wide_box(i);
}

template <int D, class Rule, class Thermostat>
void Engine<D, Rule, Thermostat>::test_cell_pairs(std::int32_t cell) {
  constexpr std::uint32_t all = grid_entry::all_first<D>;
  constexpr std::size_t batch = 4096;  // pairs held at once, whatever the cell's occupancy
  const std::uint32_t* entries = grid_.begin_of(cell);
  const std::uint32_t m = grid_.binned_in(cell);
  if (cell_records_.size() < m) cell_records_.resize(2 * m);
  if (cell_pairs_.size() < 2 * batch) cell_pairs_.resize(2 * batch);
  bool loaded = false;
  std::uint32_t* pairs = cell_pairs_.data();
  std::size_t found = 0;
  // The filter, then the exact solve, on the pairs found so far.
  const auto flush = [&] {
    if (!loaded) {
      for (std::uint32_t a = 0; a < m; ++a) cell_records_[a] = filters_[grid_entry::index(entries[a])];
      loaded = true;
    }
    filter_tests_ += found;
    std::size_t kept = 0;
    for (std::size_t q = 0; q < found; ++q) {
      const std::uint32_t a = pairs[2 * q], b = pairs[2 * q + 1];
      pairs[2 * kept] = a;
      pairs[2 * kept + 1] = b;
      kept += static_cast<std::size_t>(may_touch<D>(cell_records_[a], cell_records_[b], filter_geometry_));
    }
    for (std::size_t q = 0; q < kept; ++q) {
      const std::uint32_t i = grid_entry::index(entries[pairs[2 * q]]);
      const std::uint32_t j = grid_entry::index(entries[pairs[2 * q + 1]]);
      test_pair(std::min(i, j), std::max(i, j), false);
    }
    found = 0;
  };
  // The pairs whose one shared cell this is, by branch-free appends.
  for (std::uint32_t a = 0; a + 1 < m; ++a) {
    if (found + m > batch) flush();
    const std::uint32_t ea = entries[a];
    for (std::uint32_t b = a + 1; b < m; ++b) {
      const std::uint32_t both = ea | entries[b];
      pairs[2 * found] = a;
      pairs[2 * found + 1] = b;
      found += static_cast<std::size_t>(((both & all) == all) & ((both & grid_entry::wide) == 0));
    }
  }
  if (found > 0) flush();
}

template <int D, class Rule, class Thermostat>
void Engine<D, Rule, Thermostat>::scan_wide_box(std::uint32_t i) {
  const std::uint32_t s = next_stamp();
  bodies_[i].stamp = s;
  const FilterRecord<D> fi = filters_[i];
  grid_.for_each_cell(slots_[i].cells, [&](std::int32_t c, std::uint32_t) {
    for (const std::uint32_t *p = grid_.begin_of(c), *end = grid_.end_of(c); p != end; ++p) {
      const std::uint32_t j = grid_entry::index(*p);
      if ((*p & grid_entry::wide) != 0 && j < i) continue;  // the lower wide box takes that pair
      Body<D>& b = bodies_[j];
      if (b.stamp == s) continue;
      b.stamp = s;
      ++filter_tests_;
      if (may_touch<D>(fi, filters_[j], filter_geometry_)) test_pair(std::min(i, j), std::max(i, j), false);
    }
  });
}

template <int D, class Rule, class Thermostat>
void Engine<D, Rule, Thermostat>::reorder() {
  // Counting sort by the grid cell of each particle's position at now_, stable within a cell.
  std::vector<std::uint32_t> cell(n_);
  std::vector<std::uint32_t> first(grid_.cells() + 1, 0);
  for (std::uint32_t i = 0; i < n_; ++i) {
    const Body<D>& b = bodies_[i];
    Vec<D> x;
    for (int k = 0; k < D; ++k) {
      x[k] = b.x[k] + b.v[k] * (now_ - b.t);
      x[k] -= std::floor(x[k] * inverse_box_[k]) * box_.edge[k];
    }
    cell[i] = static_cast<std::uint32_t>(grid_.cell_of_point(x));
    ++first[cell[i] + 1];
  }
  for (std::size_t c = 1; c < first.size(); ++c) first[c] += first[c - 1];
  std::vector<std::uint32_t> new_to_old(n_);
  for (std::uint32_t i = 0; i < n_; ++i) new_to_old[first[cell[i]]++] = i;
  permute_in_place(bodies_.data(), new_to_old);
  permute_in_place(ids_, new_to_old);
  permute_in_place(image_, new_to_old);
  rule_.permute(new_to_old);
  thermo_.permute(new_to_old);
  ++ctr_.reorders;
}

template <int D, class Rule, class Thermostat>
void Engine<D, Rule, Thermostat>::global_action(double t) {
  now_ = t;
  thermo_.begin_global(t);
  Vec<D> sum{};
  for (std::uint32_t i = 0; i < n_; ++i) {
    Body<D>& b = bodies_[i];
    advance_and_fold<D>(b, t, box_, image_[i]);
    thermo_.kick(ids_[i], b.v);
    ++b.count;
    for (int k = 0; k < D; ++k) sum[k] += b.v[k];
  }
  if (thermo_.removes_centre_of_mass()) {
    Vec<D> mean;
    for (int k = 0; k < D; ++k) mean[k] = sum[k] / static_cast<double>(n_);
    for (Body<D>& b : bodies_)
      for (int k = 0; k < D; ++k) b.v[k] -= mean[k];
  }
  thermo_.end_global();
  ++ctr_.global_actions;
  // The kick's pass is the window rebuild: every prediction is redone anyway.
  start_window(t);
}

template <int D, class Rule, class Thermostat>
void Engine<D, Rule, Thermostat>::reset_clock() {
  const double t0 = now_;
  for (Body<D>& b : bodies_) b.t -= t0;
  window_start_ -= t0;
  this->reset_frame_clock();
  start_window(0.0);
}

template <int D, class Rule, class Thermostat>
OverlapReport Engine<D, Rule, Thermostat>::check_overlaps(double tolerance) const {
  // Positions at now_, folded, binned into cells of edge >= sigma; neighbouring cells are compared.
  std::vector<Vec<D>> x(n_);
  for (std::size_t i = 0; i < n_; ++i) {
    const Body<D>& b = bodies_[i];
    for (int k = 0; k < D; ++k) {
      x[i][k] = b.x[k] + b.v[k] * (now_ - b.t);
      x[i][k] -= std::floor(x[i][k] * inverse_box_[k]) * box_.edge[k];
      if (x[i][k] >= box_.edge[k]) x[i][k] = 0.0;
    }
  }
  std::array<std::int64_t, D> count;
  bool brute = false;
  std::int64_t total = 1;
  for (int k = 0; k < D; ++k) {
    count[k] = std::min<std::int64_t>(static_cast<std::int64_t>(box_.edge[k] / (sigma_ * (1.0 + 1e-9))), 256);
    brute = brute || count[k] < 3;
    total *= count[k];
  }
  OverlapReport rep;
  double min2 = never;
  const auto consider = [&](std::size_t i, std::size_t j) {
    double d2 = 0.0;
    for (int k = 0; k < D; ++k) {
      const double d = box_.minimum_image(x[j][k] - x[i][k], k);
      d2 += d * d;
    }
    if (d2 < min2) {
      min2 = d2;
      rep.id_i = ids_[i];
      rep.id_j = ids_[j];
    }
  };
  if (brute) {
    for (std::size_t i = 0; i < n_; ++i)
      for (std::size_t j = i + 1; j < n_; ++j) consider(i, j);
  } else {
    const auto coord = [&](std::size_t i, int k) {
      return std::min<std::int64_t>(static_cast<std::int64_t>(x[i][k] / box_.edge[k] * static_cast<double>(count[k])),
                                    count[k] - 1);
    };
    std::vector<std::uint32_t> first(static_cast<std::size_t>(total) + 1, 0), order(n_);
    std::vector<std::int64_t> lin(n_);
    for (std::size_t i = 0; i < n_; ++i) {
      std::int64_t l = 0, stride = 1;
      for (int k = 0; k < D; ++k) {
        l += coord(i, k) * stride;
        stride *= count[k];
      }
      lin[i] = l;
      ++first[static_cast<std::size_t>(l) + 1];
    }
    for (std::size_t c = 1; c < first.size(); ++c) first[c] += first[c - 1];
    {
      std::vector<std::uint32_t> fill(first.begin(), first.end() - 1);
      for (std::size_t i = 0; i < n_; ++i)
        order[fill[static_cast<std::size_t>(lin[i])]++] = static_cast<std::uint32_t>(i);
    }
    const int neighbours = D == 3 ? 27 : 9;
    for (std::size_t i = 0; i < n_; ++i) {
      for (int m = 0; m < neighbours; ++m) {
        std::int64_t l = 0, stride = 1;
        int rest = m;
        for (int k = 0; k < D; ++k) {
          std::int64_t c = coord(i, k) + rest % 3 - 1;
          rest /= 3;
          if (c < 0) c += count[k];
          if (c >= count[k]) c -= count[k];
          l += c * stride;
          stride *= count[k];
        }
        const auto cs = static_cast<std::size_t>(l);
        for (std::uint32_t e = first[cs]; e < first[cs + 1]; ++e)
          if (order[e] > i) consider(i, order[e]);
      }
    }
  }
  rep.min_distance = std::sqrt(min2);
  rep.overlapping = rep.min_distance < sigma_ * (1.0 - tolerance);
  return rep;
}

template <int D, class Rule, class Thermostat>
std::size_t Engine<D, Rule, Thermostat>::memory_bytes() const {
  return bodies_.capacity() * sizeof(Body<D>) + slots_.capacity() * sizeof(Slot) +
         filters_.capacity() * sizeof(FilterRecord<D>) + candidates_.capacity() * sizeof(std::uint32_t) +
         ids_.capacity() * sizeof(std::uint32_t) + image_.capacity() * sizeof(image_[0]) + grid_.memory_bytes() +
         queue_.memory_bytes();
}

}  // namespace haff::md::windows

namespace haff::md::windows {

// --- checkpoint state ------------------------------------------------------------------------------
// The whole window state is saved (the grid's entries included), so a restored engine tests the
// same pairs and counts the same events as an uninterrupted one.

template <int D, class Rule, class Thermostat>
StateArrays Engine<D, Rule, Thermostat>::save_state() const {
  StateArrays s;
  this->save_frame(s);
  const auto& count = grid_.count();
  s.put("windows/cells", std::vector<std::int64_t>(count.begin(), count.end()));
  s.put("windows/options",
        std::vector<double>{wopt_.window_mean_free_times, wopt_.window, wopt_.box_travel_cells,
                            static_cast<double>(wopt_.reorder_every_windows), wopt_.max_overflow_per_particle});
  s.put("windows/times", std::vector<double>{window_start_, window_end_, last_event_rate_});
  s.put("windows/counts", std::vector<std::uint64_t>{windows_, windows_since_reorder_, events_at_window_start_,
                                                     reboxes_, pair_tests_, stamp_, filter_tests_});
  grid_.save(s);

  std::vector<double> x(n_ * D), v(n_ * D), t(n_), coll(n_), horizon(n_);
  std::vector<std::uint64_t> id(n_), count_v(n_), stamp(n_), partner_count(n_);
  std::vector<std::int64_t> image(n_ * D), partner(n_), cells(n_ * 2 * D);
  for (std::size_t i = 0; i < n_; ++i) {
    const Body<D>& b = bodies_[i];
    const Slot& e = slots_[i];
    for (int k = 0; k < D; ++k) {
      x[D * i + k] = b.x[k];
      v[D * i + k] = b.v[k];
      image[D * i + k] = image_[i][k];
      cells[2 * D * i + k] = e.cells.first[k];
      cells[2 * D * i + D + k] = e.cells.span[k];
    }
    t[i] = b.t;
    count_v[i] = b.count;
    stamp[i] = b.stamp;
    id[i] = ids_[i];
    coll[i] = e.collision;
    horizon[i] = e.horizon;
    partner[i] = e.partner == no_particle ? -1 : static_cast<std::int64_t>(e.partner);
    partner_count[i] = e.partner_count;
  }
  s.put("particles/position", std::move(x), D);
  s.put("particles/velocity", std::move(v), D);
  s.put("particles/local_time", std::move(t));
  s.put("particles/id", std::move(id));
  s.put("particles/image", std::move(image), D);
  s.put("particles/velocity_changes", std::move(count_v));
  s.put("windows/stamp", std::move(stamp));
  s.put("events/collision_time", std::move(coll));
  s.put("events/partner", std::move(partner));
  s.put("events/partner_changes", std::move(partner_count));
  s.put("windows/horizon", std::move(horizon));
  s.put("windows/box_cells", std::move(cells), 2 * D);
  // The filter records, exactly (a float is a double without loss).
  std::vector<double> filter(n_ * (2 * D + 2));
  for (std::size_t i = 0; i < n_; ++i) {
    const FilterRecord<D>& f = filters_[i];
    double* out = filter.data() + i * (2 * D + 2);
    for (int k = 0; k < D; ++k) {
      out[k] = f.x[k];
      out[D + k] = f.v[k];
    }
    out[2 * D] = f.start;
    out[2 * D + 1] = f.end;
  }
  s.put("windows/filter", std::move(filter), 2 * D + 2);
  rule_.save(s);
  thermo_.save(s);
  return s;
}

template <int D, class Rule, class Thermostat>
void Engine<D, Rule, Thermostat>::load_state(const StateArrays& s) {
  this->load_frame_system(s);
  if (!s.has("windows/cells")) throw std::runtime_error("checkpoint: not a state of the windowed engine");
  const auto& o = s.get<double>("windows/options", 5);
  wopt_.window_mean_free_times = o[0];
  wopt_.window = o[1];
  wopt_.box_travel_cells = o[2];
  wopt_.reorder_every_windows = static_cast<std::uint32_t>(o[3]);
  wopt_.max_overflow_per_particle = o[4];
  const auto& cells_saved = s.get<std::int64_t>("windows/cells", D);
  std::array<std::int32_t, D> count;
  for (int k = 0; k < D; ++k) count[k] = static_cast<std::int32_t>(cells_saved[k]);
  allocate(&count);
  this->load_frame_clock(s);
  const auto& times = s.get<double>("windows/times", 3);
  window_start_ = times[0];
  window_end_ = times[1];
  last_event_rate_ = times[2];
  const auto& counts = s.get<std::uint64_t>("windows/counts", 7);
  windows_ = counts[0];
  windows_since_reorder_ = counts[1];
  events_at_window_start_ = counts[2];
  reboxes_ = counts[3];
  pair_tests_ = counts[4];
  stamp_ = static_cast<std::uint32_t>(counts[5]);
  filter_tests_ = counts[6];
  grid_.load(s, n_);

  const auto& x = s.get<double>("particles/position", n_, D);
  const auto& v = s.get<double>("particles/velocity", n_, D);
  const auto& t = s.get<double>("particles/local_time", n_);
  const auto& id = s.get<std::uint64_t>("particles/id", n_);
  const auto& image = s.get<std::int64_t>("particles/image", n_, D);
  const auto& count_v = s.get<std::uint64_t>("particles/velocity_changes", n_);
  const auto& stamp = s.get<std::uint64_t>("windows/stamp", n_);
  const auto& coll = s.get<double>("events/collision_time", n_);
  const auto& partner = s.get<std::int64_t>("events/partner", n_);
  const auto& partner_count = s.get<std::uint64_t>("events/partner_changes", n_);
  const auto& horizon = s.get<double>("windows/horizon", n_);
  const auto& cells = s.get<std::int64_t>("windows/box_cells", n_, 2 * D);
  const auto& filter = s.get<double>("windows/filter", n_, 2 * D + 2);
  for (std::size_t i = 0; i < n_; ++i) {
    Body<D>& b = bodies_[i];
    Slot& e = slots_[i];
    for (int k = 0; k < D; ++k) {
      b.x[k] = x[D * i + k];
      b.v[k] = v[D * i + k];
      image_[i][k] = static_cast<std::int32_t>(image[D * i + k]);
      const std::int64_t first = cells[2 * D * i + k], span = cells[2 * D * i + D + k];
      if (first < 0 || first >= count[k] || span < 1 || span > std::min<std::int64_t>(count[k], 255))
        throw std::runtime_error("checkpoint: windows/box_cells out of range");
      e.cells.first[k] = static_cast<std::int32_t>(first);
      e.cells.span[k] = static_cast<std::uint8_t>(span);
    }
    b.t = t[i];
    b.count = static_cast<std::uint32_t>(count_v[i]);
    b.stamp = static_cast<std::uint32_t>(stamp[i]);
    ids_[i] = static_cast<std::uint32_t>(id[i]);
    if (partner[i] < -1 || partner[i] >= static_cast<std::int64_t>(n_))
      throw std::runtime_error("checkpoint: events/partner out of range");
    e.collision = coll[i];
    e.horizon = horizon[i];
    e.partner = partner[i] < 0 ? no_particle : static_cast<std::uint32_t>(partner[i]);
    e.partner_count = static_cast<std::uint32_t>(partner_count[i]);
    const double* f = filter.data() + i * (2 * D + 2);
    FilterRecord<D>& r = filters_[i];
    for (int k = 0; k < D; ++k) {
      r.x[k] = static_cast<float>(f[k]);
      r.v[k] = static_cast<float>(f[D + k]);
    }
    r.start = static_cast<float>(f[2 * D]);
    r.end = static_cast<float>(f[2 * D + 1]);
  }
  rule_.resize(n_);
  rule_.load(s, n_);
  thermo_.load(s, n_);
  const double width = last_event_rate_ > 0.0 ? 2.0 / last_event_rate_ : 1.0;
  queue_.reset(now_, width);
  for (std::uint32_t i = 0; i < n_; ++i) {
    slots_[i].calendar_bucket = calendar_absent;
    schedule(i);
  }
}

}  // namespace haff::md::windows
