#pragma once
// Brute-force O(N^2) reference for the windowed engine, with the same arithmetic
// (md/edmd/windows/pair_arithmetic.hpp): positions stored at each particle's last collision, contact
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
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "md/edmd/engine.hpp"
#include "md/edmd/windows/pair_arithmetic.hpp"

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
    leaves_ = std::bit_ceil(n);
    tree_.assign(2 * leaves_, no_particle);
    for (std::size_t i = 0; i < n; ++i) tree_[leaves_ + i] = static_cast<std::uint32_t>(i);
    for (int k = 0; k < D; ++k) {
      inverse_box_[k] = 1.0 / box_.edge[k];
      sx_[k].assign(n, 0.0f);
      sv_[k].assign(n, 0.0f);
      margin2_ = std::max(margin2_, 1e-6 * box_.edge[k] * box_.edge[k]);
    }
    keep_.assign(n, 0);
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
    while (log_.size() < collisions) {
      const std::uint32_t i = tree_[1];
      if (!(cand_[i].time < window_end_)) {
        if (window_end_ == never) return;  // nothing moves
        start_window(window_end_);
        continue;
      }
      now_ = std::max(now_, cand_[i].time);
      const Candidate c = cand_[i];
      const std::uint32_t j = c.partner;
      set(i, Candidate{});
      if (bodies_[j].count == c.partner_count) {
        const Impulse<D> imp =
            collide_bodies<D>(bodies_[i], bodies_[j], i, j, now_, box_, mass_, rule_, image_[i], image_[j]);
        if (imp.grazing) {
          ++grazing_;
        } else {
          log_.push_back(Collision{now_, std::min(i, j), std::max(i, j)});
          energy_loss_ += imp.outcome.loss;
        }
        set(j, Candidate{});
        refresh(j);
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
  [[nodiscard]] std::uint64_t windows_started() const { return windows_; }
  [[nodiscard]] std::uint64_t rescans() const { return rescans_; }

 private:
  struct Candidate {
    double time = never;
    std::uint32_t partner = no_particle;
    std::uint32_t partner_count = 0;
  };
  // The earliest candidate (ties to the lower index) is at the root of a tournament tree.
  [[nodiscard]] bool earlier(std::uint32_t a, std::uint32_t b) const {
    if (b == no_particle) return a != no_particle;
    if (a == no_particle) return false;
    return cand_[a].time < cand_[b].time || (cand_[a].time == cand_[b].time && a < b);
  }
  void set(std::uint32_t i, const Candidate& c) {
    cand_[i] = c;
    for (std::size_t k = (leaves_ + i) / 2; k >= 1; k /= 2)
      tree_[k] = earlier(tree_[2 * k], tree_[2 * k + 1]) ? tree_[2 * k] : tree_[2 * k + 1];
  }
  void offer(std::uint32_t a, std::uint32_t b, double t) {
    const Candidate& c = cand_[a];
    if (t < c.time || (t == c.time && b < c.partner)) set(a, Candidate{t, b, bodies_[b].count});
  }
  // A conservative filter before the exact tests of i against the particles j >= first: j is
  // kept unless it is further from i now than the pair can close before the window ends,
  // |d| > sigma + |v_rel| (end - now), tested as d^2 > 2 sigma^2 + 2 v_rel^2 (end - now)^2 (an
  // upper bound of the right side squared) in single precision, with margins far above its
  // round-off. It only saves time; the exact test decides. Positions at the window start in
  // structure-of-arrays form make it a plain loop the compiler vectorises.
  void test_against(std::uint32_t i, std::uint32_t first) {
    const auto n = static_cast<std::uint32_t>(bodies_.size());
    const auto since = static_cast<float>(now_ - window_start_);
    const double left = window_end_ - now_;
    const auto c0 = static_cast<float>(1.01 * (2.0 * sigma2_ + margin2_));
    const auto c1 = static_cast<float>(1.01 * 2.0 * left * left);
    std::array<float, D> xi, vi, L, inverse;
    for (int k = 0; k < D; ++k) {
      vi[k] = sv_[k][i];
      xi[k] = sx_[k][i] + vi[k] * since;
      L[k] = static_cast<float>(box_.edge[k]);
      inverse[k] = static_cast<float>(inverse_box_[k]);
    }
    std::array<const float*, D> x, v;
    for (int k = 0; k < D; ++k) {
      x[k] = sx_[k].data();
      v[k] = sv_[k].data();
    }
    std::int32_t* __restrict keep = keep_.data();
    for (std::uint32_t j = first; j < n; ++j) {
      float d2 = 0.0f, v2 = 0.0f;
      for (int k = 0; k < D; ++k) {
        float d = (x[k][j] + v[k][j] * since) - xi[k];
        // Nearest image without a branch: adding and subtracting 1.5 * 2^23 rounds to an integer.
        const float m = (d * inverse[k] + 12582912.0f) - 12582912.0f;
        d -= m * L[k];
        const float w = v[k][j] - vi[k];
        d2 += d * d;
        v2 += w * w;
      }
      keep[j] = d2 <= c0 + c1 * v2 ? 1 : 0;
    }
    for (std::uint32_t j = first; j < n; ++j)
      if (keep_[j] != 0 && j != i) test(i, j);
  }
  // Single-precision copy of particle i's position at the window start (folded) and velocity.
  void refresh(std::uint32_t i) {
    const Body<D>& b = bodies_[i];
    for (int k = 0; k < D; ++k) {
      double x = b.x[k] + b.v[k] * (window_start_ - b.t);
      x -= std::floor(x * inverse_box_[k]) * box_.edge[k];
      sx_[k][i] = static_cast<float>(x);
      sv_[k][i] = static_cast<float>(b.v[k]);
    }
  }
  void test(std::uint32_t i, std::uint32_t j) {
    const double t = pair_contact_time<D>(bodies_[i], bodies_[j], now_, window_end_, box_, inverse_box_, sigma2_);
    if (t == never) return;
    offer(i, j, t);
    offer(j, i, t);
  }
  void rescan(std::uint32_t i) {
    ++rescans_;
    refresh(i);
    test_against(i, 0);
  }
  void start_window(double T) {
    ++windows_;
    now_ = T;
    double v2 = 0.0;
    for (const auto& b : bodies_) v2 = std::max(v2, norm2<D>(b.v));
    double half = never;
    for (int k = 0; k < D; ++k) half = std::min(half, 0.5 * box_.edge[k] - sigma_);
    // 0.4 of the longest safe window: shorter windows sharpen the filter but cost more starts.
    window_end_ = v2 > 0.0 ? T + 0.4 * 0.9 * half / (2.0 * std::sqrt(v2)) : never;
    const auto n = static_cast<std::uint32_t>(bodies_.size());
    window_start_ = T;
    for (std::uint32_t i = 0; i < n; ++i) {
      set(i, Candidate{});
      refresh(i);
    }
    for (std::uint32_t i = 0; i < n; ++i) test_against(i, i + 1);
  }

  Box<D> box_;
  Vec<D> inverse_box_{};
  double sigma2_, sigma_, mass_;
  Rule rule_;
  std::vector<Body<D>> bodies_;
  std::vector<std::array<std::int32_t, D>> image_;
  std::vector<Candidate> cand_;
  std::size_t leaves_ = 1;
  std::vector<std::uint32_t> tree_;  // tournament tree: node k holds the earlier of its children
  double now_ = 0.0, window_start_ = 0.0, window_end_ = 0.0;
  double margin2_ = 0.0;  // squared absolute margin of the single-precision filter
  std::array<std::vector<float>, D> sx_, sv_;
  std::vector<std::int32_t> keep_;
  double energy_loss_ = 0.0;
  std::uint64_t grazing_ = 0, windows_ = 0, rescans_ = 0;
  std::vector<Collision> log_;
};

}  // namespace haff::md::windows
