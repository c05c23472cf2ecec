// The registry of observables: it supplies the configuration's names, every entry builds a
// recorder in 2D and 3D whose records match the series it declares, and docs/output.md carries
// its current reference table.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "md/config/schema.hpp"
#include "md/observers/registry.hpp"
#include "md/run/plan.hpp"

namespace haff::md {
namespace {

TEST(ObservableRegistry, SuppliesTheConfigurationsNames) {
  EXPECT_EQ(config::one_time_observable_names(), observable_names(ObservableKind::one_time));
  EXPECT_EQ(config::two_time_observable_names(), observable_names(ObservableKind::two_time));
  const auto& spec = *config::find_key("sampling.observables");
  EXPECT_EQ(spec.choices, observable_names(ObservableKind::one_time));
  for (const char* name : {"time", "tau", "collisions", "temperature", "kinetic_energy", "collision_rate",
                           "velocity_moments", "pressure", "velocity_autocorrelation", "mean_square_displacement"})
    EXPECT_NO_THROW(find_observable(name)) << name;
  EXPECT_THROW(find_observable("entropy"), std::invalid_argument);
}

template <int D>
void check_shapes(const ObservableEntry& e, config::RunConfig c) {
  c.system.d = D;  // the velocity-field observables take their wave vectors from the box
  RecorderSetup s;
  s.options = run::recorder_options(c);
  s.points = {0.0, 1.0, 2.0};
  s.waiting = {0.0, 1.0};
  s.lags = {0.0, 0.5, 1.0, 2.0};
  const auto rec = e.make<D>(s);
  const auto records = rec->records();
  const auto series = e.series(s.options);
  ASSERT_EQ(records.size(), series.size()) << e.name;
  for (std::size_t k = 0; k < series.size(); ++k) {
    std::size_t per = 1;
    for (auto n : series[k].value_shape) per *= n;
    const std::size_t samples = e.kind == ObservableKind::two_time ? s.waiting.size() * s.lags.size() : s.points.size();
    EXPECT_EQ(records[k].values.size(), samples * per) << series[k].name;
    EXPECT_EQ(records[k].other_clock.size(), e.kind == ObservableKind::two_time ? 0u : samples) << series[k].name;
    EXPECT_FALSE(series[k].description.empty());
    EXPECT_FALSE(series[k].units.empty());
  }
}

TEST(ObservableRegistry, EveryEntryMatchesItsDeclaredSeries) {
  config::RunConfig c;
  c.sampling.histogram.bins = 7;
  c.sampling.histogram.kinds = {"speed"};
  c.system.N = 300;
  c.system.n = 0.05;
  c.sampling.structure.mesh = 8;
  for (const auto& e : observable_registry()) {
    ASSERT_TRUE(e.series && e.factory.make2 && e.factory.make3) << e.name;
    check_shapes<2>(e, c);
    check_shapes<3>(e, c);
  }
  const auto h = find_observable("velocity_histogram").series(run::recorder_options(c));
  ASSERT_EQ(h.size(), 1u);
  EXPECT_EQ(h[0].name, "velocity_histogram/speed");
  EXPECT_EQ(h[0].value_shape, std::vector<std::size_t>{7});
  ASSERT_EQ(h[0].constants.size(), 1u);
  EXPECT_EQ(h[0].constants[0].second.size(), 8u);
}

// The generated reference of docs/output.md uses the default options; they are the configuration's.
TEST(ObservableRegistry, DefaultOptionsAreTheConfigurationsDefaults) {
  const RecorderOptions from_config = run::recorder_options(config::RunConfig{});
  const RecorderOptions defaults{};
  EXPECT_EQ(from_config.histogram.bins, defaults.histogram.bins);
  EXPECT_EQ(from_config.histogram.range, defaults.histogram.range);
  EXPECT_EQ(from_config.histogram.scaled, defaults.histogram.scaled);
  EXPECT_EQ(from_config.histogram.components, defaults.histogram.components);
  EXPECT_EQ(from_config.histogram.speeds, defaults.histogram.speeds);
}

TEST(ObservableRegistry, DocsOutputCarriesTheCurrentReference) {
  std::ifstream in(std::string(HAFF_SOURCE_DIR) + "/docs/output.md");
  ASSERT_TRUE(in) << "docs/output.md is missing";
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string doc = buffer.str();
  EXPECT_NE(doc.find(observable_reference_markdown()), std::string::npos)
      << "docs/output.md is out of date; paste the output of `build/bin/haff run --observable-reference` in place of "
         "its table of observables";
}

}  // namespace
}  // namespace haff::md
