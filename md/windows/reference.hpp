#pragma once
// Brute-force O(N^2) reference for the windowed engine, with the same arithmetic
// (md/windows/pair_arithmetic.hpp): positions stored at each particle's last collision, contact
// times solved from the later of the two last-collision times. It tests every pair at every
// window start and every particle against all others after its velocity changes, so it needs no
// grid at all; the windowed engine must reproduce its collisions pair by pair, in the same order,
// with bit-identical times.
//
// Its windows only serve to re-pick the periodic image of far pairs: each is short enough that
// sigma + 2 v_max W < L/2, so a pair that touches in it is nearest in that image throughout.
// For tests and validation only: the cost per collision is O(N).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "md/engine.hpp"
#include "md/windows/pair_arithmetic.hpp"

namespace haff::md::windows {

template <int D, class Rule>
class BruteForceReference {
 public:
  struct Collision {
    double t;
    std::uint32_t a, b;  // identities, a < b
    friend bool operator==(const Collision&, const Collision&) = default;
  };

  BruteForceReference(const InitialState<D>& init, Rule rule)
      : box_(init.box), sigma2_(init.sigma * init.sigma), sigma_(init.sigma), mass_(init.mass), rule_(std::move(rule)) {
    const std::size_t n = init.positions.size();
    bodies_.resize(n);
    image_.assign(n, std::array<std::int32_t, D>{});
    cand_.assign(n, Candidate{});
    for (int k = 0; k < D; ++k) inverse_box_[k] = 1.0 / box_.edge[k];
    for (std::size_t i = 0; i < n; ++i)
      for (int k = 0; k < D; ++k) {
        bodies_[i].x[k] = box_.wrap(init.positions[i][k], k);
        bodies_[i].v[k] = init.velocities[i][k];
      }
    rule_.resize(n);
    start_window(0.0);
  }

  // Runs until `collisions` collisions have happened in all (grazing contacts not counted).
  void run_collisions(std::uint64_t collisions) {
    const auto n = static_cast<std::uint32_t>(bodies_.size());
    while (log_.size() < collisions) {
      std::uint32_t i = 0;
      for (std::uint32_t k = 1; k < n; ++k)
        if (cand_[k].time < cand_[i].time) i = k;
      if (!(cand_[i].time < window_end_)) {
        if (window_end_ == never) return;  // nothing moves
        start_window(window_end_);
        continue;
      }
      now_ = std::max(now_, cand_[i].time);
      const Candidate c = cand_[i];
      const std::uint32_t j = c.partner;
      cand_[i] = Candidate{};
      if (bodies_[j].count == c.partner_count) {
        const Impulse<D> imp =
            collide_bodies<D>(bodies_[i], bodies_[j], i, j, now_, box_, mass_, rule_, image_[i], image_[j]);
        if (imp.grazing) {
          ++grazing_;
        } else {
          log_.push_back(Collision{now_, std::min(i, j), std::max(i, j)});
          energy_loss_ += imp.loss;
        }
        cand_[j] = Candidate{};
        rescan(i);
        rescan(j);
      } else {
        rescan(i);
      }
    }
  }

  [[nodiscard]] const std::vector<Collision>& log() const { return log_; }
  [[nodiscard]] const std::vector<Body<D>>& bodies() const { return bodies_; }
  [[nodiscard]] double time() const { return now_; }
  [[nodiscard]] double energy_loss() const { return energy_loss_; }
  [[nodiscard]] std::uint64_t grazing() const { return grazing_; }

 private:
  struct Candidate {
    double time = never;
    std::uint32_t partner = no_particle;
    std::uint32_t partner_count = 0;
  };
  void offer(std::uint32_t a, std::uint32_t b, double t) {
    Candidate& c = cand_[a];
    if (t < c.time || (t == c.time && b < c.partner)) {
      c = Candidate{t, b, bodies_[b].count};
    }
  }
  void test(std::uint32_t i, std::uint32_t j) {
    const double t = pair_contact_time<D>(bodies_[i], bodies_[j], now_, window_end_, box_, inverse_box_, sigma2_);
    if (t == never) return;
    offer(i, j, t);
    offer(j, i, t);
  }
  void rescan(std::uint32_t i) {
    const auto n = static_cast<std::uint32_t>(bodies_.size());
    for (std::uint32_t j = 0; j < n; ++j)
      if (j != i) test(i, j);
  }
  void start_window(double T) {
    now_ = T;
    double v2 = 0.0;
    for (const auto& b : bodies_) v2 = std::max(v2, norm2<D>(b.v));
    double half = never;
    for (int k = 0; k < D; ++k) half = std::min(half, 0.5 * box_.edge[k] - sigma_);
    window_end_ = v2 > 0.0 ? T + 0.9 * half / (2.0 * std::sqrt(v2)) : never;
    const auto n = static_cast<std::uint32_t>(bodies_.size());
    for (auto& c : cand_) c = Candidate{};
    for (std::uint32_t i = 0; i < n; ++i)
      for (std::uint32_t j = i + 1; j < n; ++j) test(i, j);
  }

  Box<D> box_;
  Vec<D> inverse_box_{};
  double sigma2_, sigma_, mass_;
  Rule rule_;
  std::vector<Body<D>> bodies_;
  std::vector<std::array<std::int32_t, D>> image_;
  std::vector<Candidate> cand_;
  double now_ = 0.0, window_end_ = 0.0;
  double energy_loss_ = 0.0;
  std::uint64_t grazing_ = 0;
  std::vector<Collision> log_;
};

}  // namespace haff::md::windows
