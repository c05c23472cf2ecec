#pragma once
// The majorant of the hard-sphere pair rate w_ij = K |g_ij| / (N - 1), K = chi n sigma_T, used by
// the thinning scheme of md/dsmc/simulation.hpp.
//
// A single bound |g| <= 2 u_max (u_max the largest speed) accepts a candidate with probability
// <|g|>/(2 u_max), about 0.21 for 10^5 Maxwellian particles in 3D: u_max sits in the far tail.
// Here the rate is split at a speed s_c into two parts, each with its own bound (the composition
// method of thinning; L. Devroye, Non-Uniform Random Variate Generation, Springer 1986, ch. VI.2):
//     |g| = min(|g|, 2 s_c) + (|g| - 2 s_c)^+ .
//  A: min(|g|, 2 s_c) <= 2 s_c for every pair: candidates uniform over all N(N-1)/2 pairs, total
//     rate K N s_c, accepted with probability min(|g|, 2 s_c)/(2 s_c).
//  B: (|g| - 2 s_c)^+ vanishes unless one of the pair is fast (|v| > s_c, since |g| <= |v_i| +
//     |v_j|), and is at most 2 (u_max - s_c): candidates are (f, j) with f drawn from n_slots >= n_f
//     slots of the list of fast particles (an empty slot rejects) and j uniform among the other
//     N - 1, total rate 2 K n_slots (u_max - s_c), accepted with probability
//     (|g| - 2 s_c)^+ / (2 (u_max - s_c)), halved when j is fast too (such a pair is offered twice).
// The superposition of the two thinned processes is the exact collision process. The fast list
// is kept current at every velocity change; s_c, u_max and n_slots stay fixed between refreshes,
// so the candidate rate only changes when a speed beyond u_max or more than n_slots fast
// particles appear. With s_c chosen at each refresh to minimise the candidate rate (about 2.7
// thermal speeds for a Maxwellian in 3D), a collision costs about 2.75 candidates instead of 4.7.
//
// Speeds are measured relative to a reference velocity V_ref (|g| <= |v_i - V_ref| + |v_j - V_ref|
// holds for any V_ref): the mean velocity found at the previous refresh. In the lab frame a long
// cooling run fails: the centre-of-mass velocity left by round-off (~1e-16 of the initial thermal
// speed) outgrows the thermal speed after ~60 e-foldings of T, every lab speed is then ~|V|, and
// the bound 2|V| >> |g| makes the acceptance collapse (measured: 0.37 -> 0.0035 between tau = 650
// and 800 at r = 0.8); Poisson kicks make V wander physically too.
//
// Records are any type with a velocity `v` (Vec<D>) and an int32 `fast` (index in the fast list,
// or -1), so that the membership is read from the cache line the velocity is already in.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "md/common/vec.hpp"

namespace haff::md::dsmc {

class SpeedSplitMajorant {
 public:
  // Recomputes u_max exactly, chooses s_c from the speed distribution and rebuilds the fast list;
  // returns sum |v - V_ref|^2 with the new V_ref. `temperature_hint` (> 0) scales the histogram of speeds used
  // to choose s_c. The reference velocity becomes the mean velocity of the previous refresh, and
  // this refresh's mean is kept for the next one (no extra pass over the particles).
  template <int D, class Record>
  double refresh(std::vector<Record>& q, double temperature_hint) {
    const std::size_t n = q.size();
    ref_ = next_ref_;
    std::array<double, 3> vsum{};
    // Pass 1: the largest |v|^2, the sum, and a histogram of |v|^2 in bins of width T/8 (64
    // thermal units) over every 4th particle, plenty to place s_c near its optimum.
    const double scale = temperature_hint > 0.0 ? 8.0 / temperature_hint : 0.0;
    std::array<std::uint32_t, bins + 1> hist{};
    double m = 0.0, sum = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      for (int k = 0; k < D; ++k) vsum[k] += q[i].v[k];
      const double v2 = relative_speed2<D>(q[i].v);
      sum += v2;
      m = std::max(m, v2);
      if (i % 4 == 0) {
        const double b = v2 * scale;
        ++hist[b < static_cast<double>(bins) ? static_cast<std::size_t>(b) : bins];
      }
    }
    for (int k = 0; k < D; ++k) next_ref_[k] = vsum[k] / static_cast<double>(n);
    const double sampled = static_cast<double>((n + 3) / 4);
    u2max_ = m;
    const double umax = std::sqrt(m);
    // Choose s_c = sqrt(k / scale) minimising the candidate rate N s + 2 n_slots(s) (u_max - s).
    double best_cost = static_cast<double>(n) * umax;  // s_c = u_max: the single bound
    double best_s2 = m;
    std::size_t above = hist[bins];
    for (std::size_t k = bins; k-- > 1;) {
      above += hist[k];
      const double s2 = static_cast<double>(k) / scale;
      if (!(s2 < m)) continue;
      const double s = std::sqrt(s2);
      const auto fast = static_cast<std::size_t>(static_cast<double>(above) * static_cast<double>(n) / sampled);
      const double cost = static_cast<double>(n) * s + 2.0 * static_cast<double>(slots_for(fast)) * (umax - s);
      if (cost < best_cost) {
        best_cost = cost;
        best_s2 = s2;
      }
    }
    s2_ = best_s2;
    s_ = std::sqrt(s2_);
    // Pass 2: fast particles, |v|^2 > s_c^2.
    fast_.clear();
    for (std::size_t i = 0; i < n; ++i) {
      if (relative_speed2<D>(q[i].v) > s2_) {
        q[i].fast = static_cast<std::int32_t>(fast_.size());
        fast_.push_back(static_cast<std::uint32_t>(i));
      } else {
        q[i].fast = -1;
      }
    }
    slots_ = slots_for(fast_.size());
    return sum;
  }

