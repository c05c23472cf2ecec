#pragma once
// The exact viscoelastic restitution r(gamma) (viscoelastic_restitution.hpp) tabulated once and
// interpolated, for the engine's per-collision use. Header-only and standard library only.
//
// The nodes are uniform in w = u/(1 + u), u = sqrt(gamma): the expansion of r is in powers of
// sqrt(gamma) (1 - C1 u^2 + C2 u^4 + (4/15) u^5 + ...), so r is smooth in u at the origin, and the
// map compresses the strongly damped tail. Four-point Lagrange interpolation between nodes; beyond
// gamma_max = 1000 (r ~ 1.3e-5) the overdamped asymptote r ~ gamma^(-5/3) continues the table.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <vector>

#include "theory/closed_form/viscoelastic_restitution.hpp"

namespace haff::theory::closed_form {

class ViscoelasticRestitutionTable {
 public:
  static constexpr double gamma_max = 1000.0;

  // Integrates the contact ODE at every node (about 0.1 ms each).
  explicit ViscoelasticRestitutionTable(std::size_t nodes = 2049, double tolerance = 1e-13) {
    if (nodes < 4) throw std::invalid_argument("ViscoelasticRestitutionTable: at least 4 nodes");
    const double u_max = std::sqrt(gamma_max);
    w_max_ = u_max / (1.0 + u_max);
    step_ = w_max_ / static_cast<double>(nodes - 1);
    r_.resize(nodes);
    for (std::size_t k = 0; k < nodes; ++k) {
      const double w = k + 1 == nodes ? w_max_ : static_cast<double>(k) * step_;
      const double u = w / (1.0 - w);
      r_[k] = viscoelastic_restitution_exact(u * u, tolerance);
    }
  }

  // r at u = sqrt(gamma) >= 0.
  [[nodiscard]] double at_sqrt_gamma(double u) const {
    const double w = u / (1.0 + u);
    if (w >= w_max_) {
      const double gamma = u * u;
      return r_.back() * std::pow(gamma_max / gamma, 5.0 / 3.0);
    }
    const double x = w / step_;
    const auto last = static_cast<std::ptrdiff_t>(r_.size()) - 4;
    const std::ptrdiff_t k = std::clamp<std::ptrdiff_t>(static_cast<std::ptrdiff_t>(x) - 1, 0, last);
    const double t = x - static_cast<double>(k);  // position relative to node k, in [0, 3]
    const double* f = r_.data() + k;
    // Lagrange basis on the nodes 0, 1, 2, 3.
    const double l0 = -(t - 1.0) * (t - 2.0) * (t - 3.0) / 6.0;
    const double l1 = t * (t - 2.0) * (t - 3.0) / 2.0;
    const double l2 = -t * (t - 1.0) * (t - 3.0) / 2.0;
    const double l3 = t * (t - 1.0) * (t - 2.0) / 6.0;
    return l0 * f[0] + l1 * f[1] + l2 * f[2] + l3 * f[3];
  }

  // r at gamma >= 0.
  [[nodiscard]] double operator()(double gamma) const { return at_sqrt_gamma(std::sqrt(gamma)); }

  [[nodiscard]] std::size_t nodes() const { return r_.size(); }

 private:
  double w_max_ = 0.0;
  double step_ = 0.0;
  std::vector<double> r_;
};

// The table with the default nodes, built on first use (thread-safe) and shared by every rule.
inline const ViscoelasticRestitutionTable& viscoelastic_restitution_table() {
  static const ViscoelasticRestitutionTable table;
  return table;
}

}  // namespace haff::theory::closed_form
