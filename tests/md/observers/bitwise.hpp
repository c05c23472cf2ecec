#pragma once
#include <cstring>
#include <vector>

namespace haff::md::testing {

// Equal to the last bit, NaN included.
inline bool bitwise_equal(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

}  // namespace haff::md::testing
