#include "md/observers/mesh_correlation.hpp"

#include <fftw3.h>

#include <mutex>
#include <stdexcept>

namespace haff::md {

namespace {
std::mutex& planner_lock() {
  static std::mutex m;
  return m;
}
}  // namespace

MeshCorrelation::MeshCorrelation(int d, std::size_t points_per_edge, std::size_t fields,
                                 std::vector<std::pair<std::size_t, std::size_t>> pairs)
    : m_(points_per_edge), pairs_(std::move(pairs)) {
  if (d != 2 && d != 3) throw std::invalid_argument("mesh correlation: d must be 2 or 3");
  if (m_ < 2) throw std::invalid_argument("mesh correlation: needs at least 2 points per edge");
  points_ = d == 2 ? m_ * m_ : m_ * m_ * m_;
  spectral_ = points_ / m_ * (m_ / 2 + 1);
  for (const auto& [a, b] : pairs_)
    if (a >= fields || b >= fields) throw std::invalid_argument("mesh correlation: a pair names a missing field");
  const std::lock_guard<std::mutex> lock(planner_lock());
  for (std::size_t a = 0; a < fields; ++a) {
    fields_.push_back(fftw_alloc_real(points_));
    transforms_.push_back(fftw_alloc_complex(spectral_));
  }
  for (std::size_t p = 0; p < pairs_.size(); ++p) results_.push_back(fftw_alloc_real(points_));
  product_ = fftw_alloc_complex(spectral_);
  const int n[3] = {static_cast<int>(m_), static_cast<int>(m_), static_cast<int>(m_)};
  // FFTW_ESTIMATE leaves the arrays untouched and plans without timing runs (deterministic).
  forward_ = fftw_plan_dft_r2c(d, n, fields_[0], static_cast<fftw_complex*>(transforms_[0]), FFTW_ESTIMATE);
  inverse_ = fftw_plan_dft_c2r(d, n, static_cast<fftw_complex*>(product_), results_.empty() ? fields_[0] : results_[0],
                               FFTW_ESTIMATE);
  if (forward_ == nullptr || inverse_ == nullptr) throw std::runtime_error("mesh correlation: FFTW planning failed");
}

MeshCorrelation::~MeshCorrelation() {
  const std::lock_guard<std::mutex> lock(planner_lock());
  fftw_destroy_plan(static_cast<fftw_plan>(forward_));
  fftw_destroy_plan(static_cast<fftw_plan>(inverse_));
  for (double* f : fields_) fftw_free(f);
  for (double* r : results_) fftw_free(r);
  for (void* t : transforms_) fftw_free(t);
  fftw_free(product_);
}

void MeshCorrelation::run() {
  // Every array comes from fftw_alloc_*, so all share the planned alignment.
  for (std::size_t a = 0; a < fields_.size(); ++a)
    fftw_execute_dft_r2c(static_cast<fftw_plan>(forward_), fields_[a], static_cast<fftw_complex*>(transforms_[a]));
  auto* x = static_cast<fftw_complex*>(product_);
  const double scale = 1.0 / static_cast<double>(points_);  // FFTW's inverse is unnormalised
  for (std::size_t p = 0; p < pairs_.size(); ++p) {
    const auto* fa = static_cast<const fftw_complex*>(transforms_[pairs_[p].first]);
    const auto* fb = static_cast<const fftw_complex*>(transforms_[pairs_[p].second]);
    // F_a conj(F_b) transforms back to sum_c f_a(c + R) f_b(c).
    for (std::size_t q = 0; q < spectral_; ++q) {
      x[q][0] = (fa[q][0] * fb[q][0] + fa[q][1] * fb[q][1]) * scale;
      x[q][1] = (fa[q][1] * fb[q][0] - fa[q][0] * fb[q][1]) * scale;
    }
    // c2r overwrites its input; the product is rebuilt for every pair anyway.
    fftw_execute_dft_c2r(static_cast<fftw_plan>(inverse_), x, results_[p]);
  }
}

}  // namespace haff::md
