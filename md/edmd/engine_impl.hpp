#pragma once
// Out-of-line members of Engine (md/edmd/engine.hpp): clock reset, reordering, the overlap checker
// and checkpoint state. Included by engine.hpp; do not include directly.

#include <algorithm>
#include <cmath>
#include <string>

namespace haff::md {

template <int D, class Rule, class Thermostat>
void Engine<D, Rule, Thermostat>::reset_clock() {
  const double t0 = now_;
  for (std::uint32_t i = 0; i < n_; ++i) {
    hot(i).t -= t0;
    slot(i).collision -= t0;
    slot(i).crossing -= t0;
  }
  horizon_ -= t0;
  last_global_time_ -= t0;
  last_reorder_time_ -= t0;
  this->reset_frame_clock();
  rebuild_queue();
}

template <int D, class Rule, class Thermostat>
void Engine<D, Rule, Thermostat>::reorder(bool rebuild_calendar) {
  // Counting sort by linear cell index, stable within a cell. head_ serves as the counter array
  // (it is rebuilt afterwards), so the only temporaries are the two index maps.
  std::fill(head_.begin(), head_.end(), 0);
  for (std::uint32_t i = 0; i < n_; ++i) ++head_[cell_index(i)];
  std::int32_t running = 0;
  for (auto& h : head_) {
    const std::int32_t c = h;
    h = running;
    running += c;
  }
  std::vector<std::uint32_t> new_to_old(n_), old_to_new(n_);
  for (std::uint32_t i = 0; i < n_; ++i) {
    const auto k = static_cast<std::uint32_t>(head_[cell_index(i)]++);
    old_to_new[i] = k;
    new_to_old[k] = i;
  }
  blk_.permute(new_to_old);
  permute_in_place(image_, new_to_old);
  for (std::uint32_t i = 0; i < n_; ++i) {
    EventSlot<D>& e = slot(i);
    if (e.partner != no_particle) e.partner = old_to_new[e.partner];
  }
  rule_.permute(new_to_old);
  thermo_.permute(new_to_old);
  rebuild_cell_lists();
  if (rebuild_calendar) rebuild_queue();
  ++ctr_.reorders;
  next_reorder_ = total_events_ + reorder_interval();
  last_reorder_time_ = now_;
}

template <int D, class Rule, class Thermostat>
OverlapReport Engine<D, Rule, Thermostat>::check_overlaps(double tolerance) const {
  OverlapReport rep;
  double min2 = never;
  for (std::uint32_t i = 0; i < n_; ++i) {
    const Particle<D>& a = hot(i);
    Vec<D> xi;
    for (int k = 0; k < D; ++k) xi[k] = a.x[k] + a.v[k] * (now_ - a.t);
    std::array<const Axis*, D> ax;
    for (int k = 0; k < D; ++k) ax[k] = &axis(k, slot(i).cell[k]);
    const int cells = D == 3 ? 27 : 9;
    for (int m = 0; m < cells; ++m) {
      std::int32_t lin = 0;
      Vec<D> sh;
      int rest = m;
      for (int k = 0; k < D; ++k) {
        lin += ax[k]->lin[rest % 3];
        sh[k] = ax[k]->shift[rest % 3];
        rest /= 3;
      }
      for (std::int32_t js = head_[lin]; js >= 0; js = hot(js).next) {
        const auto j = static_cast<std::uint32_t>(js);
        if (j <= i) continue;
        const Particle<D>& b = hot(j);
        Vec<D> r;
        for (int k = 0; k < D; ++k) r[k] = b.x[k] + sh[k] + b.v[k] * (now_ - b.t) - xi[k];
        const double d2 = norm2<D>(r);
        if (d2 < min2) {
          min2 = d2;
          rep.id_i = blk_[i].slot.id;
          rep.id_j = blk_[j].slot.id;
        }
      }
    }
  }
  rep.min_distance = std::sqrt(min2);
  rep.overlapping = rep.min_distance < sigma_ * (1.0 - tolerance);
  return rep;
}

template <int D, class Rule, class Thermostat>
std::size_t Engine<D, Rule, Thermostat>::memory_bytes() const {
  return blk_.size() * sizeof(ParticleBlock<D>) + image_.capacity() * sizeof(image_[0]) +
         head_.capacity() * sizeof(std::int32_t) + occupied_.capacity() * sizeof(std::uint64_t) + queue_.memory_bytes();
}

// --- checkpoint state ------------------------------------------------------------------------------

template <int D, class Rule, class Thermostat>
StateArrays Engine<D, Rule, Thermostat>::save_state() const {
  StateArrays s;
  this->save_frame(s);
  s.put("engine/cells", std::vector<std::int64_t>(grid_.count.begin(), grid_.count.end()));
  s.put_scalar("engine/horizon", horizon_);
  s.put_scalar("engine/next_reorder", next_reorder_);
  s.put_scalar("engine/last_reorder_time", last_reorder_time_);
  s.put_scalar("engine/reorder_events_per_particle", options_.reorder_events_per_particle);
  s.put_scalar("engine/measured_rate", measured_rate_);
  s.put_scalar("engine/last_global_time", last_global_time_);
  s.put_scalar("engine/events_at_last_global", events_at_last_global_);

  std::vector<double> x(n_ * D), v(n_ * D), t(n_), coll(n_), cross(n_);
  std::vector<std::uint64_t> id(n_), count(n_), partner_count(n_);
  std::vector<std::int64_t> image(n_ * D), next(n_), partner(n_), cell(n_ * D), face(n_);
  for (std::size_t i = 0; i < n_; ++i) {
    const Particle<D>& q = hot(i);
    const EventSlot<D>& e = slot(i);
    for (int k = 0; k < D; ++k) {
      x[D * i + k] = q.x[k];
      v[D * i + k] = q.v[k];
      image[D * i + k] = image_[i][k];
      cell[D * i + k] = e.cell[k];
    }
    t[i] = q.t;
    next[i] = q.next;
    count[i] = q.count;
    id[i] = blk_[i].slot.id;
    coll[i] = e.collision;
    cross[i] = e.crossing;
    partner[i] = e.partner == no_particle ? -1 : static_cast<std::int64_t>(e.partner);
    partner_count[i] = e.partner_count;
    face[i] = e.crossing_face;
  }
  s.put("particles/position", std::move(x), D);
  s.put("particles/velocity", std::move(v), D);
  s.put("particles/local_time", std::move(t));
  s.put("particles/id", std::move(id));
  s.put("particles/image", std::move(image), D);
  s.put("particles/velocity_changes", std::move(count));
  s.put("particles/cell_next", std::move(next));
  s.put("particles/cell", std::move(cell), D);
  s.put("events/collision_time", std::move(coll));
  s.put("events/crossing_time", std::move(cross));
  s.put("events/partner", std::move(partner));
  s.put("events/partner_changes", std::move(partner_count));
  s.put("events/crossing_face", std::move(face));
  rule_.save(s);
  thermo_.save(s);
  return s;
}

template <int D, class Rule, class Thermostat>
void Engine<D, Rule, Thermostat>::load_state(const StateArrays& s) {
  this->load_frame_system(s);
  options_.reorder_events_per_particle = s.scalar<double>("engine/reorder_events_per_particle");
  const auto& cells = s.get<std::int64_t>("engine/cells", D);
  // Reproduce the saved grid exactly: its edge is L / count.
  options_.cell_edge = box_.edge[0] / static_cast<double>(cells[0]);
  allocate();
  for (int k = 0; k < D; ++k)
    if (grid_.count[k] != cells[k]) {
      grid_.count[k] = static_cast<std::int32_t>(cells[k]);
      grid_.edge[k] = box_.edge[k] / static_cast<double>(cells[k]);
      grid_.inverse_edge[k] = static_cast<double>(cells[k]) / box_.edge[k];
    }
  build_axis_tables();
  head_.assign(static_cast<std::size_t>(grid_.total()), -1);
  this->load_frame_clock(s);
  horizon_ = s.scalar<double>("engine/horizon");
  next_reorder_ = s.scalar<std::uint64_t>("engine/next_reorder");
  last_reorder_time_ = s.scalar<double>("engine/last_reorder_time");
  measured_rate_ = s.scalar<double>("engine/measured_rate");
  last_global_time_ = s.scalar<double>("engine/last_global_time");
  events_at_last_global_ = s.scalar<std::uint64_t>("engine/events_at_last_global");

  const auto& x = s.get<double>("particles/position", n_, D);
  const auto& v = s.get<double>("particles/velocity", n_, D);
  const auto& t = s.get<double>("particles/local_time", n_);
  const auto& id = s.get<std::uint64_t>("particles/id", n_);
  const auto& image = s.get<std::int64_t>("particles/image", n_, D);
  const auto& count = s.get<std::uint64_t>("particles/velocity_changes", n_);
  const auto& next = s.get<std::int64_t>("particles/cell_next", n_);
  const auto& cell = s.get<std::int64_t>("particles/cell", n_, D);
  const auto& coll = s.get<double>("events/collision_time", n_);
  const auto& cross = s.get<double>("events/crossing_time", n_);
  const auto& partner = s.get<std::int64_t>("events/partner", n_);
  const auto& partner_count = s.get<std::uint64_t>("events/partner_changes", n_);
  const auto& face = s.get<std::int64_t>("events/crossing_face", n_);
  std::vector<bool> pointed(n_, false);
  for (std::size_t i = 0; i < n_; ++i) {
    Particle<D>& q = hot(i);
    EventSlot<D>& e = slot(i);
    for (int k = 0; k < D; ++k) {
      q.x[k] = x[D * i + k];
      q.v[k] = v[D * i + k];
      image_[i][k] = static_cast<std::int32_t>(image[D * i + k]);
      e.cell[k] = static_cast<std::int32_t>(cell[D * i + k]);
      if (e.cell[k] < 0 || e.cell[k] >= grid_.count[k])
        throw std::runtime_error("checkpoint: particles/cell out of range");
    }
    e.cell_lin = grid_.linear(e.cell);
    q.t = t[i];
    q.next = static_cast<std::int32_t>(next[i]);
    if (next[i] >= static_cast<std::int64_t>(n_) || next[i] < -1)
      throw std::runtime_error("checkpoint: particles/cell_next out of range");
    if (next[i] >= 0) pointed[static_cast<std::size_t>(next[i])] = true;
    q.count = static_cast<std::uint32_t>(count[i]);
    blk_[i].slot.id = static_cast<std::uint32_t>(id[i]);
    e.collision = coll[i];
    e.crossing = cross[i];
    e.partner = partner[i] < 0 ? no_particle : static_cast<std::uint32_t>(partner[i]);
    e.partner_count = static_cast<std::uint32_t>(partner_count[i]);
    e.crossing_face = static_cast<std::int8_t>(face[i]);
  }
  // The cell lists keep their saved order: the head of each list is the one particle of the cell
  // that no other particle links to.
  for (std::size_t i = 0; i < n_; ++i)
    if (!pointed[i]) {
      const std::int32_t c = cell_index(static_cast<std::uint32_t>(i));
      if (head_[c] != -1) throw std::runtime_error("checkpoint: inconsistent cell lists");
      head_[c] = static_cast<std::int32_t>(i);
    }
  rebuild_occupancy();
  rule_.resize(n_);
  rule_.load(s, n_);
  thermo_.load(s, n_);
  rebuild_queue();
}

}  // namespace haff::md
