#pragma once
// Correlations of fields on a periodic mesh by FFT (FFTW): for fields f_a on M^d points and
// the requested pairs (a, b),
//   G_ab(R) = sum_c f_a(c + R) f_b(c),
// every mesh offset R at once in O(M^d log M) instead of O(M^2d). With f the particle counts and
// momenta of the mesh cells (nearest-grid-point assignment), G is the sum over all particle
// pairs binned by the offset of their cells: the grid pair pass of velocity_correlation.
//
// Each instance owns its plans and arrays; FFTW's planner is not thread-safe, so plans are made
// and destroyed under one lock, while executing them on an instance's own arrays is safe from
// any thread (realisations run in parallel).

#include <cstddef>
#include <utility>
#include <vector>

namespace haff::md {

class MeshCorrelation {
 public:
  MeshCorrelation(int d, std::size_t points_per_edge, std::size_t fields,
                  std::vector<std::pair<std::size_t, std::size_t>> pairs);
  ~MeshCorrelation();
  MeshCorrelation(const MeshCorrelation&) = delete;
  MeshCorrelation& operator=(const MeshCorrelation&) = delete;

  [[nodiscard]] std::size_t points() const { return points_; }
  // Field a, M^d values in row-major order (last axis fastest); set before run().
  [[nodiscard]] double* field(std::size_t a) { return fields_[a]; }
  // Computes every requested G_ab.
  void run();
  // G of pair p (in the order given), M^d values in the fields' order.
  [[nodiscard]] const double* correlation(std::size_t p) const { return results_[p]; }

 private:
  std::size_t m_, points_, spectral_;
  std::vector<std::pair<std::size_t, std::size_t>> pairs_;
  std::vector<double*> fields_, results_;
  std::vector<void*> transforms_;  // fftw_complex arrays, one per field
  void* product_ = nullptr;        // fftw_complex scratch of one pair
  void* forward_ = nullptr;        // fftw_plan
  void* inverse_ = nullptr;
};

}  // namespace haff::md
