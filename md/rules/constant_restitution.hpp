#pragma once
// Constant normal restitution r: the paper's Eq. (1), v_i' = v_i - (1 + r)/2 [(v_i - v_j).n] n,
// n the unit vector from j to i, momentum conserved [e.g. Brilliantov & Poeschel, Kinetic Theory
// of Granular Gases, OUP 2004, ch. 1].
//
// A collision rule tells the engine the restitution coefficient of each collision; the engine
// applies the impulse. The interface (all members are used by md/edmd/engine.hpp):
//   double restitution(i, j, t, normal_speed) const;   // 0 < r <= 1
//   void on_collision(i, j, t);                         // after the velocities changed
//   void resize(N); void shift_time(t0); void permute(new_to_old);
//   void save(StateArrays&) const; void load(const StateArrays&, N);

#include <array>
#include <cstdint>
#include <vector>

#include "md/common/state_arrays.hpp"
#include "md/rules/rule.hpp"

namespace haff::md {

struct ConstantRestitution {
  static constexpr const char* name = "constant";
  static constexpr bool reads_time = false;
  static constexpr std::array keys{restitution_key};
  double r = 1.0;

  explicit ConstantRestitution(double restitution = 1.0) : r(restitution) { check_restitution(r); }
  explicit ConstantRestitution(const RuleParameters& p) : ConstantRestitution(p[restitution_key]) {}
  void set_parameters(const RuleParameters& p) { set_restitution(p[restitution_key]); }
  void set_restitution(double value) {
    check_restitution(value);
    r = value;
  }

  [[nodiscard]] double restitution(std::uint32_t, std::uint32_t, double, double) const { return r; }
  void on_collision(std::uint32_t, std::uint32_t, double) {}
  void resize(std::size_t) {}
  void shift_time(double) {}
  void permute(const std::vector<std::uint32_t>&) {}
  void save(StateArrays& s) const { s.put_scalar("rule/r", r); }
  void load(const StateArrays& s, std::size_t) { set_restitution(s.scalar<double>("rule/r")); }
};

}  // namespace haff::md
