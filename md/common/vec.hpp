#pragma once
// Fixed-size vectors for D = 2, 3: plain std::array<double, D> with the few operations the engine
// needs, written as loops the compiler unrolls.

#include <array>
#include <cstddef>

namespace haff::md {

template <int D>
using Vec = std::array<double, D>;

template <int D>
[[nodiscard]] inline double dot(const Vec<D>& a, const Vec<D>& b) {
  double s = a[0] * b[0];
  for (std::size_t k = 1; k < D; ++k) s += a[k] * b[k];
  return s;
}

template <int D>
[[nodiscard]] inline double norm2(const Vec<D>& a) {
  return dot<D>(a, a);
}

}  // namespace haff::md
