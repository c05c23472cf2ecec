#pragma once
// Viscoelastic spheres: the restitution of a collision depends on its normal impact speed v_n,
// r = R(gamma), gamma = b v_n^(1/5), R from the viscoelastic Hertz contact [Schwager & Poeschel,
// PRE 57, 650 (1998); Ramirez, Poeschel, Brilliantov & Schwager, PRE 60, 4465 (1999)], evaluated
// from the exact contact solution tabulated in theory/closed_form/viscoelastic_table.hpp (accurate
// to 1e-12). r -> 1 as v_n -> 0: slow impacts are nearly elastic, so a cooling gas dissipates ever
// less and cools as t^(-5/3) instead of Haff's t^(-2) [Brilliantov & Poeschel, PRE 61, 5573 (2000)].
//
// b = A kappa^(2/5) (velocity^(-1/5)) is the one material constant (production.viscoelastic_b);
// b = 0 is elastic, which is also how the rule runs the elastic equilibration. Optionally the TC
// model of md/rules/tc_model.hpp on top (t_c > 0): a collision within t_c of either partner's
// previous collision is elastic. Same interface as md/rules/constant_restitution.hpp.

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "md/common/permute.hpp"
#include "md/common/state_arrays.hpp"
#include "md/rules/rule.hpp"
#include "md/rules/tc_model.hpp"
#include "theory/closed_form/viscoelastic_table.hpp"

namespace haff::md {

// production.viscoelastic_b, the material constant (0: elastic, the equilibration's value).
inline constexpr ParameterKey viscoelastic_b_key{"production.viscoelastic_b", Need::required, "0.3", 0.0, 0.0};

struct ViscoelasticRestitution {
  static constexpr const char* name = "viscoelastic";
  // No constant r; the TC model is optional. (The contract cases' b = 0.3 gives r = 0.72 at the
  // thermal impact speed.)
  static constexpr std::array keys{viscoelastic_b_key, optional_key(tc_duration_key)};

  // Built by the run driver for the elastic equilibration (b = 0) with the configuration's t_c;
  // production then sets b (set_parameters, from md/run/solvers.hpp).
  explicit ViscoelasticRestitution(const RuleParameters& p)
      : ViscoelasticRestitution(p[viscoelastic_b_key], p[tc_duration_key]) {}
  void set_parameters(const RuleParameters& p) {
    set_material_constant(p[viscoelastic_b_key]);
    set_contact_duration(p[tc_duration_key]);
  }
  // b: the material constant; tc: the TC-model duration (0: no TC model).
  explicit ViscoelasticRestitution(double b = 0.0, double tc = 0.0)
      : table_(&theory::closed_form::viscoelastic_restitution_table()) {
    set_material_constant(b);
    set_contact_duration(tc);
  }

  void set_material_constant(double b) {
    if (!(b >= 0.0) || !std::isfinite(b))
      throw std::invalid_argument("the material constant b must be finite and >= 0, got " + std::to_string(b));
    b_ = b;
    sqrt_b_ = std::sqrt(b);
  }
  void set_contact_duration(double tc) {
    if (!(tc >= 0.0) || !std::isfinite(tc))
      throw std::invalid_argument("the TC duration t_c must be >= 0, got " + std::to_string(tc));
    tc_ = tc;
  }
  [[nodiscard]] double material_constant() const { return b_; }
  [[nodiscard]] double contact_duration() const { return tc_; }

  // The restitution follows from b; a constant r = 1 (the elastic equilibration) is b = 0.
  void set_restitution(double r) {
    if (r != 1.0)
      throw std::invalid_argument(
          "the viscoelastic rule has no constant restitution r; only r = 1 "
          "(elastic) can be set, got " +
          std::to_string(r));
    set_material_constant(0.0);
  }

  // r(v_n) of a single impact at normal speed |v_n|, without the TC model.
  [[nodiscard]] double restitution_at_speed(double normal_speed) const {
    // gamma^(1/2) = b^(1/2) |v_n|^(1/10): the table's argument.
    return table_->at_sqrt_gamma(sqrt_b_ * std::pow(std::abs(normal_speed), 0.1));
  }

  [[nodiscard]] double restitution(std::uint32_t i, std::uint32_t j, double t, double normal_speed) const {
    if (t - last_collision_[i] < tc_ || t - last_collision_[j] < tc_) return 1.0;
    return restitution_at_speed(normal_speed);
  }
  void on_collision(std::uint32_t i, std::uint32_t j, double t) {
    last_collision_[i] = t;
    last_collision_[j] = t;
  }
  void resize(std::size_t n) { last_collision_.assign(n, -std::numeric_limits<double>::infinity()); }
  void shift_time(double t0) {
    for (double& t : last_collision_) t -= t0;
  }
  void permute(const std::vector<std::uint32_t>& new_to_old) { permute_in_place(last_collision_, new_to_old); }
  void save(StateArrays& s) const {
    s.put_scalar("rule/viscoelastic_b", b_);
    s.put_scalar("rule/tc", tc_);
    s.put("rule/last_collision", last_collision_);
  }
  void load(const StateArrays& s, std::size_t n) {
    set_material_constant(s.scalar<double>("rule/viscoelastic_b"));
    tc_ = s.scalar<double>("rule/tc");
    last_collision_ = s.get<double>("rule/last_collision", n);
  }

 private:
  const theory::closed_form::ViscoelasticRestitutionTable* table_;
  double b_ = 0.0;
  double sqrt_b_ = 0.0;
  double tc_ = 0.0;
  std::vector<double> last_collision_;  // per particle; -inf before the first
};

}  // namespace haff::md
