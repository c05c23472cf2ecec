#pragma once
// The TC model of Luding and McNamara, Granular Matter 1, 113 (1998): a collision is elastic when
// either partner collided less than t_c ago, otherwise it has restitution r. It removes inelastic
// collapse (infinitely many collisions in finite time) while leaving a dilute gas untouched when
// t_c is much shorter than the mean free time.

#include <array>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "md/common/permute.hpp"
#include "md/common/state_arrays.hpp"
#include "md/rules/rule.hpp"

namespace haff::md {

// production.t_c, the TC model's duration (0: no TC model).
inline constexpr ParameterKey tc_duration_key{"production.t_c", Need::required, "0.001", 0.0};

struct TCModel {
  static constexpr const char* name = "tc";
  static constexpr std::array keys{restitution_key, tc_duration_key};
  double r = 1.0;
  double tc = 0.0;
  std::vector<double> last_collision;  // per particle; -inf before the first

  TCModel(double restitution, double contact_duration) : r(restitution), tc(contact_duration) { validate(); }
  explicit TCModel(const RuleParameters& p) : TCModel(p[restitution_key], p[tc_duration_key]) {}
  void set_parameters(const RuleParameters& p) {
    r = p[restitution_key];
    tc = p[tc_duration_key];
    validate();
  }
  void validate() const {
    check_restitution(r);
    if (!(tc >= 0.0)) throw std::invalid_argument(fmt::format("the TC duration t_c must be >= 0, got {}", tc));
  }
  void set_restitution(double value) {
    check_restitution(value);
    r = value;
  }

  [[nodiscard]] double restitution(std::uint32_t i, std::uint32_t j, double t, double) const {
    return (t - last_collision[i] < tc || t - last_collision[j] < tc) ? 1.0 : r;
  }
  void on_collision(std::uint32_t i, std::uint32_t j, double t) {
    last_collision[i] = t;
    last_collision[j] = t;
  }
  void resize(std::size_t n) { last_collision.assign(n, -std::numeric_limits<double>::infinity()); }
  void shift_time(double t0) {
    for (double& t : last_collision) t -= t0;
  }
  void permute(const std::vector<std::uint32_t>& new_to_old) { permute_in_place(last_collision, new_to_old); }
  void save(StateArrays& s) const {
    s.put_scalar("rule/r", r);
    s.put_scalar("rule/tc", tc);
    s.put("rule/last_collision", last_collision);
  }
  void load(const StateArrays& s, std::size_t n) {
    r = s.scalar<double>("rule/r");
    tc = s.scalar<double>("rule/tc");
    validate();
    last_collision = s.get<double>("rule/last_collision", n);
  }
};

}  // namespace haff::md
