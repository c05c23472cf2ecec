#pragma once
// The storage an observer's View<D> (md/view.hpp) reads when DSMC tracks positions, filled from
// the DSMC state at a sample point: the free-flight positions are unfolded, brought to the
// sample's time and folded into the box with their image counts, which the view's in-place
// reading of the velocity records (untracked positions) cannot do. The copy is one pass over N
// particles per sample.
//
// This is the only place that knows the engine's particle layout (md/particles.hpp: one
// ParticleBlock<D> per particle, its identity in the event slot, image counts beside): when that
// layout changes, only this file follows.

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "md/box.hpp"
#include "md/counters.hpp"
#include "md/particles.hpp"
#include "md/vec.hpp"
#include "md/view.hpp"

namespace haff::md::dsmc {

template <int D>
class ViewBuffer {
 public:
  // Particles in identity order (DSMC never reorders); velocity_of(i) is particle i's velocity.
  // `positions` may be null (not tracked: every position is the origin); otherwise unfolded
  // positions at the particles' `local_times`, brought to `time` and folded into the box here with
  // the image counts kept, so that View::unwrapped_position gives the unfolded position back.
  template <class VelocityOf>
  View<D> fill(VelocityOf velocity_of, const Vec<D>* positions, const double* local_times, std::size_t n,
               const Box<D>& box, double sigma, double mass, double time, const Counters& counters) {
    if (blocks_.size() != n) {
      blocks_.assign(n, ParticleBlock<D>{});
      images_.assign(n, std::array<std::int32_t, D>{});
      for (std::size_t i = 0; i < n; ++i) blocks_[i].slot.id = static_cast<std::uint32_t>(i);
    }
    for (std::size_t i = 0; i < n; ++i) {
      Particle<D>& p = blocks_[i].hot;
      p.v = velocity_of(i);
      p.t = time;  // the view adds v (time - t) = 0 to the stored position
      if (positions != nullptr) {
        for (int k = 0; k < D; ++k) {
          const double L = box.edge[k];
          const double unfolded = positions[i][k] + p.v[k] * (time - local_times[i]);
          const double image = std::floor(unfolded / L);
          double x = unfolded - image * L;
          if (x >= L) x = 0.0;  // round-off at the upper face
          p.x[k] = x;
          images_[i][k] = static_cast<std::int32_t>(image);
        }
      }
    }
    return view(n, box, sigma, mass, time, counters);
  }
  // A view of what the last fill() stored (for several observers sampled at one point).
  [[nodiscard]] View<D> view(std::size_t n, const Box<D>& box, double sigma, double mass, double time,
                             const Counters& counters) const {
    return View<D>(blocks_.data(), images_.data(), n, box, sigma, mass, time, counters);
  }

 private:
  std::vector<ParticleBlock<D>> blocks_;
  std::vector<std::array<std::int32_t, D>> images_;
};

}  // namespace haff::md::dsmc
