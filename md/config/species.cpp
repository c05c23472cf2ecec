#include "md/config/species.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace haff::md::config {

double SpeciesTable::mean_mass() const {
  double total = 0.0, m = 0.0;
  for (std::size_t i = 0; i < size(); ++i) {
    total += static_cast<double>(count[i]);
    m += static_cast<double>(count[i]) * mass[i];
  }
  return m / total;
}

std::vector<double> SpeciesTable::fractions() const {
  const double total = static_cast<double>(std::accumulate(count.begin(), count.end(), std::int64_t{0}));
  std::vector<double> x;
  for (auto n : count) x.push_back(static_cast<double>(n) / total);
  return x;
}

std::vector<std::int64_t> species_counts(std::int64_t N, const std::vector<double>& fractions) {
  std::vector<std::int64_t> n(fractions.size());
  std::vector<double> rest(fractions.size());
  std::int64_t sum = 0;
  for (std::size_t i = 0; i < fractions.size(); ++i) {
    const double x = fractions[i] * static_cast<double>(N);
    n[i] = static_cast<std::int64_t>(std::floor(x));
    rest[i] = x - static_cast<double>(n[i]);
    sum += n[i];
  }
  std::vector<std::size_t> order(fractions.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return rest[a] > rest[b]; });
  for (std::size_t k = 0; sum < N && k < order.size(); ++k, ++sum) ++n[order[k]];
  return n;
}

SpeciesTable species_table(const RunConfig& c) {
  const auto& s = c.system;
  if (!s.has_species() || !s.species_mass || !s.species_sigma)
    throw std::logic_error("species_table: the configuration has no complete system.species");
  SpeciesTable t;
  t.names = *s.species_name;
  t.mass = *s.species_mass;
  t.sigma = *s.species_sigma;
  if (s.species_N)
    for (double n : *s.species_N) t.count.push_back(static_cast<std::int64_t>(std::llround(n)));
  else
    t.count = species_counts(s.N, s.species_fraction.value_or(std::vector<double>{}));
  const std::size_t S = t.size();
  if (c.production.r_matrix)
    t.restitution = *c.production.r_matrix;
  else
    t.restitution.assign(S * S, c.production.r);
  return t;
}

}  // namespace haff::md::config
