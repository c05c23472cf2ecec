#pragma once
// The arithmetic the windowed engine (md/edmd/windows/engine.hpp) and its brute-force reference
// (md/edmd/windows/reference.hpp) share, so that both produce the same collisions to the last bit.
//
// A body's position is stored at its own last velocity change (collision or kick) and is never
// moved otherwise: not at window starts, not at re-box events. The contact time of a pair is a
// pure function of the two bodies' stored states: both are extrapolated to the later of their two
// local times, t0 = max(t_i, t_j), and the quadratic is solved from there. Whoever tests the pair
// and whenever, the result has the same bits. (Advancing positions at window starts instead makes
// the result depend on the window history, and round-off then grows about 20x per collision.)
//
// The periodic image of the pair is the one nearest at the time of the test; a pair that touches
// within the span of a swept box is that close during the whole span, so the image is unique as
// long as a box's travel stays below (L/2 - sigma)/2 (md/edmd/windows/engine.hpp caps it there).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "md/common/box.hpp"
#include "md/common/vec.hpp"
#include "md/edmd/predict.hpp"
#include "md/rules/collision_law.hpp"

namespace haff::md::windows {

// One particle's dynamic state: 64 bytes in 3D (48 in 2D), one cache line per pair test.
template <int D>
struct alignas(16) Body {
  Vec<D> x{};               // position at local time t, folded into the box at t
  Vec<D> v{};               // current velocity
  double t = 0.0;           // time of the last velocity change
  std::uint32_t count = 0;  // velocity changes so far (lazy invalidation of predictions)
  std::uint32_t stamp = 0;  // last scan that tested this body (de-duplicates a scan's pair tests)
};
static_assert(sizeof(Body<3>) == 64);
static_assert(sizeof(Body<2>) == 48);

// The integer nearest to q, halves away from zero: odd in q to the last bit (so a pair gives the
// same image whichever partner tests it), and a truncating conversion rather than a library call
// (nearbyint is one without SSE4.1).
[[nodiscard]] inline double nearest_integer(double q) {
  return static_cast<double>(static_cast<std::int64_t>(q + (q > 0.0 ? 0.5 : -0.5)));
}

// Absolute contact time of bodies a and b before `limit`, or `never`. `now` (>= both local
// times) picks the periodic image: the nearest one at time now.
template <int D>
[[nodiscard]] inline double pair_contact_time(const Body<D>& a, const Body<D>& b, double now, double limit,
                                              const Box<D>& box, const Vec<D>& inverse_box_edge, double sigma2) {
  const double t0 = std::max(a.t, b.t);
  const double ta = t0 - a.t, tb = t0 - b.t, tn = now - t0;
  Vec<D> r, v;
  for (int k = 0; k < D; ++k) {
    const double dx = (b.x[k] + b.v[k] * tb) - (a.x[k] + a.v[k] * ta);
    v[k] = b.v[k] - a.v[k];
    const double s = nearest_integer((dx + v[k] * tn) * inverse_box_edge[k]);
    r[k] = dx - s * box.edge[k];
  }
  // The prune bound of contact_time_before is a lower bound on the root in exact arithmetic;
  // the relative margin keeps round-off from pruning a root just below the limit.
  const double span = limit - t0;
  const double dt = contact_time_before<D>(r, v, sigma2, span + 1e-12 * std::abs(span) + 1e-300);
  if (dt == never) return never;
  const double t = t0 + dt;
  return t < limit ? t : never;
}

// Brings a body's position to time t (its new local time) and folds it into the box; `image`
// counts the box edges crossed.
template <int D>
inline void advance_and_fold(Body<D>& b, double t, const Box<D>& box, std::array<std::int32_t, D>& image) {
  const double dt = t - b.t;
  for (int k = 0; k < D; ++k) {
    double x = b.x[k] + b.v[k] * dt;
    const double L = box.edge[k];
    if (x >= L || x < 0.0) {
      const double shift = std::floor(x / L);
      x -= shift * L;
      image[k] += static_cast<std::int32_t>(shift);
      if (x >= L) {  // x rounded to L after adding L to a tiny negative number
        x = 0.0;
        image[k] += 1;
      }
      if (x < 0.0) x = 0.0;
    }
    b.x[k] = x;
  }
  b.t = t;
}

// What a collision did (for counters and observers).
template <int D>
struct Impulse {
  Vec<D> r{};                   // x_a - x_b at contact (minimum image)
  double r2 = 0.0;              // |r|^2
  CollisionOutcome<D> outcome;  // what the collision law did
  bool grazing = false;         // no normal approach after round-off: no impulse
};

// Collision of bodies a and b (memory indices ia, ib) at time t: both are brought to t and
// folded, then the collision law (md/rules/collision_law.hpp) is applied. Symmetric in (a, b) to
// the last bit.
template <int D, class Rule>
inline Impulse<D> collide_bodies(Body<D>& a, Body<D>& b, std::uint32_t ia, std::uint32_t ib, double t,
                                 const Box<D>& box, double mass, Rule& rule, std::array<std::int32_t, D>& image_a,
                                 std::array<std::int32_t, D>& image_b) {
  advance_and_fold<D>(a, t, box, image_a);
  advance_and_fold<D>(b, t, box, image_b);
  ++a.count;
  ++b.count;
  Impulse<D> out;
  Vec<D> dv;
  for (int k = 0; k < D; ++k) {
    out.r[k] = box.minimum_image(a.x[k] - b.x[k], k);
    dv[k] = a.v[k] - b.v[k];
  }
  const double bn = dot<D>(out.r, dv);
  if (!(bn < 0.0)) {
    out.grazing = true;
    return out;
  }
  out.r2 = norm2<D>(out.r);
  out.outcome = collide_pair<D>(rule, ia, ib, t, out.r, out.r2, bn, a.v, b.v, mass);
  return out;
}

}  // namespace haff::md::windows
