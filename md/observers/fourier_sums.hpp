#pragma once
// Direct Fourier sums of the density and of the momentum density over a set of wave vectors:
//   rho_k = sum_j exp(i k.x_j),   j_k = sum_j c_j exp(i k.x_j),   c_j = v_j - V,
// with V the mean velocity (for k != 0 this only removes V rho_k: the current is that of the
// centre-of-mass frame, like every velocity observable). Cost O(N M) for M vectors.
//
// For the exact shells each particle's phases exp(i 2 pi p x_a / L_a), |p| <= largest_exact_n,
// are tabulated per axis by repeated multiplication (one sine and cosine per axis and particle),
// so a vector costs d - 1 complex products. A sparse shell's vector m u (u along an axis or a
// diagonal, components 0 or +-1) is the m-th power of the product of the unit phases, by binary
// powers: about 2 log2(m) products instead of a sine and cosine (36 ns each on the reference
// machine, five times the cost of a tabulated vector). The products are written out in real arithmetic: std::complex's
// operator* checks for infinities on every call.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <numeric>
#include <type_traits>
#include <vector>

#include "md/common/vec.hpp"
#include "md/common/view.hpp"
#include "md/observers/wave_shells.hpp"

namespace haff::md {

// Per vector: rho (re, im), then each current component (re, im); 2 + 2 d doubles per vector.
struct FourierSums {
  std::size_t vectors = 0;
  int d = 3;
  std::vector<double> values;
  [[nodiscard]] std::size_t stride() const { return 2 + 2 * static_cast<std::size_t>(d); }
  [[nodiscard]] const double* at(std::size_t m) const { return values.data() + m * stride(); }
};

// The sums over the first `vectors` wave vectors of `shells` (all of them by default).
template <int D>
[[nodiscard]] FourierSums fourier_sums(const View<D>& view, const WaveShells& shells,
                                       const std::type_identity_t<Vec<D>>& V,
                                       std::size_t vectors = static_cast<std::size_t>(-1)) {
  vectors = std::min(vectors, shells.vectors());
  FourierSums out;
  out.vectors = vectors;
  out.d = D;
  const std::size_t stride = out.stride();
  out.values.assign(vectors * stride, 0.0);
  const std::size_t exact = std::min(vectors, shells.exact_vectors);
  const int P = shells.largest_exact_n;
  const std::size_t width = 2 * static_cast<std::size_t>(P) + 1;
  // Table offsets of each exact vector's components.
  std::vector<std::size_t> offset(exact * D);
  for (std::size_t m = 0; m < exact; ++m)
    for (int a = 0; a < D; ++a) offset[m * D + a] = a * width + static_cast<std::size_t>(shells.n[m * D + a] + P);
  // Each sparse vector as m u with u primitive (its components divided by their gcd).
  struct Sparse {
    std::array<std::int32_t, D> direction{};
    std::int32_t power = 1;
  };
  std::vector<Sparse> sparse(vectors - exact);
  for (std::size_t m = exact; m < vectors; ++m) {
    std::int32_t g = 0;
    for (int a = 0; a < D; ++a) g = std::gcd(g, shells.n[m * D + a]);
    Sparse& sp = sparse[m - exact];
    sp.power = g;
    for (int a = 0; a < D; ++a) sp.direction[a] = shells.n[m * D + a] / g;
  }
  std::vector<double> wave(D);
  for (int a = 0; a < D; ++a) wave[a] = 2.0 * std::numbers::pi / view.box().edge[a];
  std::vector<double> re(D * width), im(D * width);
  double* acc = out.values.data();
  for (std::size_t i = 0; i < view.size(); ++i) {
    const Vec<D> x = view.position(i);
    Vec<D> c;
    for (int a = 0; a < D; ++a) c[a] = view.velocity(i)[a] - V[a];
    for (int a = 0; a < D; ++a) {
      double* r = re.data() + a * width + P;
      double* s = im.data() + a * width + P;
      const double br = std::cos(wave[a] * x[a]), bi = std::sin(wave[a] * x[a]);
      r[0] = 1.0;
      s[0] = 0.0;
      for (int p = 1; p <= P; ++p) {
        r[p] = r[p - 1] * br - s[p - 1] * bi;
        s[p] = r[p - 1] * bi + s[p - 1] * br;
        r[-p] = r[p];
        s[-p] = -s[p];
      }
    }
    auto accumulate = [&](std::size_t m, double pr, double pi) {
      double* q = acc + m * stride;
      q[0] += pr;
      q[1] += pi;
      for (int a = 0; a < D; ++a) {
        q[2 + 2 * a] += c[a] * pr;
        q[3 + 2 * a] += c[a] * pi;
      }
    };
    for (std::size_t m = 0; m < exact; ++m) {
      const std::size_t* o = offset.data() + m * D;
      double pr = re[o[0]], pi = im[o[0]];
      for (int a = 1; a < D; ++a) {
        const double qr = re[o[a]], qi = im[o[a]];
        const double nr = pr * qr - pi * qi;
        pi = pr * qi + pi * qr;
        pr = nr;
      }
      accumulate(m, pr, pi);
    }
    // Sparse vectors: (prod_a e_a^{u_a})^m for the primitive direction u (components 0, +-1),
    // from the tabulated unit phases e_a, by binary powers.
    for (std::size_t m = exact; m < vectors; ++m) {
      const Sparse& sp = sparse[m - exact];
      double br = 1.0, bi = 0.0;
      for (int a = 0; a < D; ++a) {
        const std::int32_t u = sp.direction[a];
        if (u == 0) continue;
        const double qr = re[a * width + P + u], qi = im[a * width + P + u];
        const double nr = br * qr - bi * qi;
        bi = br * qi + bi * qr;
        br = nr;
      }
      double pr = 1.0, pi = 0.0;
      for (std::int32_t e = sp.power; e > 0; e >>= 1) {
        if (e & 1) {
          const double nr = pr * br - pi * bi;
          pi = pr * bi + pi * br;
          pr = nr;
        }
        const double nr = br * br - bi * bi;
        bi = 2.0 * br * bi;
        br = nr;
      }
      accumulate(m, pr, pi);
    }
  }
  return out;
}

// The longitudinal and transverse parts of a current j (re, im per component) along the unit
// vector khat: |khat.j|^2 and |j|^2 - |khat.j|^2.
template <int D>
void split_current(const double* j, const Vec<D>& khat, double& longitudinal, double& transverse) {
  double lr = 0.0, li = 0.0, all = 0.0;
  for (int a = 0; a < D; ++a) {
    lr += khat[a] * j[2 * a];
    li += khat[a] * j[2 * a + 1];
    all += j[2 * a] * j[2 * a] + j[2 * a + 1] * j[2 * a + 1];
  }
  longitudinal = lr * lr + li * li;
  transverse = all - longitudinal;
}

// The unit vector along wave vector m of `shells` in a box of edges `edge`.
template <int D>
[[nodiscard]] Vec<D> wave_direction(const WaveShells& shells, std::size_t m, const Vec<D>& edge) {
  Vec<D> k;
  double s = 0.0;
  for (int a = 0; a < D; ++a) {
    k[a] = static_cast<double>(shells.n[m * D + a]) / edge[a];
    s += k[a] * k[a];
  }
  for (int a = 0; a < D; ++a) k[a] /= std::sqrt(s);
  return k;
}

}  // namespace haff::md
