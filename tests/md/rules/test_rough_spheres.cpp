// The rough-sphere rule (md/rules/rough_spheres.hpp): the collision map itself on random contacts,
// and its invariants inside both engines. Everything is exact up to round-off, so the tolerances
// are a few hundred ulps of the quantities involved (per collision), not statistical.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "md/common/observer.hpp"
#include "md/edmd/windows/engine.hpp"
#include "md/rules/rough_spheres.hpp"
#include "tests/support/engine_test_support.hpp"

namespace haff::md {
namespace {

constexpr double round_off = 1e-13;  // relative, per collision (~500 ulp)

// 3-vector cross product; in 2D vectors are embedded in the plane z = 0 and spins along z.
using V3 = std::array<double, 3>;
V3 cross(const V3& a, const V3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
template <int D>
V3 lift(const Vec<D>& a) {
  V3 out{};
  for (int k = 0; k < D; ++k) out[k] = a[k];
  return out;
}
template <int D>
V3 spin3(const double* w) {
  if constexpr (D == 3) return {w[0], w[1], w[2]};
  return {0.0, 0.0, w[0]};
}
double norm(const V3& a) {
  return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
}

// One pair in the frame of the rule: sigma = 1, m = 1, spins as surface speeds w = omega / 2.
template <int D>
struct Pair {
  Vec<D> xi{}, xj{}, vi{}, vj{};
};

// Contact-point relative velocity g = u + n x (w_i + w_j), written independently of the rule.
template <int D>
V3 contact_velocity(const Pair<D>& p, const RoughSpheres<D>& rule) {
  const std::size_t s = RoughSpheres<D>::spin_components;
  V3 n = lift<D>(p.xi), u{};
  const V3 xj = lift<D>(p.xj);
  for (int k = 0; k < 3; ++k) n[k] -= xj[k];
  const double len = norm(n);
  for (double& c : n) c /= len;
  const V3 W = [&] {
    V3 a = spin3<D>(&rule.w[0]), b = spin3<D>(&rule.w[s]);
    return V3{a[0] + b[0], a[1] + b[1], a[2] + b[2]};
  }();
  const V3 nw = cross(n, W);
  for (int k = 0; k < D; ++k) u[k] = p.vi[k] - p.vj[k] + nw[k];
  return u;
}

template <int D>
struct Invariants {
  V3 momentum{}, angular{};  // angular momentum about `origin`
  double energy = 0.0, translational = 0.0;
};
// m = sigma = 1: I omega = q sigma w / 2 = q w / 2; rotational energy q |w|^2 / 2.
template <int D>
Invariants<D> invariants(const Vec<D>& xi, const Vec<D>& xj, const Vec<D>& vi, const Vec<D>& vj, const V3& wi,
                         const V3& wj, double q, const V3& origin) {
  Invariants<D> out;
  V3 ri = lift<D>(xi), rj = lift<D>(xj);
  for (int k = 0; k < 3; ++k) {
    ri[k] -= origin[k];
    rj[k] -= origin[k];
  }
  const V3 li = cross(ri, lift<D>(vi)), lj = cross(rj, lift<D>(vj));
  for (int k = 0; k < 3; ++k) {
    out.momentum[k] = lift<D>(vi)[k] + lift<D>(vj)[k];
    out.angular[k] = li[k] + lj[k] + 0.5 * q * (wi[k] + wj[k]);
  }
  out.translational = 0.5 * (norm2<D>(vi) + norm2<D>(vj));
  out.energy = out.translational + 0.5 * q * (norm(wi) * norm(wi) + norm(wj) * norm(wj));
  return out;
}

// The collision map on random approaching contacts: g.n -> -r g.n and g_t -> -beta g_t, the
// conservation laws, and the reported translational loss.
template <int D>
void check_random_contacts(double r, double beta, double q) {
  std::mt19937_64 gen(17);
  std::normal_distribution<double> gauss;
  const std::size_t s = RoughSpheres<D>::spin_components;
  for (int trial = 0; trial < 2000; ++trial) {
    RoughSpheres<D> rule(r, beta, q);
    rule.resize(2);
    Pair<D> p;
    Vec<D> n{};
    for (int k = 0; k < D; ++k) n[k] = gauss(gen);
    const double len = std::sqrt(norm2<D>(n));
    for (int k = 0; k < D; ++k) {
      n[k] /= len;
      p.xi[k] = 3.0 + gauss(gen);
      p.xj[k] = p.xi[k] - n[k];  // |x_i - x_j| = sigma = 1
      p.vi[k] = gauss(gen);
      p.vj[k] = gauss(gen);
    }
    for (double& c : rule.w) c = gauss(gen);
    Vec<D> rij, dv;
    for (int k = 0; k < D; ++k) {
      rij[k] = p.xi[k] - p.xj[k];
      dv[k] = p.vi[k] - p.vj[k];
    }
    const double bn = dot<D>(rij, dv);
    if (!(bn < 0.0)) continue;
    const V3 origin{gauss(gen), gauss(gen), gauss(gen)};
    const auto before = invariants<D>(p.xi, p.xj, p.vi, p.vj, spin3<D>(&rule.w[0]), spin3<D>(&rule.w[s]), q, origin);
    const V3 g0 = contact_velocity<D>(p, rule);
    const ContactChange<D> c = rule.contact(0, 1, 0.0, rij, norm2<D>(rij), bn, p.vi, p.vj);
    const auto after = invariants<D>(p.xi, p.xj, p.vi, p.vj, spin3<D>(&rule.w[0]), spin3<D>(&rule.w[s]), q, origin);
    const V3 g1 = contact_velocity<D>(p, rule);

    const double scale = std::sqrt(2.0 * before.energy) * (1.0 + norm(origin) + 3.0);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(after.momentum[k], before.momentum[k], round_off * scale) << "trial " << trial;
      EXPECT_NEAR(after.angular[k], before.angular[k], round_off * scale) << "trial " << trial;
    }
    const V3 n3 = lift<D>(rij);
    const double gn0 = g0[0] * n3[0] + g0[1] * n3[1] + g0[2] * n3[2];
    const double gn1 = g1[0] * n3[0] + g1[1] * n3[1] + g1[2] * n3[2];
    EXPECT_NEAR(gn1, -r * gn0, round_off * norm(g0));
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(g1[k] - gn1 * n3[k], -beta * (g0[k] - gn0 * n3[k]), round_off * norm(g0));
    const double loss = 0.25 * (1.0 - r * r) * bn * bn / norm2<D>(rij) + c.tangential_loss;
    EXPECT_NEAR(loss, before.translational - after.translational, round_off * before.energy);
    if (r == 1.0 && beta == 1.0) {
      EXPECT_NEAR(after.energy, before.energy, round_off * before.energy);
    }
  }
}

TEST(RoughSpheres, ContactMapAndConservationLaws3D) {
  check_random_contacts<3>(0.8, 0.3, 0.4);
  check_random_contacts<3>(0.5, -0.6, 0.25);
  check_random_contacts<3>(1.0, 1.0, 0.4);
}
TEST(RoughSpheres, ContactMapAndConservationLaws2D) {
  check_random_contacts<2>(0.8, 0.3, 0.5);
  check_random_contacts<2>(1.0, 1.0, 0.5);
}

TEST(RoughSpheres, RefusesParametersOutOfRange) {
  EXPECT_THROW(RoughSpheres<3>(0.8, 1.2), std::invalid_argument);
  EXPECT_THROW(RoughSpheres<3>(0.8, -1.01), std::invalid_argument);
  EXPECT_THROW(RoughSpheres<3>(0.8, 0.0, 0.0), std::invalid_argument);
  EXPECT_THROW(RoughSpheres<2>(0.0, 0.0), std::invalid_argument);
}

// --- inside the engines ------------------------------------------------------------------------

// The last collision's identities and minimum-image separation.
template <int D>
struct LastCollision final : Observer<D> {
  CollisionEvent<D> last{};
  std::uint64_t seen = 0;
  [[nodiscard]] bool wants_collisions() const override { return true; }
  void sample(const View<D>&, Clock) override {}
  void on_collision(const CollisionEvent<D>& c) override {
    last = c;
    ++seen;
  }
};

// Velocities, folded positions and spins by identity.
template <int D>
struct Snapshot {
  std::vector<Vec<D>> x, v;
  std::vector<V3> w;
  explicit Snapshot(const View<D>& view) : x(view.size()), v(view.size()), w(view.size()) {
    for (std::size_t i = 0; i < view.size(); ++i) {
      const std::uint32_t id = view.id(i);
      x[id] = view.position(i);
      v[id] = view.velocity(i);
      w[id] = spin3<D>(view.spin(i));
    }
  }
  [[nodiscard]] V3 momentum() const {
    V3 p{};
    for (const auto& u : v)
      for (int k = 0; k < D; ++k) p[k] += u[k];
    return p;
  }
  [[nodiscard]] double energy(double q) const {
    double e = 0.0;
    for (std::size_t i = 0; i < v.size(); ++i) e += 0.5 * norm2<D>(v[i]) + 0.5 * q * norm(w[i]) * norm(w[i]);
    return e;
  }
};

// Collision by collision: the whole gas's momentum, the colliding pair's angular momentum about
// a common point (x_j = x_i - separation, the minimum image) including spins, and for r = beta = 1
// the total energy. Starts from zero spins, so rotation is fed by the collisions themselves.
template <class Engine>
void check_collision_by_collision(Engine& e, double q, bool elastic, int collisions) {
  constexpr int D = Engine::dimension;
  LastCollision<D> obs;
  e.add_observer(obs);
  Snapshot<D> before(e.view());
  const double e0 = before.energy(q);
  const V3 p0 = before.momentum();
  double spin_energy = 0.0;
  for (int c = 1; c <= collisions; ++c) {
    e.run(StopCondition::at_collisions(static_cast<std::uint64_t>(c)));
    ASSERT_EQ(obs.seen, static_cast<std::uint64_t>(c));
    Snapshot<D> after(e.view());
    const auto i = obs.last.id_i, j = obs.last.id_j;
    Vec<D> xj;
    for (int k = 0; k < D; ++k) xj[k] = after.x[i][k] - obs.last.separation[k];
    const V3 origin{0.5, -1.5, 2.0};
    const auto b = invariants<D>(after.x[i], xj, before.v[i], before.v[j], before.w[i], before.w[j], q, origin);
    const auto a = invariants<D>(after.x[i], xj, after.v[i], after.v[j], after.w[i], after.w[j], q, origin);
    const double scale = std::sqrt(2.0 * b.energy) * (norm(lift<D>(after.x[i])) + norm(origin) + 1.0);
    for (int k = 0; k < 3; ++k) ASSERT_NEAR(a.angular[k], b.angular[k], round_off * scale) << "collision " << c;
    if (elastic) {
      ASSERT_NEAR(after.energy(q), e0, round_off * e0 * std::sqrt(c)) << "collision " << c;
    }
    spin_energy = 0.0;
    for (const auto& w : after.w) spin_energy += 0.5 * q * norm(w) * norm(w);
    before = std::move(after);
  }
  const V3 p1 = before.momentum();
  const double pscale = std::sqrt(2.0 * e0 * static_cast<double>(before.v.size()));
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(p1[k], p0[k], round_off * pscale);
  EXPECT_GT(spin_energy, 0.01 * before.energy(q));  // the collisions did spin the particles up
  e.clear_observers();
}

TEST(RoughSpheres, CellEngineConservesMomentumAndAngularMomentumPerCollision) {
  const auto init3 = make_initial_state<3>(300, 0.05, Placement::random, 1.0, 5);
  Engine<3, RoughSpheres<3>> e3(init3, RoughSpheres<3>(0.7, 0.4, 0.4));
  check_collision_by_collision(e3, 0.4, false, 1500);
  const auto init2 = make_initial_state<2>(300, 0.05, Placement::random, 1.0, 6);
  Engine<2, RoughSpheres<2>> e2(init2, RoughSpheres<2>(0.6, -0.3, 0.5));
  check_collision_by_collision(e2, 0.5, false, 1500);
}
TEST(RoughSpheres, CellEngineConservesTotalEnergyWhenElasticAndPerfectlyRough) {
  const auto init3 = make_initial_state<3>(300, 0.05, Placement::random, 1.0, 7);
  Engine<3, RoughSpheres<3>> e3(init3, RoughSpheres<3>(1.0, 1.0, 0.4));
  check_collision_by_collision(e3, 0.4, true, 1500);
  const auto init2 = make_initial_state<2>(300, 0.05, Placement::random, 1.0, 8);
  Engine<2, RoughSpheres<2>> e2(init2, RoughSpheres<2>(1.0, 1.0, 0.5));
  check_collision_by_collision(e2, 0.5, true, 1500);
}
TEST(RoughSpheres, WindowedEngineConservesMomentumAngularMomentumAndEnergy) {
  const auto init = make_initial_state<3>(300, 0.05, Placement::random, 1.0, 9);
  windows::Engine<3, RoughSpheres<3>> a(init, RoughSpheres<3>(0.7, 0.4, 0.4));
  check_collision_by_collision(a, 0.4, false, 1500);
  windows::Engine<3, RoughSpheres<3>> b(init, RoughSpheres<3>(1.0, 1.0, 0.4));
  check_collision_by_collision(b, 0.4, true, 1500);
}

// The engines' energy bookkeeping: translational kinetic energy plus the accumulated loss stays
// at its initial value (the loss can be negative: rotation gives energy back).
TEST(RoughSpheres, EnergyLossCounterIsTranslational) {
  const auto init = make_initial_state<3>(400, 0.05, Placement::random, 1.0, 10);
  Engine<3, RoughSpheres<3>> e(init, RoughSpheres<3>(0.9, 0.5));
  const double k0 = e.view().kinetic_energy();
  e.run(StopCondition::at_tau(10));
  EXPECT_NEAR(e.view().kinetic_energy() + e.counters().energy_loss, k0, 1e-10 * k0);
  EXPECT_GT(e.view().rotational_temperature(), 0.0);
}

// beta = -1 is the smooth sphere: the same trajectory as ConstantRestitution to the last bit,
// with reorders, in both engines and dimensions; spins stay exactly zero.
template <class Smooth, class Rough>
void check_same_trajectory(Smooth& smooth, Rough& rough) {
  smooth.run(StopCondition::at_tau(15));
  rough.run(StopCondition::at_tau(15));
  const auto vs = smooth.view().velocities_by_id(), vr = rough.view().velocities_by_id();
  const auto xs = smooth.view().positions_by_id(), xr = rough.view().positions_by_id();
  ASSERT_EQ(vs.size(), vr.size());
  EXPECT_EQ(std::memcmp(vs.data(), vr.data(), vs.size() * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(xs.data(), xr.data(), xs.size() * sizeof(double)), 0);
  EXPECT_EQ(smooth.time(), rough.time());
  EXPECT_EQ(smooth.counters().events, rough.counters().events);
  EXPECT_EQ(smooth.counters().virial, rough.counters().virial);
  EXPECT_EQ(smooth.counters().energy_loss, rough.counters().energy_loss);
  for (double w : rough.rule().w) ASSERT_EQ(w, 0.0);
  EXPECT_EQ(rough.view().rotational_temperature(), 0.0);
}
TEST(RoughSpheres, SmoothLimitIsBitIdenticalToConstantRestitution) {
  EngineOptions opt;
  opt.reorder_events_per_particle = 3.0;
  const auto init3 = make_initial_state<3>(500, 0.05, Placement::random, 1.0, 11);
  Engine<3, ConstantRestitution> s3(init3, ConstantRestitution(0.8), {}, opt);
  Engine<3, RoughSpheres<3>> r3(init3, RoughSpheres<3>(0.8, -1.0), {}, opt);
  check_same_trajectory(s3, r3);
  EXPECT_GT(r3.counters().reorders, 2u);
  const auto init2 = make_initial_state<2>(500, 0.05, Placement::random, 1.0, 12);
  Engine<2, ConstantRestitution> s2(init2, ConstantRestitution(0.7), {}, opt);
  Engine<2, RoughSpheres<2>> r2(init2, RoughSpheres<2>(0.7, -1.0), {}, opt);
  check_same_trajectory(s2, r2);
  windows::Engine<3, ConstantRestitution> ws(init3, ConstantRestitution(0.8));
  windows::Engine<3, RoughSpheres<3>> wr(init3, RoughSpheres<3>(0.8, -1.0));
  check_same_trajectory(ws, wr);
}

// Spins follow their particles through the engines' reorders: runs that reorder often and never
// give the same spins by identity (the cell engine's trajectory does not depend on memory order).
TEST(RoughSpheres, SpinsFollowTheirParticlesThroughReorders) {
  const auto init = make_initial_state<3>(500, 0.05, Placement::random, 1.0, 13);
  EngineOptions often, never;
  often.reorder_events_per_particle = 1.0;
  never.reorder_events_per_particle = 0.0;
  Engine<3, RoughSpheres<3>> a(init, RoughSpheres<3>(0.8, 0.2), {}, often);
  Engine<3, RoughSpheres<3>> b(init, RoughSpheres<3>(0.8, 0.2), {}, never);
  a.run(StopCondition::at_tau(6));
  b.run(StopCondition::at_tau(6));
  ASSERT_GT(a.counters().reorders, 3u);
  const Snapshot<3> sa(a.view()), sb(b.view());
  for (std::size_t id = 0; id < sa.w.size(); ++id)
    for (int k = 0; k < 3; ++k) {
      ASSERT_EQ(sa.v[id][k], sb.v[id][k]) << "particle " << id;
      ASSERT_EQ(sa.w[id][k], sb.w[id][k]) << "particle " << id;
    }
}

// A run split in two equals the uninterrupted one, and so does one restored from a checkpoint
// (spins included: they are in the saved state).
TEST(RoughSpheres, StopContinueAndRestoreAreBitIdentical) {
  auto init = make_initial_state<3>(400, 0.05, Placement::random, 1.0, 14);
  EngineOptions opt;
  opt.reorder_events_per_particle = 3.0;
  const RoughSpheres<3> rule(0.8, 0.3, 0.35);
  Engine<3, RoughSpheres<3>> whole(init, rule, {}, opt);
  whole.run(StopCondition::at_tau(12));
  Engine<3, RoughSpheres<3>> split(init, rule, {}, opt);
  split.run(StopCondition::at_tau(4));
  const StateArrays middle = split.save_state();
  split.run(StopCondition::at_tau(12));
  testing::expect_identical(whole.save_state(), split.save_state());
  Engine<3, RoughSpheres<3>> restored(middle, RoughSpheres<3>(), {}, opt);
  EXPECT_EQ(restored.rule().beta, 0.3);
  EXPECT_EQ(restored.rule().q, 0.35);
  restored.run(StopCondition::at_tau(12));
  testing::expect_identical(whole.save_state(), restored.save_state());
  EXPECT_TRUE(whole.save_state().has("rule/spin"));
}

}  // namespace
}  // namespace haff::md
