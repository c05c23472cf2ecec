#pragma once
// Histograms of the velocity distribution in the centre-of-mass frame at requested points:
// "component" pools the d components of every c_i = v_i - V (N d values), "speed" bins |c_i|
// (N values). With `scaled`, velocities are divided by the thermal speed sqrt(T/m) of that moment,
// so histograms taken as the gas cools compare directly with the Maxwellian
// exp(-c^2/2)/sqrt(2 pi) per component.
//
// Each histogram has `bins` equal bins [e_k, e_k+1) over [-range, range) (components) or
// [0, range) (speeds) and stores a probability density: the fraction of all values in the bin
// divided by its width. Values outside the range are counted in the total, in no bin, so the
// density integrates to the fraction inside the range.

#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <vector>

#include "md/observers/centre_of_mass.hpp"
#include "md/observers/one_time_recorder.hpp"

namespace haff::md {

struct HistogramShape {
  std::size_t bins = 100;
  double range = 5.0;
  bool scaled = true;
  bool components = true;
  bool speeds = true;

  [[nodiscard]] std::size_t kinds() const { return (components ? 1u : 0u) + (speeds ? 1u : 0u); }
  // The bins + 1 edges of the component or speed histogram.
  [[nodiscard]] std::vector<double> edges(bool speed) const {
    const double lo = speed ? 0.0 : -range;
    std::vector<double> e(bins + 1);
    for (std::size_t k = 0; k <= bins; ++k)
      e[k] = lo + (range - lo) * static_cast<double>(k) / static_cast<double>(bins);
    return e;
  }
};

template <int D>
class VelocityHistogramRecorder final : public OneTimeRecorder<D> {
 public:
  VelocityHistogramRecorder(Clock clock, std::vector<double> points, HistogramShape shape)
      : OneTimeRecorder<D>(clock, std::move(points), checked(shape).bins * shape.kinds()), shape_(shape) {}

  // One series per kind (component first), each [points][bins].
  [[nodiscard]] std::vector<SeriesRecord> records() const override {
    const auto whole = OneTimeRecorder<D>::records().front();
    const std::size_t n = this->points().size(), b = shape_.bins, k = shape_.kinds();
    std::vector<SeriesRecord> out(k, SeriesRecord{std::vector<double>(n * b), whole.other_clock});
    for (std::size_t p = 0; p < n; ++p)
      for (std::size_t s = 0; s < k; ++s)
        for (std::size_t j = 0; j < b; ++j) out[s].values[p * b + j] = whole.values[(p * k + s) * b + j];
    return out;
  }

 protected:
  void measure(const View<D>& view, double* out) override {
    const std::size_t b = shape_.bins;
    const Vec<D> V = mean_velocity(view);
    double scale = 1.0;
    if (shape_.scaled) {
      double s = 0.0;
      for (std::size_t i = 0; i < view.size(); ++i) s += norm2<D>(relative_velocity(view, i, V));
      const double T = view.mass() * s / (D * static_cast<double>(view.size()));
      scale = 1.0 / std::sqrt(T / view.mass());
    }
    std::vector<double> component(b, 0.0), speed(b, 0.0);
    const double width_c = 2.0 * shape_.range / static_cast<double>(b), width_s = shape_.range / static_cast<double>(b);
    for (std::size_t i = 0; i < view.size(); ++i) {
      const Vec<D> c = relative_velocity(view, i, V);
      double c2 = 0.0;
      for (int k = 0; k < D; ++k) {
        const double x = c[k] * scale;
        c2 += x * x;
        add(component, (x + shape_.range) / width_c);
      }
      add(speed, std::sqrt(c2) / width_s);
    }
    const double n = static_cast<double>(view.size());
    std::size_t s = 0;
    if (shape_.components) {
      for (std::size_t j = 0; j < b; ++j) out[s * b + j] = component[j] / (n * D * width_c);
      ++s;
    }
    if (shape_.speeds)
      for (std::size_t j = 0; j < b; ++j) out[s * b + j] = speed[j] / (n * width_s);
  }

 private:
  static const HistogramShape& checked(const HistogramShape& s) {
    if (s.bins == 0 || !(s.range > 0.0) || s.kinds() == 0)
      throw std::invalid_argument("velocity histogram: needs bins >= 1, range > 0 and at least one kind");
    return s;
  }
  // Adds one value at position u (in bins from the lower edge) when it falls inside.
  static void add(std::vector<double>& h, double u) {
    if (!(u >= 0.0 && u < static_cast<double>(h.size()))) return;
    h[static_cast<std::size_t>(u)] += 1.0;
  }

  HistogramShape shape_;
};

}  // namespace haff::md
