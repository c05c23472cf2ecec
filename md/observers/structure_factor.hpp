#pragma once
// Density and velocity structure factors averaged over shells of |k| (md/observers/wave_shells.hpp):
//   S(k)      = <|rho_k|^2> / N,
//   S_par(k)  = <|khat.j_k|^2> / N,
//   S_perp(k) = <|j_k - (khat.j_k) khat|^2> / ((d - 1) N),
// rho_k and j_k the direct Fourier sums of md/observers/fourier_sums.hpp (centre-of-mass frame),
// the average <.> over the vectors of a shell. Also m S_par / T and m S_perp / T with T the
// temperature of the same sample: both are 1 at every k in a gas without velocity correlations,
// the reference of fluctuating hydrodynamics [T. P. C. van Noije, M. H. Ernst, E. Trizac and
// I. Pagonabarraga, Phys. Rev. E 59, 4326 (1999)].
//
// Values per sample: [shells][5] = S, S_par, S_perp, m S_par / T, m S_perp / T.

#include <cstddef>
#include <utility>
#include <vector>

#include "md/observers/centre_of_mass.hpp"
#include "md/observers/fourier_sums.hpp"
#include "md/observers/one_time_recorder.hpp"
#include "md/observers/wave_shells.hpp"

namespace haff::md {

inline constexpr std::size_t structure_values = 5;

// One sample of the structure factors, [shells][5] as above, to out.
template <int D>
void structure_factors(const View<D>& view, const WaveShells& shells, double* out) {
  const Vec<D> V = mean_velocity(view);
  const FourierSums sums = fourier_sums(view, shells, V);
  double c2 = 0.0;
  for (std::size_t i = 0; i < view.size(); ++i) c2 += norm2<D>(relative_velocity(view, i, V));
  const double n = static_cast<double>(view.size());
  const double thermal = c2 / (D * n);  // T / m
  for (std::size_t s = 0; s < shells.shells(); ++s) {
    double rho = 0.0, par = 0.0, perp = 0.0;
    for (std::size_t m = shells.first[s]; m < shells.first[s + 1]; ++m) {
      const double* q = sums.at(m);
      rho += q[0] * q[0] + q[1] * q[1];
      double l = 0.0, t = 0.0;
      split_current<D>(q + 2, wave_direction<D>(shells, m, view.box().edge), l, t);
      par += l;
      perp += t;
    }
    const double norm = n * shells.count[s];
    double* o = out + s * structure_values;
    o[0] = rho / norm;
    o[1] = par / norm;
    o[2] = perp / (norm * (D - 1));
    o[3] = o[1] / thermal;
    o[4] = o[2] / thermal;
  }
}

template <int D>
class StructureFactorRecorder final : public OneTimeRecorder<D> {
 public:
  StructureFactorRecorder(Clock clock, std::vector<double> points, WaveShells shells)
      : OneTimeRecorder<D>(clock, std::move(points), shells.shells() * structure_values), shells_(std::move(shells)) {}

 protected:
  void measure(const View<D>& view, double* out) override { structure_factors(view, shells_, out); }

 private:
  WaveShells shells_;
};

}  // namespace haff::md
