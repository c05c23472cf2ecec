#include "md/init/placement.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "md/common/random.hpp"
#include "theory/closed_form/statics.hpp"

namespace haff::md {

template <int D>
double packing_fraction(const Box<D>& box, std::size_t n, double sigma) {
  return packing_fraction_in_box(D, static_cast<double>(n), sigma, box.edge);
}

double random_placement_limit(int d) {
  return d == 3 ? 0.30 : 0.45;
}
double packing_fraction_in_box(int d, double particles, double sigma, std::span<const double> edges) {
  const double unit = theory::closed_form::unit_particle_volume(d);
  double volume = 1.0;
  for (double e : edges) volume *= e;
  return particles * unit * std::pow(sigma, d) / volume;
}
bool beyond_random_placement_limit(int d, double packing_fraction) {
  return !(packing_fraction <= random_placement_limit(d));
}

template <int D>
std::vector<Vec<D>> random_placement(const Box<D>& box, std::size_t n, double sigma, std::uint64_t seed,
                                     std::uint64_t realisation) {
  const double phi = packing_fraction(box, n, sigma);
  if (beyond_random_placement_limit(D, phi))
    throw std::invalid_argument(
        fmt::format("initial.placement = \"random\" cannot reach packing fraction {} (at most {} in d = {}); use "
                    "initial.placement = \"lattice\"",
                    phi, random_placement_limit(D), D));
  // Grid of cells with edge >= sigma: an overlap can only involve the 3^D cells around a point.
  // The edge is also at least the mean spacing (V/n)^(1/D), so the grid never has more cells than
  // particles (tiny spheres in a big box would otherwise ask for a grid that cannot be allocated).
  double volume = 1.0;
  for (int k = 0; k < D; ++k) volume *= box.edge[k];
  const double edge = std::max(sigma, std::pow(volume / static_cast<double>(std::max<std::size_t>(n, 1)), 1.0 / D));
  std::array<std::int64_t, D> count;
  std::array<double, D> inv;
  std::int64_t total = 1;
  for (int k = 0; k < D; ++k) {
    count[k] = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::floor(box.edge[k] / edge)));
    inv[k] = static_cast<double>(count[k]) / box.edge[k];
    total *= count[k];
  }
  std::vector<std::int32_t> head(static_cast<std::size_t>(total), -1), next(n, -1);
  std::vector<Vec<D>> x(n);
  SequentialRng rng(seed, realisation, StreamPurpose::placement);
  const double s2 = sigma * sigma;
  const std::uint64_t max_attempts = 1000 * static_cast<std::uint64_t>(n) + 1000000;
  std::uint64_t attempts = 0;
  for (std::size_t i = 0; i < n;) {
    if (++attempts > max_attempts)
      throw std::invalid_argument(fmt::format(
          "random placement stalled after {} attempts with {} of {} particles placed (packing fraction {:.4f}); use "
          "initial.placement = \"lattice\"",
          attempts - 1, i, n, phi));
    Vec<D> p;
    std::array<std::int64_t, D> c;
    for (int k = 0; k < D; ++k) {
      p[k] = rng.uniform() * box.edge[k];
      c[k] = std::min<std::int64_t>(count[k] - 1, static_cast<std::int64_t>(p[k] * inv[k]));
    }
    bool overlap = false;
    const int cells = D == 3 ? 27 : 9;
    for (int m = 0; m < cells && !overlap; ++m) {
      std::int64_t lin = 0, stride = 1;
      int rest = m;
      for (int k = 0; k < D; ++k) {
        const std::int64_t b = ((c[k] + rest % 3 - 1) % count[k] + count[k]) % count[k];
        rest /= 3;
        lin += b * stride;
        stride *= count[k];
      }
      for (std::int32_t j = head[static_cast<std::size_t>(lin)]; j >= 0; j = next[j]) {
        double d2 = 0.0;
        for (int k = 0; k < D; ++k) {
          const double d = box.minimum_image(x[j][k] - p[k], k);
          d2 += d * d;
        }
        if (d2 < s2) {
          overlap = true;
          break;
        }
      }
    }
    if (overlap) continue;
    std::int64_t lin = 0, stride = 1;
    for (int k = 0; k < D; ++k) {
      lin += c[k] * stride;
      stride *= count[k];
    }
    x[i] = p;
    next[i] = head[static_cast<std::size_t>(lin)];
    head[static_cast<std::size_t>(lin)] = static_cast<std::int32_t>(i);
    ++i;
  }
  return x;
}

namespace {

// The lattice of lattice_placement: cells per axis (basis sites each) and cell edges.
template <int D>
struct Lattice {
  std::array<std::size_t, D> m{};
  std::array<double, D> a{};
  static constexpr std::size_t basis = D == 3 ? 4 : 1;

