#include "md/observers/wave_shells.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

namespace haff::md {

namespace {

struct Vector {
  std::array<std::int32_t, 3> n{};
  double k = 0.0;
};

double length(const std::array<std::int32_t, 3>& n, const std::vector<double>& edges) {
  double s = 0.0;
  for (std::size_t a = 0; a < edges.size(); ++a) {
    const double ka = 2.0 * std::numbers::pi * n[a] / edges[a];
    s += ka * ka;
  }
  return std::sqrt(s);
}

// One of each pair +-n: the first non-zero component is positive.
bool upper_half(const std::array<std::int32_t, 3>& n, int d) {
  for (int a = 0; a < d; ++a)
    if (n[a] != 0) return n[a] > 0;
  return false;
}

std::vector<std::array<std::int32_t, 3>> diagonal_directions(int d) {
  if (d == 2) return {{1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, -1, 0}};
  return {{1, 0, 0}, {0, 1, 0},  {0, 0, 1}, {1, 1, 0},  {1, -1, 0}, {1, 0, 1},  {1, 0, -1},
          {0, 1, 1}, {0, 1, -1}, {1, 1, 1}, {1, 1, -1}, {1, -1, 1}, {1, -1, -1}};
}

void add_shell(WaveShells& w, const std::vector<Vector>& members) {
  double sum = 0.0;
  for (const auto& v : members) {
    for (int a = 0; a < w.d; ++a) w.n.push_back(v.n[a]);
    sum += v.k;
  }
  w.k.push_back(sum / static_cast<double>(members.size()));
  w.count.push_back(static_cast<double>(members.size()));
  w.first.push_back(w.vectors());
}

}  // namespace

std::size_t WaveShells::exact_shells() const {
  std::size_t s = 0;
  while (s < shells() && first[s + 1] <= exact_vectors) ++s;
  return s;
}

WaveShells make_wave_shells(const std::vector<double>& edges, double sigma, const StructureOptions& c) {
  const int d = static_cast<int>(edges.size());
  if (d != 2 && d != 3) throw std::invalid_argument("wave shells: the box must have 2 or 3 edges");
  const double two_pi = 2.0 * std::numbers::pi;
  const double longest = *std::max_element(edges.begin(), edges.end());
  const double k_exact = c.exact_k * two_pi / longest;
  const double tolerance = 1e-9;

  std::array<std::int32_t, 3> reach{};
  for (int a = 0; a < d; ++a) reach[a] = static_cast<std::int32_t>(std::floor(k_exact * edges[a] / two_pi + tolerance));
  std::vector<Vector> exact;
  std::array<std::int32_t, 3> n{};
  for (n[0] = -reach[0]; n[0] <= reach[0]; ++n[0])
    for (n[1] = -reach[1]; n[1] <= reach[1]; ++n[1])
      for (n[2] = d == 3 ? -reach[2] : 0; n[2] <= (d == 3 ? reach[2] : 0); ++n[2]) {
        if (!upper_half(n, d)) continue;
        const double k = length(n, edges);
        if (k <= k_exact * (1.0 + tolerance)) exact.push_back({n, k});
      }
  if (exact.empty())
    throw std::invalid_argument(
        fmt::format("wave shells: no wave vector of the box lies within exact_k = {} (in units of 2 pi/L)", c.exact_k));
  std::sort(exact.begin(), exact.end(),
            [](const Vector& a, const Vector& b) { return a.k < b.k || (a.k == b.k && a.n < b.n); });

  WaveShells w;
  w.d = d;
  w.first.push_back(0);
  std::vector<Vector> shell;
  for (const auto& v : exact) {
    if (!shell.empty() && v.k > shell.front().k * (1.0 + tolerance)) {
      add_shell(w, shell);
      shell.clear();
    }
    shell.push_back(v);
    for (int a = 0; a < d; ++a) w.largest_exact_n = std::max(w.largest_exact_n, std::abs(v.n[a]));
  }
  add_shell(w, shell);
  w.exact_vectors = w.vectors();

  // Sparse shells: log-spaced targets above the exact ones, no vector taken twice.
  const double k_top = c.k_max * two_pi / sigma;
  std::vector<std::array<std::int32_t, 3>> taken;
  if (c.sparse_shells > 0 && k_top > k_exact * (1.0 + tolerance))
    for (std::int64_t j = 1; j <= c.sparse_shells; ++j) {
      const double target =
          k_exact * std::pow(k_top / k_exact, static_cast<double>(j) / static_cast<double>(c.sparse_shells));
      shell.clear();
      for (const auto& u : diagonal_directions(d)) {
        const double unit = length(u, edges);
        auto m = static_cast<std::int32_t>(std::max(1.0, std::round(target / unit)));
        while (m * unit <= k_exact * (1.0 + tolerance)) ++m;
        std::array<std::int32_t, 3> v{};
        for (int a = 0; a < d; ++a) v[a] = m * u[a];
        if (std::find(taken.begin(), taken.end(), v) != taken.end()) continue;
        taken.push_back(v);
        shell.push_back({v, length(v, edges)});
      }
      if (!shell.empty()) add_shell(w, shell);
    }
  return w;
}

}  // namespace haff::md
