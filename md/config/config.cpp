#include "md/config/config.hpp"

#include <cmath>
#include <numbers>

#include "md/common/box.hpp"
#include "theory/closed_form/statics.hpp"

namespace haff::md::config {

std::vector<double> SystemConfig::box_edges() const {
  if (box) return *box;
  const auto N_ = static_cast<std::size_t>(N);
  if (d == 2) {
    const auto b = cubic_box_for_density<2>(N_, n.value_or(0.0));
    return {b.edge.begin(), b.edge.end()};
  }
  const auto b = cubic_box_for_density<3>(N_, n.value_or(0.0));
  return {b.edge.begin(), b.edge.end()};
}

double SystemConfig::volume() const {
  double v = 1.0;
  for (double e : box_edges()) v *= e;
  return v;
}

double SystemConfig::number_density() const {
  return box ? static_cast<double>(N) / volume() : n.value_or(0.0);
}

double SystemConfig::packing_fraction() const {
  if (has_species() && species_sigma) {
    // The species' own diameters, weighted by their counts (or fractions).
    const auto& w = species_N ? *species_N : species_fraction.value_or(std::vector<double>{});
    double total = 0.0, volume = 0.0;
    for (std::size_t i = 0; i < species_sigma->size() && i < w.size(); ++i) {
      total += w[i];
      volume += w[i] * std::pow((*species_sigma)[i], d);
    }
    if (total > 0.0)
      return number_density() * theory::closed_form::unit_particle_volume(static_cast<int>(d)) * volume / total;
  }
  return theory::closed_form::packing_fraction(static_cast<int>(d), number_density(), sigma);
}

std::vector<double> GridConfig::expand() const {
  std::vector<double> out;
  switch (spacing) {
    case GridSpacing::none:
      return out;
    case GridSpacing::list:
      return values;
    case GridSpacing::linear:
    case GridSpacing::log:
      break;
  }
  const double end = stop.value_or(start);
  const auto count = static_cast<std::size_t>(points);
  if (include_zero && start > 0.0) out.push_back(0.0);
  for (std::size_t i = 0; i < count; ++i) {
    if (count == 1) {
      out.push_back(start);
      break;
    }
    const double f = static_cast<double>(i) / static_cast<double>(count - 1);
    double x = spacing == GridSpacing::linear ? start + (end - start) * f : start * std::pow(end / start, f);
    if (i + 1 == count) x = end;  // the last point is stop exactly, not stop up to round-off
    out.push_back(x);
  }
  return out;
}

const char* name(VelocityDistribution v) {
  return v == VelocityDistribution::gaussian ? "gaussian" : "uniform";
}
const char* name(Placement v) {
  return v == Placement::random ? "random" : "lattice";
}
const char* name(NoiseDistribution v) {
  return v == NoiseDistribution::uniform ? "uniform" : "gaussian";
}
const char* name(NoiseScaling v) {
  return v == NoiseScaling::force ? "force" : "velocity";
}
const char* name(GridSpacing v) {
  switch (v) {
    case GridSpacing::none:
      return "none";
    case GridSpacing::linear:
      return "linear";
    case GridSpacing::log:
      return "log";
    case GridSpacing::list:
      return "list";
  }
  return "?";
}
const char* name(Clock v) {
  return v == Clock::tau ? "tau" : "t";  // Clock::time is "t" in a configuration
}
const char* name(Solver v) {
  return v == Solver::edmd ? "edmd" : "dsmc";
}
const char* name(Boundary v) {
  return v == Boundary::periodic ? "periodic" : "lees-edwards";
}
const char* name(EngineScheme v) {
  switch (v) {
    case EngineScheme::automatic:
      return "auto";
    case EngineScheme::cells:
      return "cells";
    case EngineScheme::windows:
      return "windows";
  }
  return "?";
}
const char* name(DsmcKernel v) {
  return v == DsmcKernel::hard_sphere ? "hard-sphere" : "maxwell";
}

}  // namespace haff::md::config
