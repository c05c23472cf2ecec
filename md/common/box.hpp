#pragma once
// Periodic rectangular box in D dimensions (D = 2: hard disks, D = 3: hard spheres).

#include <array>
#include <cstddef>

namespace haff::md {

template <int D>
struct Box {
  static_assert(D == 2 || D == 3, "haff simulates d = 2 or d = 3");
  std::array<double, D> edge{};

  [[nodiscard]] double volume() const {
    double v = 1.0;
    for (double e : edge) v *= e;
    return v;
  }

  // Folds x into [0, edge) assuming it lies within one box length of it, which holds for
  // particles advanced by less than a box length between wraps. Cheaper than std::remainder.
  [[nodiscard]] double wrap(double x, int k) const {
    const double L = edge[static_cast<std::size_t>(k)];
    if (x >= L) x -= L;
    if (x < 0.0) x += L;
    // x may round to exactly L after adding L to a tiny negative number.
    return x >= L ? 0.0 : x;
  }

  // Minimum-image separation component, for |dx| < 1.5 L.
  [[nodiscard]] double minimum_image(double dx, int k) const {
    const double L = edge[static_cast<std::size_t>(k)];
    if (dx > 0.5 * L) dx -= L;
    if (dx < -0.5 * L) dx += L;
    return dx;
  }
};

// Cubic box holding n_particles at number density n.
template <int D>
Box<D> cubic_box_for_density(std::size_t n_particles, double number_density);

}  // namespace haff::md
