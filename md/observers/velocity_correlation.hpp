#pragma once
// The real-space velocity correlation and the pair correlation on the same distance bins:
//   g(r)        = pairs at distance r / (ideal-gas pairs N (N - 1) / V at the same volume),
//   C_par(r)/T  = m <(c_i.rhat)(c_j.rhat)> / T,
//   C_perp(r)/T = m <c_i.c_j - (c_i.rhat)(c_j.rhat)> / ((d - 1) T),
// the averages over the ordered pairs i != j in the bin, c = v - V (centre-of-mass frame), rhat
// the direction of their separation, T the temperature of the sample. In a gas without velocity
// correlations both C are 0 (up to -1/(N - 1) from the fixed total momentum); fluctuating
// hydrodynamics predicts their long-range tails [T. P. C. van Noije, M. H. Ernst, E. Trizac and
// I. Pagonabarraga, Phys. Rev. E 59, 4326 (1999)].
//
// The pair pass is a grid pass: particles are counted on a mesh of M^d cells (nearest grid
// point) with their momenta, and the sums over pairs by cell offset R come from FFTs
// (md/observers/mesh_correlation.hpp), O(N + M^d log M) instead of O(N^2). A pair is binned at
// the distance |R| between its cells' corners, the minimum image on the mesh, which differs from
// its true distance by less than sqrt(d) h (h = L/M the mesh spacing). Bins are one spacing wide,
// [(j - 1/2) h, (j + 1/2) h) for j = 1 .. M/2 (out to L/2); pairs in one cell (R = 0) have no
// direction and are left out.
//
// Values per sample: [bins][3] = g, C_par / T, C_perp / T.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

#include "md/observers/centre_of_mass.hpp"
#include "md/observers/mesh_correlation.hpp"
#include "md/observers/one_time_recorder.hpp"

namespace haff::md {

inline constexpr std::size_t velocity_correlation_values = 3;

// The distance bins of a box of `edges` on an M-point mesh: bin j covers [(j-1/2) h, (j+1/2) h)
// with h the smallest spacing, out to half the shortest edge.
struct DistanceBins {
  double spacing = 0.0;
  std::size_t count = 0;
  [[nodiscard]] std::vector<double> centres() const {
    std::vector<double> c(count);
    for (std::size_t j = 0; j < count; ++j) c[j] = spacing * static_cast<double>(j + 1);
    return c;
  }
  [[nodiscard]] std::vector<double> edges() const {
    std::vector<double> e(count + 1);
    for (std::size_t j = 0; j <= count; ++j) e[j] = spacing * (static_cast<double>(j) + 0.5);
    return e;
  }
};

inline DistanceBins distance_bins(const std::vector<double>& edges, std::size_t mesh) {
  const double shortest = *std::min_element(edges.begin(), edges.end());
  DistanceBins b;
  b.spacing = shortest / static_cast<double>(mesh);
  b.count = static_cast<std::size_t>(std::floor(0.5 * shortest / b.spacing + 1e-9));
  return b;
}

template <int D>
class VelocityCorrelationRecorder final : public OneTimeRecorder<D> {
 public:
  VelocityCorrelationRecorder(Clock clock, std::vector<double> points, const std::vector<double>& edges,
                              std::size_t mesh)
      : OneTimeRecorder<D>(clock, std::move(points), distance_bins(edges, mesh).count * velocity_correlation_values),
        mesh_(mesh),
        bins_(distance_bins(edges, mesh)),
        grid_(D, mesh, 1 + D, pairs()) {}

 protected:
  void measure(const View<D>& view, double* out) override {
    const std::size_t M = mesh_, cells = grid_.points();
    for (std::size_t f = 0; f <= D; ++f) std::fill(grid_.field(f), grid_.field(f) + cells, 0.0);
    const Vec<D> V = mean_velocity(view);
    double c2 = 0.0;
    for (std::size_t i = 0; i < view.size(); ++i) {
      const Vec<D> x = view.position(i);
      std::size_t cell = 0;
      for (int a = 0; a < D; ++a) {
        const auto p = static_cast<std::size_t>(x[a] / view.box().edge[a] * static_cast<double>(M));
        cell = cell * M + std::min(p, M - 1);
      }
      const Vec<D> c = relative_velocity(view, i, V);
      grid_.field(0)[cell] += 1.0;
      for (int a = 0; a < D; ++a) grid_.field(1 + a)[cell] += c[a];
      c2 += norm2<D>(c);
    }
    grid_.run();
    const double n = static_cast<double>(view.size());
    const double thermal = c2 / (D * n);
    std::vector<double> offsets(bins_.count, 0.0), pairs(bins_.count, 0.0), par(bins_.count, 0.0),
        trace(bins_.count, 0.0);
    const double top = (static_cast<double>(bins_.count) + 0.5) * bins_.spacing;
    for (std::size_t q = 0; q < cells; ++q) {
      // The offset R of mesh index q, minimum image, and the index of -R.
      Vec<D> R;
      std::size_t rest = q, opposite = 0, place = 1;
      double r2 = 0.0;
      for (int a = D - 1; a >= 0; --a) {
        const std::size_t i = rest % M;
        rest /= M;
        opposite += ((M - i) % M) * place;
        place *= M;
        const double signed_i = 2 * i > M ? static_cast<double>(i) - static_cast<double>(M) : static_cast<double>(i);
        R[a] = signed_i * view.box().edge[a] / static_cast<double>(M);
        r2 += R[a] * R[a];
      }
      const double r = std::sqrt(r2);
      if (r == 0.0 || !(r < top)) continue;
      const auto j = static_cast<std::size_t>(std::floor(r / bins_.spacing + 0.5)) - 1;
      if (j >= bins_.count) continue;
      offsets[j] += 1.0;
      pairs[j] += grid_.correlation(0)[q];
      std::size_t p = 1;
      for (int a = 0; a < D; ++a)
        for (int b = a; b < D; ++b, ++p) {
          // G_ab(R) + G_ba(R) = G_ab(R) + G_ab(-R): only a <= b is transformed.
          const double G = grid_.correlation(p)[q];
          par[j] += R[a] * R[b] / r2 * (a == b ? G : G + grid_.correlation(p)[opposite]);
          if (a == b) trace[j] += G;
        }
    }
    const double ideal = n * (n - 1.0) / static_cast<double>(cells);  // pairs per offset
    for (std::size_t j = 0; j < bins_.count; ++j) {
      double* o = out + j * velocity_correlation_values;
      o[0] = offsets[j] > 0.0 ? pairs[j] / (offsets[j] * ideal) : not_sampled;
      o[1] = pairs[j] > 0.0 ? par[j] / (pairs[j] * thermal) : not_sampled;
      o[2] = pairs[j] > 0.0 ? (trace[j] - par[j]) / ((D - 1) * pairs[j] * thermal) : not_sampled;
    }
  }

 private:
  // Count with count, then every momentum component pair a <= b.
  static std::vector<std::pair<std::size_t, std::size_t>> pairs() {
    std::vector<std::pair<std::size_t, std::size_t>> p{{0, 0}};
    for (std::size_t a = 0; a < D; ++a)
      for (std::size_t b = a; b < D; ++b) p.emplace_back(1 + a, 1 + b);
    return p;
  }

  std::size_t mesh_;
  DistanceBins bins_;
  MeshCorrelation grid_;
};

}  // namespace haff::md
