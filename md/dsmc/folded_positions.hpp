#pragma once
// Positions for an observer's View<D> (md/common/view.hpp) when DSMC tracks them: DSMC keeps unfolded
// free-flight positions at each particle's last collision; at a sample point they are brought to
// the sample's time and folded into the box, with the image counts kept so that
// View::unwrapped_position gives the unfolded position back. One pass over N particles per sample;
// the velocities are read in place from DSMC's records.

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "md/common/box.hpp"
#include "md/common/vec.hpp"
#include "md/common/view.hpp"

namespace haff::md::dsmc {

template <int D>
class FoldedPositions {
 public:
  // Particles in identity order (DSMC never reorders); velocity_of(i) is particle i's velocity,
  // `positions` its unfolded position at `local_times[i]`.
  template <class VelocityOf>
  void fill(VelocityOf velocity_of, const Vec<D>* positions, const double* local_times, std::size_t n,
            const Box<D>& box, double time) {
    folded_.resize(n);
    images_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const Vec<D>& v = velocity_of(i);
      for (int k = 0; k < D; ++k) {
        const double L = box.edge[k];
        const double unfolded = positions[i][k] + v[k] * (time - local_times[i]);
        const double image = std::floor(unfolded / L);
        double x = unfolded - image * L;
        if (x >= L) x = 0.0;  // round-off at the upper face
        folded_[i][k] = x;
        images_[i][k] = static_cast<std::int32_t>(image);
      }
    }
  }
  // Points `arrays` at what the last fill() stored: positions at the view's time, and images.
  void attach(ParticleArrays<D>& arrays) const {
    arrays.x = reinterpret_cast<const std::byte*>(folded_.data());
    arrays.x_stride = sizeof(Vec<D>);
    arrays.t = nullptr;
    arrays.image = images_.data();
  }

 private:
  std::vector<Vec<D>> folded_;
  std::vector<std::array<std::int32_t, D>> images_;
};

}  // namespace haff::md::dsmc
