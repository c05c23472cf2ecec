#pragma once
// Collision kernels of the homogeneous DSMC: the rate at which a pair (i, j) with relative
// velocity g = v_i - v_j collides, and the law of the impact direction n (unit vector with
// g.n >= 0, pointing from i to j at contact). A collision changes
//     v_i' = v_i - (1 + r)/2 (g.n) n,   v_j' = v_j + (1 + r)/2 (g.n) n
// (constant normal restitution r; the EDMD rule of md/rules/constant_restitution.hpp).
//
// Pair rates, with N simulated particles standing for a gas of number density n:
//  - hard spheres (disks): w_ij = chi n sigma_T |g_ij| / (N - 1), n distributed on the hemisphere
//    g.n > 0 with density proportional to g.n. sigma_T = pi^((d-1)/2)/Gamma((d+1)/2) sigma^(d-1)
//    (pi sigma^2, 2 sigma) is the total cross-section. A particle then collides at the Enskog rate
//    chi n sigma_T <|g|> = 2 pi^((d-1)/2)/Gamma(d/2) chi n sigma^(d-1) sqrt(T/m) (Maxwellian);
//    chi is the Enskog pair correlation at contact, a constant factor here [Enskog 1922; Chapman &
//    Cowling, The Mathematical Theory of Non-uniform Gases, 3rd ed. 1970, ch. 16].
//  - inelastic Maxwell model: w_ij = omega / (N - 1), independent of g, n uniform on the sphere
//    [Ben-Naim & Krapivsky, Phys. Rev. E 66, 011309 (2002)]. omega is the collision frequency per
//    particle, constant in time.
// The 1/(N - 1) makes a particle's collision frequency, summed over its N - 1 partners, equal to
// the Boltzmann-Enskog value for any N (Bird's normalisation n/N differs by (N - 1)/N).
//
// Each kernel returns the change of v_i as (1 + r)/2 (g.n) n through `scatter`, plus |g.n| for
// the collisional virial and n itself when a collision observer asks for it.

#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>
#include <string>
#include <string_view>

#include "md/common/enumerations.hpp"
#include "md/common/vec.hpp"
#include "md/dsmc/random_stream.hpp"

namespace haff::md::dsmc {

using KernelKind = md::DsmcKernel;

// Total cross-section pi^((d-1)/2)/Gamma((d+1)/2) sigma^(d-1): pi sigma^2 (3D), 2 sigma (2D).
template <int D>
[[nodiscard]] constexpr double total_cross_section(double sigma) {
  return D == 3 ? std::numbers::pi * sigma * sigma : 2.0 * sigma;
}

// The outcome of sampling an impact direction for relative velocity g.
template <int D>
struct Impact {
  Vec<D> gn_n;     // (g.n) n
  double gn_abs2;  // (g.n)^2
};

// Uniform unit vector on the sphere (3D): Marsaglia's method without trigonometry
// [G. Marsaglia, Ann. Math. Stat. 43, 645 (1972)]; on the circle (2D): von Neumann's
// rejection from the unit disk, (a^2 - b^2, 2ab)/(a^2 + b^2) [J. von Neumann, NBS Appl. Math.
// Series 12, 36 (1951)].
template <int D>
inline Vec<D> uniform_unit_vector(RandomStream& rng) {
  for (;;) {
    const std::uint32_t* w = rng.take<2>();
    const double a = RandomStream::to_uniform_symmetric(w[0]);
    const double b = RandomStream::to_uniform_symmetric(w[1]);
    const double s = a * a + b * b;
    if (s >= 1.0 || s == 0.0) continue;
    if constexpr (D == 3) {
      const double f = 2.0 * std::sqrt(1.0 - s);
      return Vec<3>{a * f, b * f, 1.0 - 2.0 * s};
    } else {
      return Vec<2>{(a * a - b * b) / s, 2.0 * a * b / s};
    }
  }
}

template <int D>
struct HardSphereKernel {
  static constexpr KernelKind kind = KernelKind::hard_sphere;
  static constexpr const char* name = "hard-sphere";
  // The pair rate depends on g: candidates are accepted with probability |g| / g_max.
  static constexpr bool rate_depends_on_g = true;

  // n on the hemisphere g.n > 0 with density proportional to g.n.
  //  3D: the elastic post-collision relative velocity g - 2(g.n)n is then uniform on the sphere of
  //      radius |g| (isotropic hard-sphere scattering; Chapman & Cowling 1970, sec. 3.43), so
  //      (g.n) n = (g - |g| e)/2 with e a uniform unit vector.
  //  2D: with n = cos(theta) g^ + sin(theta) g^_perp the density of theta on (-pi/2, pi/2) is
  //      cos(theta)/2, i.e. s = sin(theta) is uniform on [-1, 1]; (g.n) n = c (c g + s g_perp),
  //      c = sqrt(1 - s^2), g_perp = (-g_y, g_x).
  static Impact<D> sample(const Vec<D>& g, double g2, RandomStream& rng) {
    Impact<D> out;
    if constexpr (D == 3) {
      const Vec<3> e = uniform_unit_vector<3>(rng);
      const double gabs = std::sqrt(g2);
      for (int k = 0; k < 3; ++k) out.gn_n[k] = 0.5 * (g[k] - gabs * e[k]);
      out.gn_abs2 = norm2<3>(out.gn_n);
    } else {
      const double s = rng.uniform_symmetric();
      const double c2 = 1.0 - s * s;
      const double cs = std::sqrt(c2) * s;
      out.gn_n[0] = c2 * g[0] - cs * g[1];
      out.gn_n[1] = c2 * g[1] + cs * g[0];
      out.gn_abs2 = c2 * g2;
    }
    return out;
  }
};

template <int D>
struct MaxwellKernel {
  static constexpr KernelKind kind = KernelKind::maxwell;
  static constexpr const char* name = "maxwell";
  static constexpr bool rate_depends_on_g = false;

  // n uniform on the sphere; (g.n) n does not depend on the sign of n.
  static Impact<D> sample(const Vec<D>& g, double, RandomStream& rng) {
    Impact<D> out;
    const Vec<D> n = uniform_unit_vector<D>(rng);
    const double gn = dot<D>(g, n);
    for (int k = 0; k < D; ++k) out.gn_n[k] = gn * n[k];
    out.gn_abs2 = gn * gn;
    return out;
  }
};

}  // namespace haff::md::dsmc
