#pragma once
// Particle snapshots: positions (folded into the box) and velocities (lab frame) of every
// particle, by identity, at requested points. They go to /particles/all of the result file
// (first realisation only), not into an ensemble series.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "md/observers/recorder.hpp"

namespace haff::md {

struct Snapshot {
  std::int64_t step = 0;  // collision count
  double time = 0.0, tau = 0.0;
  std::vector<double> position, velocity;  // N x d, by particle identity
  bool operator==(const Snapshot&) const = default;
};

template <int D>
class SnapshotRecorder final : public Recorder<D> {
 public:
  SnapshotRecorder(Clock clock, std::vector<double> points) : clock_(clock), points_(std::move(points)) {
    require_increasing(points_, "snapshots");
  }

  [[nodiscard]] double next_tau() const override { return clock_ == Clock::tau ? next_point() : infinity; }
  [[nodiscard]] double next_time() const override { return clock_ == Clock::time ? next_point() : infinity; }
  void sample(const View<D>& view, Clock) override {
    frames_.push_back(Snapshot{static_cast<std::int64_t>(view.counters().collisions), view.time(), view.tau(),
                               view.positions_by_id(), view.velocities_by_id()});
  }
  [[nodiscard]] std::vector<SeriesRecord> records() const override { return {}; }
  [[nodiscard]] const std::vector<Snapshot>& frames() const { return frames_; }

  void save(StateArrays& s, const std::string& prefix) const override {
    s.put_scalar(prefix + "/frames", static_cast<std::uint64_t>(frames_.size()));
    for (std::size_t f = 0; f < frames_.size(); ++f) {
      const std::string p = prefix + "/" + std::to_string(f);
      s.put(p + "/clock", std::vector<double>{frames_[f].time, frames_[f].tau});
      s.put_scalar(p + "/step", frames_[f].step);
      s.put(p + "/position", frames_[f].position);
      s.put(p + "/velocity", frames_[f].velocity);
    }
  }
  void load(const StateArrays& s, const std::string& prefix) override {
    frames_.clear();
    const auto n = s.scalar<std::uint64_t>(prefix + "/frames");
    for (std::uint64_t f = 0; f < n; ++f) {
      const std::string p = prefix + "/" + std::to_string(f);
      const auto& clock = s.get<double>(p + "/clock", 2);
      frames_.push_back(Snapshot{s.scalar<std::int64_t>(p + "/step"), clock[0], clock[1],
                                 s.get<double>(p + "/position"), s.get<double>(p + "/velocity")});
    }
  }

 private:
  static constexpr double infinity = std::numeric_limits<double>::infinity();
  [[nodiscard]] double next_point() const {
    return frames_.size() < points_.size() ? points_[frames_.size()] : infinity;
  }
  Clock clock_;
  std::vector<double> points_;
  std::vector<Snapshot> frames_;
};

}  // namespace haff::md
