#pragma once
// A mixture's species as the solvers take them, read from a loaded configuration's columns
// (`[[system.species]]`, md/config/config.hpp): names, masses, diameters, counts and the restitution of
// every pair. The configuration has been validated (md/config/validate.cpp): the columns agree,
// the counts are at least 1 and sum to system.N, the matrix is symmetric.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "md/config/config.hpp"

namespace haff::md::config {

struct SpeciesTable {
  std::vector<std::string> names;
  std::vector<double> mass, sigma;
  std::vector<std::int64_t> count;
  std::vector<double> restitution;  // row-major S x S

  [[nodiscard]] std::size_t size() const { return names.size(); }
  // The mole-fraction mean sum_i x_i m_i.
  [[nodiscard]] double mean_mass() const;
  [[nodiscard]] std::vector<double> fractions() const;
};

// The counts nearest to fraction_i N that sum to N: floor(x_i N), then one more for the largest
// remainders (ties to the lower index). A count may be 0 (validation refuses it).
std::vector<std::int64_t> species_counts(std::int64_t N, const std::vector<double>& fractions);

// The species of a configuration with `system.species`.
SpeciesTable species_table(const RunConfig& c);

}  // namespace haff::md::config
