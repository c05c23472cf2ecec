#pragma once
// What a collision rule is: the concept both solvers require of their Rule parameter. A rule
// decides the normal restitution of each collision; the solver applies the impulse. Rules with
// per-particle state keep it in memory order (permute) and in the checkpoint (save, load).
//
// A rule that changes more than the normal velocity (rough spheres, md/rules/rough_spheres.hpp)
// also models ContactRule: the engine then hands it the contact and it applies the whole change
// itself. Rules without the hook compile to the engine's own normal impulse, unchanged.

#include <concepts>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "md/common/parameter_key.hpp"
#include "md/common/state_arrays.hpp"
#include "md/common/vec.hpp"

namespace haff::md {

// What a rule is built from: the value of each key it declares in `keys` (md/common/parameter_key.hpp),
// filled from a configuration by md/run/solvers.hpp (rule_parameters). A key that is not set reads
// as its `absent` value, so RuleParameters{} builds the rule elastic (and smooth, without the TC
// model). A scalar key holds one value; a list key (a matrix over species, say) its elements in
// order.
class RuleParameters {
 public:
  RuleParameters& set(std::string_view path, std::vector<double> values) {
    for (auto& [p, v] : values_)
      if (p == path) {
        v = std::move(values);
        return *this;
      }
    values_.emplace_back(std::string(path), std::move(values));
    return *this;
  }
  RuleParameters& set(std::string_view path, double value) { return set(path, std::vector<double>{value}); }
  // The elements of a list key; {absent} when the key is not set.
  [[nodiscard]] std::vector<double> values(const ParameterKey& key) const {
    for (const auto& [p, v] : values_)
      if (p == key.path) return v;
    return {key.absent};
  }
  // The value of a scalar key.
  [[nodiscard]] double operator[](const ParameterKey& key) const {
    const auto v = values(key);
    if (v.size() != 1)
      throw std::invalid_argument(fmt::format("{} must be one number, got {} of them", key.path, v.size()));
    return v.front();
  }

 private:
  std::vector<std::pair<std::string, std::vector<double>>> values_;
};

// production.r, the normal restitution of every rule with a constant one: 1 (elastic) in the
// equilibration.
inline constexpr ParameterKey restitution_key{"production.r", Need::required, "0.85", 1.0, 1.0};

// The one check of a normal restitution coefficient: 0 < r <= 1.
inline void check_restitution(double r) {
  if (!(r > 0.0 && r <= 1.0))
    throw std::invalid_argument(fmt::format("the restitution coefficient r must lie in (0, 1], got {}", r));
}

template <class R>
concept CollisionRule = requires(R rule, const R& crule, std::uint32_t i, double t, StateArrays& out,
                                 const StateArrays& in, const std::vector<std::uint32_t>& new_to_old) {
  { R::name } -> std::convertible_to<const char*>;
  // The configuration keys it reads (md/common/parameter_key.hpp), and its construction from them.
  { R::keys.size() } -> std::convertible_to<std::size_t>;
  { R::keys[0] } -> std::convertible_to<ParameterKey>;
  requires std::constructible_from<R, const RuleParameters&>;
  // Production sets them anew on the rule the equilibration ran with, keeping its per-particle state.
  rule.set_parameters(RuleParameters{});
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

// Whether a rule reads the collision time (its restitution, contact or on_collision). A rule that
// does not says so with `static constexpr bool reads_time = false;`: the DSMC solver, whose clock
// costs a logarithm to read, then passes it a stale time. Rules that do not say are read.
template <class R>
[[nodiscard]] constexpr bool reads_collision_time() {
  if constexpr (requires { R::reads_time; })
    return R::reads_time;
  else
    return true;
}

// Whether a rule's particles spin: it hands the observers their angular velocities (spins(),
// md/common/view.hpp), which the spin observables need (md/observers/registry.hpp).
template <class R>
inline constexpr bool has_spins = requires(const R& rule) {
  rule.spins();
};

// What a ContactRule did at one contact: the normal part in the engine's own terms (for the
// virial and the observers) and the tangential velocity change on top of it.
template <int D>
struct ContactChange {
  double restitution = 1.0;      // normal restitution applied
  double f = 0.0;                // normal part: v_i -= f r, v_j += f r (r = x_i - x_j)
  Vec<D> tangential{};           // tangential velocity change of i; j receives -tangential
  double tangential_loss = 0.0;  // translational kinetic energy per unit mass the tangential part removed
};

// contact(i, j, t, r, r2, bn, v_i, v_j) at an approaching contact (bn = r . (v_i - v_j) < 0,
// r2 = |r|^2): changes v_i, v_j (and the rule's own state) and says what it did.
template <class R, int D>
concept ContactRule = CollisionRule<R> && requires(R rule, std::uint32_t i, double t, const Vec<D>& r, Vec<D>& v) {
  { rule.contact(i, i, t, r, t, t, v, v) } -> std::same_as<ContactChange<D>>;
};

}  // namespace haff::md
