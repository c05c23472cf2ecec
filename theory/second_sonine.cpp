#include "theory/second_sonine.hpp"

#include <cmath>
#include <stdexcept>

#include "theory/preconditions.hpp"

namespace haff::theory {

SecondSonineMoments second_sonine_moments(int d, double r) {
  require_dimension(d);
  require_restitution(r);
  const double D = d, e = 1.0 - r * r, r2 = r * r, r3 = r2 * r, r4 = r3 * r, r5 = r4 * r;
  SecondSonineMoments m{};
  // theory/derivations/second_sonine.py (general d).
  m.mu2[0] = e;
  m.mu2[1] = 3.0 * e / 16.0;
  m.mu2[2] = e / 64.0;
  m.mu4[0] = e * (2.0 * D + 2.0 * r2 + 3.0) / 2.0;
  m.mu4[1] = -(1.0 + r) * (30.0 * D * r - 62.0 * D + 30.0 * r3 - 30.0 * r2 + 117.0 * r - 85.0) / 32.0;
  m.mu4[2] = (1.0 + r) * (10.0 * D * r - 42.0 * D + 10.0 * r3 - 10.0 * r2 + 87.0 * r - 55.0) / 128.0;
  m.mu6[0] = 3.0 * e * (4.0 * D * D + 8.0 * D * r2 + 20.0 * D + 8.0 * r4 + 20.0 * r2 + 19.0) / 16.0;
  m.mu6[1] = -3.0 * (1.0 + r) *
             (172.0 * D * D * r - 300.0 * D * D + 280.0 * D * r3 - 536.0 * D * r2 + 1244.0 * D * r - 1436.0 * D +
              280.0 * r5 - 280.0 * r4 + 1500.0 * r3 - 1244.0 * r2 + 1609.0 * r - 1289.0) /
             256.0;
  m.mu6[2] = 3.0 * (1.0 + r) *
             (236.0 * D * D * r - 620.0 * D * D + 280.0 * D * r3 - 1048.0 * D * r2 + 2332.0 * D * r - 2908.0 * D +
              280.0 * r5 - 280.0 * r4 + 3100.0 * r3 - 2332.0 * r2 + 3497.0 * r - 2537.0) /
             1024.0;
  return m;
}

SecondSonineCoefficients second_sonine(int d, double r, SonineState state) {
  const SecondSonineMoments m = second_sonine_moments(d, r);
  const double k4 = d + 2.0, k6 = 0.75 * (d + 2.0) * (d + 4.0);
  const double* A = m.mu2;
  const double* B = m.mu4;
  const double* C = m.mu6;
  // Linear system M (a2, a3) = rhs from the two balances with all products of a2, a3 dropped.
  double M[2][2], rhs[2];
  rhs[0] = -(B[0] - k4 * A[0]);
  rhs[1] = -(C[0] - k6 * A[0]);
  if (state == SonineState::homogeneous_cooling) {
    M[0][0] = B[1] - k4 * (A[1] + A[0]);
    M[0][1] = B[2] - k4 * A[2];
    M[1][0] = C[1] - k6 * (A[1] + 3.0 * A[0]);
    M[1][1] = C[2] - k6 * (A[2] - A[0]);
  } else {
    M[0][0] = B[1] - k4 * A[1];
    M[0][1] = B[2] - k4 * A[2];
    M[1][0] = C[1] - k6 * (A[1] + A[0]);
    M[1][1] = C[2] - k6 * A[2];
  }
  const double det = M[0][0] * M[1][1] - M[0][1] * M[1][0];
  if (!(std::abs(det) > 0.0)) throw std::invalid_argument("second Sonine balance is singular");
  return {(rhs[0] * M[1][1] - M[0][1] * rhs[1]) / det, (M[0][0] * rhs[1] - M[1][0] * rhs[0]) / det};
}

}  // namespace haff::theory
