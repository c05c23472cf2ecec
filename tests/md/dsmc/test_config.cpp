// The DSMC keys of the run configuration (md/config/schema.cpp): system.solver and [dsmc].
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "md/config/load.hpp"
#include "md/config/serialise.hpp"
#include "md/dsmc/instances.hpp"

namespace haff::md::config {
namespace {

const char* base = R"(
[system]
N = 1000
solver = "dsmc"
[production]
r = 0.9
tau_max = 10.0
)";

std::string error_of(const std::string& toml, const std::vector<std::string>& sets = {}) {
  try {
    load_string(toml, "test", sets);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(DsmcConfig, SolverAndKernelLoadAndRoundTrip) {
  const Loaded a = load_string(base, "test");
  EXPECT_EQ(a.config.system.solver, Solver::dsmc);
  EXPECT_EQ(a.config.dsmc.kernel, DsmcKernel::hard_sphere);
  // chi resolved to the Carnahan-Starling contact value at n = 0.02, phi = pi n / 6.
  ASSERT_TRUE(a.config.dsmc.chi.has_value());
  const double phi = 3.14159265358979 * 0.02 / 6.0;
  EXPECT_NEAR(*a.config.dsmc.chi, (1.0 - phi / 2.0) / std::pow(1.0 - phi, 3), 1e-12);
  EXPECT_FALSE(a.config.dsmc.maxwell_frequency.has_value());  // hard spheres: not used
  EXPECT_TRUE(a.warnings.empty());
  const Loaded b = load_string(base, "test", {"dsmc.kernel=maxwell", "dsmc.maxwell_frequency=0.3"});
  EXPECT_EQ(b.config.dsmc.kernel, DsmcKernel::maxwell);
  EXPECT_EQ(b.config.dsmc.maxwell_frequency, 0.3);
  EXPECT_FALSE(b.config.dsmc.chi.has_value());  // Maxwell kernel: not used
  // The Maxwell frequency defaults to the hard-sphere Enskog frequency at T0 = 4:
  // 4 sqrt(pi) chi n sigma^2 sqrt(T0 / m).
  const Loaded m = load_string(base, "test", {"dsmc.kernel=maxwell", "initial.T0=4.0"});
  ASSERT_TRUE(m.config.dsmc.maxwell_frequency.has_value());
  EXPECT_NEAR(*m.config.dsmc.maxwell_frequency, 4.0 * std::sqrt(3.14159265358979) * *a.config.dsmc.chi * 0.02 * 2.0,
              1e-12);
  EXPECT_EQ(from_toml(to_toml(b.config), "round-trip"), b.config);
  EXPECT_NE(to_toml(b.config).find("kernel = \"maxwell\""), std::string::npos);
  // The engine stays the default.
  EXPECT_EQ(load_string("[system]\nN = 10\n[production]\nr = 1.0\ntau_max = 1.0\n", "t").config.system.solver,
            Solver::edmd);
}

TEST(DsmcConfig, BadValuesNameTheirKeys) {
  EXPECT_NE(error_of(base, {"system.solver=mc"}).find("system.solver"), std::string::npos);
  EXPECT_NE(error_of(base, {"dsmc.kernel=soft"}).find("dsmc.kernel"), std::string::npos);
  EXPECT_NE(error_of(base, {"dsmc.chi=-1.0"}).find("dsmc.chi"), std::string::npos);
  const std::string tc = error_of(base, {"production.rule=tc", "production.t_c=0.1"});
  EXPECT_NE(tc.find("production.rule"), std::string::npos) << tc;
  EXPECT_NE(tc.find("dsmc"), std::string::npos) << tc;
}

// DSMC has no positions unless it integrates the free flights: the mean-square displacement and
// particle snapshots are errors that name them, before any work starts.
TEST(DsmcConfig, ObservablesThatNeedPositionsAreRejected) {
  const std::string msd =
      error_of(base, {"sampling.two_time=[\"velocity_autocorrelation\", \"mean_square_displacement\"]"});
  EXPECT_NE(msd.find("mean_square_displacement"), std::string::npos) << msd;
  EXPECT_NE(msd.find("dsmc"), std::string::npos) << msd;
  const std::string snap = error_of(base, {"output.snapshots=[1.0]"});
  EXPECT_NE(snap.find("output.snapshots"), std::string::npos) << snap;
  // Fine: the same with tracked positions, and the collisional pressure without them.
  EXPECT_EQ(error_of(base, {"sampling.two_time=[\"mean_square_displacement\"]", "dsmc.track_positions=true"}), "");
  EXPECT_EQ(error_of(base, {"sampling.observables=[\"temperature\", \"pressure\"]"}), "");
}

// The configuration refuses a rule with DSMC exactly when the solver has no instance of it
// (md/dsmc/instances.hpp): a rule that requires a key DSMC refuses (the TC model's t_c).
TEST(DsmcConfig, RulesAreRefusedExactlyWhenDsmcLacksThem) {
  for_each_type<Rules<3>>([&]<std::size_t, class Rule>() {
    std::vector<std::string> sets{std::string("production.rule=\"") + Rule::name + "\""};
    for (const ParameterKey& key : Rule::keys)
      if (key.need == Need::required) sets.push_back(std::string(key.path) + "=" + std::string(key.example));
    const std::string error = error_of("[system]\nN = 1000\nsolver = \"dsmc\"\n[production]\ntau_max = 10.0\n", sets);
    if (dsmc::has_rule<Rule, 3>)
      EXPECT_EQ(error, "") << Rule::name;
    else
      EXPECT_NE(error.find(std::string("production.rule = \"") + Rule::name + "\" is not available with system.solver"),
                std::string::npos)
          << Rule::name << ": " << error;
  });
}

TEST(DsmcConfig, KeysWithoutEffectWarn) {
  // The Maxwell frequency with the hard-sphere kernel, and any dsmc key with the engine.
  const Loaded a = load_string(base, "test", {"dsmc.maxwell_frequency=0.3"});
  ASSERT_EQ(a.warnings.size(), 1u);
  EXPECT_NE(a.warnings[0].find("dsmc.maxwell_frequency"), std::string::npos);
  const Loaded b = load_string(base, "test", {"system.solver=edmd", "dsmc.chi=1.2"});
  ASSERT_EQ(b.warnings.size(), 1u);
  EXPECT_NE(b.warnings[0].find("dsmc.chi"), std::string::npos);
  EXPECT_FALSE(b.config.dsmc.chi.has_value());  // reset: it has no effect
}

}  // namespace
}  // namespace haff::md::config
