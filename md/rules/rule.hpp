#pragma once
// What a collision rule is: the concept both solvers require of their Rule parameter. A rule
// decides the normal restitution of each collision; the solver applies the impulse. Rules with
// per-particle state keep it in memory order (permute) and in the checkpoint (save, load).

#include <concepts>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "md/common/state_arrays.hpp"

namespace haff::md {

// What a rule is built from: every rule's parameters in one struct, filled from a configuration by
// md/run/solvers.hpp (rule_parameters). A rule reads the members it needs and ignores the others;
// a rule with a new parameter adds it here.
struct RuleParameters {
  double r = 1.0;    // normal restitution (r = 1 for the elastic equilibration)
  double t_c = 0.0;  // TC model: the duration after a collision during which collisions are elastic
};

// The one check of a normal restitution coefficient: 0 < r <= 1.
inline void check_restitution(double r) {
  if (!(r > 0.0 && r <= 1.0))
    throw std::invalid_argument(fmt::format("the restitution coefficient r must lie in (0, 1], got {}", r));
}

template <class R>
concept CollisionRule = requires(R rule, const R& crule, std::uint32_t i, double t, StateArrays& out,
                                 const StateArrays& in, const std::vector<std::uint32_t>& new_to_old) {
  { R::name } -> std::convertible_to<const char*>;
  requires std::constructible_from<R, const RuleParameters&>;
  // 0 < r <= 1 for the pair (i, j) colliding at t with normal speed v_n.
  { crule.restitution(i, i, t, t) } -> std::convertible_to<double>;
  rule.set_restitution(t);
  rule.on_collision(i, i, t);  // after the velocities changed
  rule.resize(std::size_t{});
  rule.shift_time(t);  // the clock is reset to 0 at t
  rule.permute(new_to_old);
  crule.save(out);
  rule.load(in, std::size_t{});
};

}  // namespace haff::md
