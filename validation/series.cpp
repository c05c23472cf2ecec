#include "validation/series.hpp"

#include <cmath>

#include <fmt/format.h>

#include "md/stats/summary.hpp"

namespace haff::validation {

namespace {

const md::io::OneTimeSeries* find_one_time(const md::io::EnsembleResults& r, std::string_view name) {
  for (const auto& s : r.observables)
    if (s.name == name) return &s;
  return nullptr;
}

const md::io::TwoTimeSeries* find_two_time(const md::io::EnsembleResults& r, std::string_view name) {
  for (const auto& s : r.dynamics)
    if (s.name == name) return &s;
  return nullptr;
}

std::size_t product(const std::vector<std::size_t>& shape) {
  std::size_t p = 1;
  for (auto s : shape) p *= s;
  return p;
}

std::vector<double> column_summary(const std::vector<std::vector<double>>& rows, std::size_t n, bool error) {
  std::vector<double> out(n), column(rows.size());
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t r = 0; r < rows.size(); ++r) column[r] = rows[r][i];
    const auto s = md::stats::summarise(column);
    out[i] = error ? s.error : s.mean;
  }
  return out;
}

}  // namespace

std::vector<double> Curves::mean() const {
  return column_summary(value, grid.size(), false);
}
std::vector<double> Curves::error() const {
  return column_summary(value, grid.size(), true);
}
std::vector<double> Curves::other_mean() const {
  return column_summary(other, grid.size(), false);
}

std::size_t Curves::index_of(double x) const {
  for (std::size_t i = 0; i < grid.size(); ++i)
    if (std::abs(grid[i] - x) <= 1e-9 * std::max(1.0, std::abs(x))) return i;
  throw MissingData(fmt::format("series {} has no sample at {} (add it to the sampling grid)", name, x));
}

bool has_one_time(const md::io::EnsembleResults& results, std::string_view name) {
  return find_one_time(results, name) != nullptr;
}
bool has_two_time(const md::io::EnsembleResults& results, std::string_view name) {
  return find_two_time(results, name) != nullptr;
}

std::vector<double> one_time_constant(const md::io::EnsembleResults& results, std::string_view name,
                                      std::string_view constant) {
  const auto* s = find_one_time(results, name);
  if (!s)
    throw MissingData(fmt::format("the results have no one-time series '{}' (add it to sampling.observables)", name));
  for (const auto& [key, values] : s->constants)
    if (key == constant) return values;
  throw MissingData(fmt::format("series '{}' has no constant '{}'", name, constant));
}

Curves one_time(const md::io::EnsembleResults& results, std::string_view name, std::size_t component) {
  const auto* s = find_one_time(results, name);
  if (!s)
    throw MissingData(fmt::format("the results have no one-time series '{}' (add it to sampling.observables)", name));
  const std::size_t per = product(s->value_shape);
  if (component >= per)
    throw std::invalid_argument(
        fmt::format("series {} has {} components per sample, asked for component {}", name, per, component));
  Curves c;
  c.name = std::string(name);
  c.clock = s->clock;
  c.grid = s->grid;
  c.step = s->step;
  c.realisations = s->values.realisations();
  const std::size_t n = s->grid.size();
  for (auto r : c.realisations) {
    const auto rec = s->values.record(r);
    std::vector<double> v(n);
    for (std::size_t i = 0; i < n; ++i) v[i] = rec[i * per + component];
    c.value.push_back(std::move(v));
    std::vector<double> o(n, std::numeric_limits<double>::quiet_NaN());
    if (s->other_clock.contains(r)) {
      const auto orec = s->other_clock.record(r);
      for (std::size_t i = 0; i < n && i < orec.size(); ++i) o[i] = orec[i];
    }
    c.other.push_back(std::move(o));
  }
  return c;
}

std::vector<double> TwoTimeCurves::mean(std::size_t w) const {
  std::vector<std::vector<double>> rows;
  for (const auto& r : value) rows.push_back(r.at(w));
  return column_summary(rows, lag.size(), false);
}
std::vector<double> TwoTimeCurves::error(std::size_t w) const {
  std::vector<std::vector<double>> rows;
  for (const auto& r : value) rows.push_back(r.at(w));
  return column_summary(rows, lag.size(), true);
}

TwoTimeCurves two_time(const md::io::EnsembleResults& results, std::string_view name) {
  const auto* s = find_two_time(results, name);
  if (!s)
    throw MissingData(fmt::format(
        "the results have no two-time series '{}' (add velocity_autocorrelation to sampling.two_time and waiting times "
        "to sampling.tau_w)",
        name));
  if (product(s->value_shape) != 1) throw std::invalid_argument(fmt::format("two-time series {} is not scalar", name));
  TwoTimeCurves c;
  c.name = std::string(name);
  c.clock = s->clock;
  c.waiting = s->waiting;
  c.lag = s->lag;
  c.realisations = s->values.realisations();
  const std::size_t W = s->waiting.size(), L = s->lag.size();
  for (auto r : c.realisations) {
    const auto rec = s->values.record(r);
    std::vector<std::vector<double>> v(W, std::vector<double>(L));
    for (std::size_t w = 0; w < W; ++w)
      for (std::size_t l = 0; l < L; ++l) v[w][l] = rec[w * L + l];
    c.value.push_back(std::move(v));
  }
  return c;
}

Histograms histograms(const md::io::EnsembleResults& results, std::string_view name) {
  const auto* s = find_one_time(results, name);
  if (!s)
    throw MissingData(fmt::format("the results have no histogram '{}' (set sampling.histogram.tau and kinds)", name));
  Histograms h;
  h.grid = s->grid;
  for (const auto& [key, values] : s->constants)
    if (key == series::bin_edges) h.edges = values;
  const std::size_t bins = product(s->value_shape);
  if (h.edges.size() != bins + 1)
    throw MissingData(fmt::format("histogram {} has {} bins but {} bin edges", name, bins, h.edges.size()));
  h.realisations = s->values.realisations();
  for (auto r : h.realisations) {
    const auto rec = s->values.record(r);
    std::vector<std::vector<double>> v(h.grid.size(), std::vector<double>(bins));
    for (std::size_t i = 0; i < h.grid.size(); ++i)
      for (std::size_t b = 0; b < bins; ++b) v[i][b] = rec[i * bins + b];
    h.density.push_back(std::move(v));
  }
  return h;
}

}  // namespace haff::validation
