#pragma once
// Event-time predictions: when two spheres touch, and when a particle leaves its cell.
//
// Pair contact (Allen & Tildesley, Computer Simulation of Liquids, 2nd ed., OUP 2017, sec. 3.7):
// with r = x_j - x_i and v = v_j - v_i, the pair touches at the smaller root of
// |r + v t|^2 = sigma^2, which exists iff b = r.v < 0 (approaching) and b^2 - v^2 (r^2 - sigma^2) > 0.
// The root is computed as t = c / (-b + sqrt(b^2 - v^2 c)), c = r^2 - sigma^2, which never
// cancels. Round-off safety: a pair that round-off has left slightly overlapping (c <= 0) while
// approaching collides immediately (t = 0), so pairs never pass through each other; a pair at
// contact that is separating (b >= 0) never collides, so a pair that has just collided never
// loops (see docs/engine.md, "Exactness").

#include <cmath>
#include <limits>

#include "md/common/vec.hpp"

namespace haff::md {

inline constexpr double never = std::numeric_limits<double>::infinity();

// Time until contact from now, or `never`. `r` and `v` as above.
template <int D>
[[nodiscard]] inline double contact_time(const Vec<D>& r, const Vec<D>& v, double sigma2) {
  const double b = dot<D>(r, v);
  if (b >= 0.0) return never;
  const double c = norm2<D>(r) - sigma2;
  if (c <= 0.0) return 0.0;
  const double v2 = norm2<D>(v);
  const double disc = b * b - v2 * c;
  if (disc <= 0.0) return never;
  return c / (std::sqrt(disc) - b);
}

// As contact_time, but returns `never` without a square root when the contact cannot come before
// `limit` (a lower bound on the root is c / (-2b), since sqrt(disc) <= -b).
template <int D>
[[nodiscard]] inline double contact_time_before(const Vec<D>& r, const Vec<D>& v, double sigma2, double limit) {
  const double b = dot<D>(r, v);
  if (b >= 0.0) return never;
  const double c = norm2<D>(r) - sigma2;
  if (c <= 0.0) return 0.0;
  if (c >= -2.0 * b * limit) return never;
  const double v2 = norm2<D>(v);
  const double disc = b * b - v2 * c;
  if (disc <= 0.0) return never;
  return c / (std::sqrt(disc) - b);
}

}  // namespace haff::md
