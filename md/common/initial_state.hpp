#pragma once
// The state a solver starts from: the box, the particles' diameter and mass, and their positions
// and velocities. md/init/ draws the standard ones; the EDMD engine takes it whole, DSMC only the
// velocities.

#include <vector>

#include "md/common/box.hpp"
#include "md/common/vec.hpp"

namespace haff::md {

template <int D>
struct InitialState {
  Box<D> box;
  double sigma = 1.0;
  double mass = 1.0;
  std::vector<Vec<D>> positions;
  std::vector<Vec<D>> velocities;
};

}  // namespace haff::md
