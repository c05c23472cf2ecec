// The viscoelastic rule's keys: production.viscoelastic_b required with the rule and refused
// without it, production.r refused with it, DSMC refused, and the resolved form round-trips.
#include <gtest/gtest.h>

#include "md/config/load.hpp"
#include "md/config/serialise.hpp"
#include "tests/md/config/test_helpers.hpp"

namespace haff::md::config {
namespace {

using test::errors_of;
using test::joined;

const char* viscoelastic_toml = R"(
[system]
N = 100
[production]
rule = "viscoelastic"
viscoelastic_b = 0.2
tau_max = 10.0
)";

void expect_single_error(const std::string& text, const std::vector<std::string>& overrides,
                         const std::string& expected) {
  const auto errors = errors_of(text, overrides);
  ASSERT_EQ(errors.size(), 1u) << joined(errors);
  EXPECT_NE(errors[0].find(expected), std::string::npos) << "got: " << errors[0] << "\nexpected: " << expected;
}

TEST(ViscoelasticConfig, LoadsWithoutProductionR) {
  const auto loaded = test::load(viscoelastic_toml);
  EXPECT_EQ(loaded.config.production.rule, CollisionRule::named("viscoelastic"));
  ASSERT_TRUE(loaded.config.production.viscoelastic_b);
  EXPECT_EQ(*loaded.config.production.viscoelastic_b, 0.2);
  EXPECT_FALSE(loaded.config.production.t_c);
  EXPECT_TRUE(loaded.warnings.empty()) << joined(loaded.warnings);
  // With the TC model on top.
  const auto with_tc = test::load(viscoelastic_toml, {"production.t_c=1e-3"});
  EXPECT_EQ(*with_tc.config.production.t_c, 1e-3);
  EXPECT_TRUE(with_tc.warnings.empty()) << joined(with_tc.warnings);
}

TEST(ViscoelasticConfig, MaterialConstantIsRequiredAndBounded) {
  const std::string no_b = "[system]\nN = 100\n[production]\nrule = \"viscoelastic\"\ntau_max = 10.0\n";
  expect_single_error(no_b, {}, "production.viscoelastic_b is required when `production.rule` = \"viscoelastic\"");
  expect_single_error(viscoelastic_toml, {"production.viscoelastic_b=-0.5"}, "production.viscoelastic_b = -0.5");
}

TEST(ViscoelasticConfig, KeysThatDoNotApplyAreErrorsNamingThem) {
  expect_single_error(viscoelastic_toml, {"production.r=0.9"},
                      "production.r does not apply with production.rule = \"viscoelastic\"");
  expect_single_error(test::minimal_toml, {"production.viscoelastic_b=0.1"},
                      "production.viscoelastic_b does not apply with production.rule = \"constant\": it only has an "
                      "effect when `production.rule` = \"viscoelastic\"");
  // DSMC has viscoelastic spheres with the hard-sphere kernel, without the TC model.
  EXPECT_TRUE(test::load(viscoelastic_toml, {"system.solver=\"dsmc\""}).warnings.empty());
  expect_single_error(viscoelastic_toml, {"system.solver=\"dsmc\"", "dsmc.kernel=\"maxwell\""},
                      "production.rule = \"viscoelastic\" is not available with dsmc.kernel = \"maxwell\"");
  expect_single_error(viscoelastic_toml, {"system.solver=\"dsmc\"", "production.t_c=0.001"},
                      "production.t_c does not apply with system.solver = \"dsmc\": the TC model prevents inelastic "
                      "collapse, which DSMC (no positions) does not have; remove it");
  // The TC rule, which requires production.t_c, is itself refused there.
  expect_single_error(test::minimal_toml, {"system.solver=\"dsmc\"", "production.rule=\"tc\"", "production.t_c=0.001"},
                      "production.rule = \"tc\" is not available with system.solver = \"dsmc\": it needs "
                      "production.t_c, and the TC model prevents inelastic collapse");
  // The other rules still need production.r.
  const std::string constant_without_r = "[system]\nN = 100\n[production]\ntau_max = 10.0\n";
  expect_single_error(constant_without_r, {}, "production.r is required");
}

TEST(ViscoelasticConfig, ResolvedFormRoundTrips) {
  const auto loaded = test::load(viscoelastic_toml, {"production.t_c=1e-3"});
  const std::string text = to_toml(loaded.config);
  EXPECT_EQ(text.find("\nr = "), std::string::npos) << text;  // r does not apply and is not written
  EXPECT_NE(text.find("viscoelastic_b = 0.2"), std::string::npos) << text;
  EXPECT_EQ(test::load(text).config, loaded.config);
}

}  // namespace
}  // namespace haff::md::config
