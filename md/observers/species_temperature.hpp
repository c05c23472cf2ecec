#pragma once
// The temperature and velocity moments of each species of a mixture, in the frame of the
// mass-averaged velocity u = sum_i m_i v_i / sum_i m_i:
//   T_s = m_s <|v - u|^2>_s / d,
//   <c^2>_s, <c^4>_s and a2_s = d/(d+2) <c^4>_s/<c^2>_s^2 - 1 of c = v - u over species s
// [Garzo & Dufty, Phys. Rev. E 60, 5706 (1999)]. The mixture's temperature sum_s x_s T_s is the
// `temperature` observable. One species: T_0 is the temperature, a2_0 velocity_moments' a2.

#include <cstddef>
#include <vector>

#include "md/observers/centre_of_mass.hpp"
#include "md/observers/one_time_recorder.hpp"

namespace haff::md {

template <int D>
class SpeciesTemperatureRecorder final : public OneTimeRecorder<D> {
 public:
  SpeciesTemperatureRecorder(Clock clock, std::vector<double> points, std::size_t species)
      : OneTimeRecorder<D>(clock, std::move(points), species), species_(species) {}

 protected:
  void measure(const View<D>& view, double* out) override {
    const Vec<D> u = mean_velocity(view);
    std::vector<double> sum(species_, 0.0), count(species_, 0.0);
    for (std::size_t i = 0; i < view.size(); ++i) {
      const std::size_t s = view.species(i);
      sum[s] += norm2<D>(relative_velocity(view, i, u));
      count[s] += 1.0;
    }
    for (std::size_t s = 0; s < species_; ++s) out[s] = view.species_mass(s) * sum[s] / (D * count[s]);
  }

 private:
  std::size_t species_;
};

template <int D>
class SpeciesVelocityMomentsRecorder final : public OneTimeRecorder<D> {
 public:
  static constexpr std::size_t values = 3;
  SpeciesVelocityMomentsRecorder(Clock clock, std::vector<double> points, std::size_t species)
      : OneTimeRecorder<D>(clock, std::move(points), species * values), species_(species) {}

 protected:
  void measure(const View<D>& view, double* out) override {
    const Vec<D> u = mean_velocity(view);
    std::vector<double> s2(species_, 0.0), s4(species_, 0.0), count(species_, 0.0);
    for (std::size_t i = 0; i < view.size(); ++i) {
      const std::size_t s = view.species(i);
      const double c2 = norm2<D>(relative_velocity(view, i, u));
      s2[s] += c2;
      s4[s] += c2 * c2;
      count[s] += 1.0;
    }
    for (std::size_t s = 0; s < species_; ++s) {
      const double m2 = s2[s] / count[s], m4 = s4[s] / count[s];
      out[values * s] = m2;
      out[values * s + 1] = m4;
      out[values * s + 2] = static_cast<double>(D) / (D + 2.0) * m4 / (m2 * m2) - 1.0;
    }
  }

 private:
  std::size_t species_;
};

}  // namespace haff::md