  // After record i's velocity changed: keeps the fast list current. Returns true when the
  // candidate rate must change (a speed beyond u_max, or more fast particles than slots).
  template <int D, class Record>
  bool update(std::vector<Record>& q, std::uint32_t i) {
    const double v2 = relative_speed2<D>(q[i].v);
    const bool fast = v2 > s2_;
    if (fast != (q[i].fast >= 0)) {
      if (fast) {
        q[i].fast = static_cast<std::int32_t>(fast_.size());
        fast_.push_back(i);
      } else {
        const auto k = static_cast<std::size_t>(q[i].fast);
        const std::uint32_t last = fast_.back();
        fast_[k] = last;
        q[last].fast = static_cast<std::int32_t>(k);
        fast_.pop_back();
        q[i].fast = -1;
      }
    }
    bool changed = false;
    if (v2 > u2max_) {
      u2max_ = v2;
      changed = true;
    }
    if (fast_.size() > slots_) {
      slots_ = slots_for(fast_.size());
      changed = true;
    }
    return changed;
  }

  // Candidate rates of the two parts for K = chi n sigma_T and N particles.
  [[nodiscard]] double rate_a(double K, std::size_t n) const { return K * static_cast<double>(n) * s_; }
  [[nodiscard]] double rate_b(double K) const {
    return 2.0 * K * static_cast<double>(slots_) * (std::sqrt(u2max_) - s_);
  }

  [[nodiscard]] double split_speed() const { return s_; }
  [[nodiscard]] double split_speed2() const { return s2_; }
  // u_max^2: no |v - V_ref|^2 exceeds it.
  [[nodiscard]] double bound2() const { return u2max_; }
  // Squared speed relative to the reference velocity, as the bound and the fast list measure it.
  template <int D>
  [[nodiscard]] double relative_speed2(const Vec<D>& v) const {
    double s = 0.0;
    for (int k = 0; k < D; ++k) s += (v[k] - ref_[k]) * (v[k] - ref_[k]);
    return s;
  }
  [[nodiscard]] double excess_bound() const { return 2.0 * (std::sqrt(u2max_) - s_); }
  [[nodiscard]] std::uint32_t slots() const { return static_cast<std::uint32_t>(slots_); }
  [[nodiscard]] std::size_t fast_count() const { return fast_.size(); }
  // The fast particle in slot k, or -1 for an empty slot.
  [[nodiscard]] std::int64_t in_slot(std::uint32_t k) const {
    return k < fast_.size() ? static_cast<std::int64_t>(fast_[k]) : std::int64_t{-1};
  }

  // For checkpoints: the state beyond what refresh() derives from the velocities.
  [[nodiscard]] std::vector<double> scalars() const {
    return {u2max_,       s2_,          s_,          static_cast<double>(slots_), ref_[0], ref_[1], ref_[2],
            next_ref_[0], next_ref_[1], next_ref_[2]};
  }
  static constexpr std::size_t scalar_count = 10;
  [[nodiscard]] const std::vector<std::uint32_t>& fast_list() const { return fast_; }
  template <class Record>
  void restore(const std::vector<double>& scalars, const std::vector<std::uint32_t>& fast, std::vector<Record>& q) {
    u2max_ = scalars.at(0);
    s2_ = scalars.at(1);
    s_ = scalars.at(2);
    slots_ = static_cast<std::size_t>(scalars.at(3));
    for (std::size_t k = 0; k < 3; ++k) {
      ref_[k] = scalars.at(4 + k);
      next_ref_[k] = scalars.at(7 + k);
    }
    fast_ = fast;
    for (auto& r : q) r.fast = -1;
    for (std::size_t k = 0; k < fast_.size(); ++k) q.at(fast_[k]).fast = static_cast<std::int32_t>(k);
  }

 private:
  static constexpr std::size_t bins = 512;  // of width T/8: |v|^2 up to 64 T resolved
  // Slots beyond the fast particles counted at the refresh: a quarter more, and at least 16, so
  // that the count rarely outgrows them before the next refresh.
  static std::size_t slots_for(std::size_t n_fast) { return n_fast + n_fast / 4 + 16; }

  double u2max_ = 0.0;  // >= every |v|^2
  double s2_ = 0.0, s_ = 0.0;
  std::size_t slots_ = 16;
  std::vector<std::uint32_t> fast_;   // particles with |v - V_ref|^2 > s2_
  std::array<double, 3> ref_{};       // V_ref (the first D components)
  std::array<double, 3> next_ref_{};  // the mean velocity at the last refresh: the next V_ref
};

}  // namespace haff::md::dsmc
