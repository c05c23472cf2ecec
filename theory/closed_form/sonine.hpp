#pragma once
// The first Sonine coefficient a2 in the linear approximation, header-only (see statics.hpp).

namespace haff::theory::closed_form {

// van Noije & Ernst, Granular Matter 1, 57 (1998): a2 = 16 (1 - r)(1 - 2 r^2) / D(d, r) with
// D = 9 + 24 d - r (41 - 8 d) + 30 r^2 (1 - r) in the homogeneous cooling state and
// D = 73 + 56 d - 3 r (35 + 8 d) + 30 r^2 (1 - r) under white-noise heating.
inline double a2_linear(int d, double r, bool white_noise) {
  const double dd = d;
  const double numerator = 16.0 * (1.0 - r) * (1.0 - 2.0 * r * r);
  const double denominator = white_noise ? 73.0 + 56.0 * dd - 3.0 * r * (35.0 + 8.0 * dd) + 30.0 * r * r * (1.0 - r)
                                         : 9.0 + 24.0 * dd - r * (41.0 - 8.0 * dd) + 30.0 * r * r * (1.0 - r);
  return numerator / denominator;
}

}  // namespace haff::theory::closed_form
