#pragma once
// In-place permutation of per-particle arrays: a[k] <- a[new_to_old[k]], following cycles so no
// second copy of the array is needed (peak memory matters at N = 10^6).

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace haff::md {

template <class T>
void permute_in_place(std::vector<T>& a, const std::vector<std::uint32_t>& new_to_old, std::size_t stride = 1) {
  const std::size_t n = new_to_old.size();
  std::vector<bool> done(n, false);
  std::vector<T> tmp(stride);
  for (std::size_t s = 0; s < n; ++s) {
    if (done[s]) continue;
    for (std::size_t c = 0; c < stride; ++c) tmp[c] = std::move(a[s * stride + c]);
    std::size_t k = s;
    for (;;) {
      done[k] = true;
      const std::size_t src = new_to_old[k];
      if (src == s) {
        for (std::size_t c = 0; c < stride; ++c) a[k * stride + c] = std::move(tmp[c]);
        break;
      }
      for (std::size_t c = 0; c < stride; ++c) a[k * stride + c] = std::move(a[src * stride + c]);
      k = src;
    }
  }
}

// The same for a raw array of new_to_old.size() elements.
template <class T>
void permute_in_place(T* a, const std::vector<std::uint32_t>& new_to_old) {
  const std::size_t n = new_to_old.size();
  std::vector<bool> done(n, false);
  for (std::size_t s = 0; s < n; ++s) {
    if (done[s]) continue;
    T tmp = a[s];
    std::size_t k = s;
    for (;;) {
      done[k] = true;
      const std::size_t src = new_to_old[k];
      if (src == s) {
        a[k] = tmp;
        break;
      }
      a[k] = a[src];
      k = src;
    }
  }
}

}  // namespace haff::md
