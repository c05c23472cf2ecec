// Every example configuration in data/configs/ loads, validates and has no ineffective keys.
#include <gtest/gtest.h>

#include <filesystem>

#include "md/config/load.hpp"
#include "md/config/serialise.hpp"

namespace haff::md::config {
namespace {

TEST(ExampleConfigs, EachLoadsCleanlyAndRoundTrips) {
  const std::filesystem::path dir = std::filesystem::path(HAFF_SOURCE_DIR) / "data" / "configs";
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".toml") continue;
    SCOPED_TRACE(entry.path().string());
    ++count;
    Loaded loaded;
    ASSERT_NO_THROW(loaded = load_file(entry.path())) << [&] {
      try {
        load_file(entry.path());
      } catch (const std::exception& e) {
        return std::string(e.what());
      }
      return std::string();
    }();
    EXPECT_TRUE(loaded.warnings.empty()) << loaded.warnings.front();
    EXPECT_EQ(from_toml(to_toml(loaded.config), "round-trip"), loaded.config);
  }
  EXPECT_GE(count, 4) << "free cooling, heated steady state, paper protocol and a 2D example";
}

TEST(ExampleConfigs, TheTwoDimensionalExampleIsTwoDimensional) {
  const auto c = load_file(std::filesystem::path(HAFF_SOURCE_DIR) / "data/configs/free_cooling_2d.toml").config;
  EXPECT_EQ(c.system.d, 2);
  EXPECT_EQ(c.system.box_edges().size(), 2u);
}

TEST(ExampleConfigs, PaperProtocolHasThePapersParameters) {
  const auto c = load_file(std::filesystem::path(HAFF_SOURCE_DIR) / "data/configs/paper_protocol_small.toml").config;
  EXPECT_EQ(c.system.n, 0.02);
  EXPECT_EQ(c.equilibration.tau, 100.0);
  EXPECT_EQ(c.thermostat.kind, ThermostatKind::named("white_noise"));
  EXPECT_EQ(c.thermostat.A, 0.001);
  EXPECT_EQ(c.sampling.tau_w, (std::vector<double>{0.0, 10.0, 50.0, 100.0, 200.0}));
}

}  // namespace
}  // namespace haff::md::config