  Lattice(std::span<const double> edge, std::size_t n) {
    double volume = 1.0;
    for (int k = 0; k < D; ++k) volume *= edge[static_cast<std::size_t>(k)];
    // Lattice constant for exactly n sites in a cube of the same volume, then cells per axis.
    const double a0 =
        std::pow(static_cast<double>(basis) * volume / static_cast<double>(std::max<std::size_t>(n, 1)), 1.0 / D);
    for (int k = 0; k < D; ++k)
      m[k] = std::max<std::size_t>(1, static_cast<std::size_t>(std::floor(edge[static_cast<std::size_t>(k)] / a0)));
    while (sites() < n) {
      int widest = 0;
      for (int k = 1; k < D; ++k)
        if (edge[static_cast<std::size_t>(k)] / static_cast<double>(m[k]) >
            edge[static_cast<std::size_t>(widest)] / static_cast<double>(m[widest]))
          widest = k;
      ++m[widest];
    }
    for (int k = 0; k < D; ++k) a[k] = edge[static_cast<std::size_t>(k)] / static_cast<double>(m[k]);
  }
  [[nodiscard]] std::size_t sites() const {
    std::size_t s = basis;
    for (int k = 0; k < D; ++k) s *= m[k];
    return s;
  }
  [[nodiscard]] double nearest() const {
    double d = *std::min_element(a.begin(), a.end());
    if constexpr (D == 3)
      for (int k = 0; k < 3; ++k) d = std::min(d, 0.5 * std::hypot(a[k], a[(k + 1) % 3]));
    return d;
  }
};

}  // namespace

double lattice_nearest_distance(int d, std::size_t particles, std::span<const double> edges) {
  if (d == 2) return Lattice<2>(edges, particles).nearest();
  if (d == 3) return Lattice<3>(edges, particles).nearest();
  throw std::invalid_argument(fmt::format("lattice placement: d must be 2 or 3, got {}", d));
}

bool lattice_fits(double nearest, double sigma) {
  return nearest >= sigma * (1.0 + 1e-12);
}

template <int D>
std::vector<Vec<D>> lattice_placement(const Box<D>& box, std::size_t n, double sigma, std::uint64_t seed,
                                      std::uint64_t realisation) {
  const Lattice<D> lattice(box.edge, n);
  const auto& m = lattice.m;
  const auto& a = lattice.a;
  const double nearest = lattice.nearest();
  auto sites = [&] { return lattice.sites(); };
  if (!lattice_fits(nearest, sigma))
    throw std::invalid_argument(
        fmt::format("lattice placement: {} particles do not fit in the box (nearest sites {} apart, sigma = {})", n,
                    nearest, sigma));
  std::vector<Vec<D>> all;
  all.reserve(sites());
  static constexpr double fcc[4][3] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  if constexpr (D == 3) {
    for (std::size_t iz = 0; iz < m[2]; ++iz)
      for (std::size_t iy = 0; iy < m[1]; ++iy)
        for (std::size_t ix = 0; ix < m[0]; ++ix)
          for (const auto& b : fcc)
            all.push_back(Vec<3>{(static_cast<double>(ix) + 0.25 + b[0]) * a[0],
                                 (static_cast<double>(iy) + 0.25 + b[1]) * a[1],
                                 (static_cast<double>(iz) + 0.25 + b[2]) * a[2]});
  } else {
    for (std::size_t iy = 0; iy < m[1]; ++iy)
      for (std::size_t ix = 0; ix < m[0]; ++ix)
        all.push_back(Vec<2>{(static_cast<double>(ix) + 0.5) * a[0], (static_cast<double>(iy) + 0.5) * a[1]});
  }
  // A uniformly random subset of n sites (partial Fisher-Yates), in site order.
  if (all.size() > n) {
    SequentialRng rng(seed, realisation, StreamPurpose::lattice);
    std::vector<std::size_t> idx(all.size());
    for (std::size_t k = 0; k < idx.size(); ++k) idx[k] = k;
    for (std::size_t k = 0; k < n; ++k) std::swap(idx[k], idx[k + rng.below(idx.size() - k)]);
    idx.resize(n);
    std::sort(idx.begin(), idx.end());
    std::vector<Vec<D>> chosen(n);
    for (std::size_t k = 0; k < n; ++k) chosen[k] = all[idx[k]];
    return chosen;
  }
  return all;
}

template double packing_fraction<2>(const Box<2>&, std::size_t, double);
template double packing_fraction<3>(const Box<3>&, std::size_t, double);
template std::vector<Vec<2>> random_placement<2>(const Box<2>&, std::size_t, double, std::uint64_t, std::uint64_t);
template std::vector<Vec<3>> random_placement<3>(const Box<3>&, std::size_t, double, std::uint64_t, std::uint64_t);
template std::vector<Vec<2>> lattice_placement<2>(const Box<2>&, std::size_t, double, std::uint64_t, std::uint64_t);
template std::vector<Vec<3>> lattice_placement<3>(const Box<3>&, std::size_t, double, std::uint64_t, std::uint64_t);

}  // namespace haff::md
