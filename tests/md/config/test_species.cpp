// A mixture's configuration ([[system.species]], production.r as a matrix, thermostat.noise_scaling):
// what loads, and every bad input an error naming its key before any work.
#include <gtest/gtest.h>

#include <string>

#include "md/config/load.hpp"
#include "md/config/serialise.hpp"
#include "md/config/species.hpp"
#include "tests/md/config/test_helpers.hpp"

namespace haff::md::config {
namespace {

using test::errors_of;
using test::joined;

std::string mixture(const std::string& species, const std::string& extra = "", const std::string& r = "0.9",
                    const std::string& system = "solver = \"dsmc\"\n") {
  return "[system]\nN = 100\n" + system + species + "\n[production]\nr = " + r + "\ntau_max = 10.0\n" + extra;
}
const std::string two = R"(
[[system.species]]
name = "light"
mass = 1.0
sigma = 1.0
fraction = 0.5
[[system.species]]
name = "heavy"
mass = 4.0
sigma = 2.0
fraction = 0.5
)";

void expect_error(const std::string& text, const std::string& expected) {
  const auto errors = errors_of(text);
  ASSERT_FALSE(errors.empty()) << "loaded without error; expected: " << expected;
  EXPECT_NE(joined(errors).find(expected), std::string::npos)
      << "got: " << joined(errors) << "\nexpected: " << expected;
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

TEST(SpeciesConfig, TablesLoadIntoColumnsAndRoundTrip) {
  const auto c = test::load(mixture(two, "", "[[0.9, 0.85], [0.85, 0.8]]")).config;
  ASSERT_TRUE(c.system.has_species());
  EXPECT_EQ(*c.system.species_name, (std::vector<std::string>{"light", "heavy"}));
  EXPECT_EQ(*c.system.species_mass, (std::vector<double>{1.0, 4.0}));
  EXPECT_EQ(*c.production.r_matrix, (std::vector<double>{0.9, 0.85, 0.85, 0.8}));
  const auto t = species_table(c);
  EXPECT_EQ(t.count, (std::vector<std::int64_t>{50, 50}));
  EXPECT_DOUBLE_EQ(t.mean_mass(), 2.5);
  // The stored form reads back to the same configuration.
  EXPECT_EQ(from_toml(to_toml(c), "round-trip"), c);
  // Packing fraction with every species' diameter: n pi/6 (x1 s1^3 + x2 s2^3).
  EXPECT_NEAR(c.system.packing_fraction(), 0.02 * 3.14159265358979 / 6 * 0.5 * (1 + 8), 1e-12);
  // Without dsmc.chi each pair gets its own contact value (left unset in the configuration).
  EXPECT_FALSE(c.dsmc.chi.has_value());
}

TEST(SpeciesConfig, CountsFromFractionsKeepTheTotal) {
  EXPECT_EQ(species_counts(10, {1.0 / 3, 1.0 / 3, 1.0 / 3}), (std::vector<std::int64_t>{4, 3, 3}));
  EXPECT_EQ(species_counts(101, {0.5, 0.5}), (std::vector<std::int64_t>{51, 50}));
  const auto c =
      test::load(mixture(replaced(replaced(two, "fraction = 0.5", "N = 30"), "fraction = 0.5", "N = 70"))).config;
  EXPECT_EQ(species_table(c).count, (std::vector<std::int64_t>{30, 70}));
}

TEST(SpeciesConfig, WithoutSpeciesNothingChanges) {
  const auto c = test::load(test::minimal_toml).config;
  EXPECT_FALSE(c.system.has_species());
  EXPECT_EQ(to_toml(c).find("species"), std::string::npos);
  EXPECT_EQ(to_toml(c).find("r_matrix"), std::string::npos);
}

TEST(SpeciesConfig, AmountsAreCheckedNamingTheirKeys) {
  expect_error(mixture(replaced(two, "fraction = 0.5", "fraction = 0.4")),
               "system.species.fraction sums to 0.9, not 1");
  expect_error(mixture(replaced(replaced(two, "fraction = 0.5", "N = 30"), "fraction = 0.5", "N = 60")),
               "system.species.N sums to 90.0 particles but system.N = 100");
  expect_error(mixture(replaced(two, "fraction = 0.5", "N = 50")),
               "system.species[0].fraction is missing: give `fraction` for every species or for none");
  expect_error(
      mixture(replaced(replaced(two, "fraction = 0.5", "fraction = 0.001"), "fraction = 0.5", "fraction = 0.999")),
      "system.species[0].fraction = 0.001 gives no particle of species \"light\" among system.N = 100");
  expect_error(mixture(replaced(two, "fraction = 0.5", "fraction = 0")), "system.species[0].fraction = 0 is outside");
  expect_error(mixture(replaced(replaced(two, "fraction = 0.5", "N = 0"), "fraction = 0.5", "N = 100")),
               "system.species[0].N = 0 is outside");
  expect_error(mixture(replaced(replaced(two, "fraction = 0.5", "N = 50.5"), "fraction = 0.5", "N = 49.5")),
               "system.species[0].N = 50.5 is not a whole number");
}

TEST(SpeciesConfig, SpeciesPropertiesAreCheckedNamingTheirKeys) {
  expect_error(mixture(replaced(two, "name = \"heavy\"", "name = \"light\"")),
               "system.species[1].name = \"light\" is also the name of system.species[0]");
  expect_error(mixture(replaced(two, "name = \"heavy\"", "name = \"\"")), "system.species[1].name is empty");
  expect_error(mixture(replaced(two, "mass = 4.0", "mass = -4.0")), "system.species[1].mass = -4.0 is outside (0, ∞)");
  expect_error(mixture(replaced(two, "sigma = 2.0", "sigma = 0")), "system.species[1].sigma = 0 is outside (0, ∞)");
  expect_error(mixture(replaced(two, "mass = 4.0", "mass = \"heavy\"")),
               "system.species[1].mass = \"heavy\" has the wrong type");
  expect_error(mixture(replaced(two, "sigma = 2.0", "colour = 2")), "unknown key \"system.species[1].colour\"");
  expect_error(mixture(replaced(two, "mass = 4.0\n", "")), "system.species[1].mass is missing");
  expect_error("[system]\nN = 100\nsolver = \"dsmc\"\nspecies = []\n[production]\nr = 0.9\ntau_max = 1.0\n",
               "system.species is empty");
  // The stored (column) form is checked too.
  expect_error(
      "[system]\nN = 100\nsolver = \"dsmc\"\n[system.species]\nname = [\"a\", \"b\"]\nmass = [1.0, "
      "2.0]\nsigma = [1.0, 1.0]\nN = [30.5, 69.5]\n[production]\nr = 0.9\ntau_max = 1.0\n",
      "system.species.N[0] = 30.5 is not a whole number");
  expect_error(
      "[system]\nN = 100\nsolver = \"dsmc\"\n[system.species]\nname = [\"a\", \"b\"]\nmass = [1.0]\n"
      "sigma = [1.0, 1.0]\nN = [30, 70]\n[production]\nr = 0.9\ntau_max = 1.0\n",
      "system.species.mass has 1 entries but system.species.name has 2");
  const std::string one = two.substr(0, two.find("[[system.species]]", 5));
  expect_error(mixture(one), "system.species has 1 species: a mixture needs at least two");
  // The packing fraction counts every diameter: sigma = 6 at n = 0.02 is beyond close packing.
  expect_error(mixture(replaced(two, "sigma = 2.0", "sigma = 6.0")),
               "the diameters of system.species give packing fraction");
}

TEST(SpeciesConfig, TheRestitutionMatrixIsCheckedNamingItsKey) {
  expect_error(mixture(two, "", "[[0.9, 0.85], [0.8, 0.8]]"),
               "production.r is not symmetric: production.r[1][0] = 0.8 but production.r[0][1] = 0.85");
  expect_error(mixture(two, "", "[[0.9, 0.85, 0.8], [0.85, 0.8, 0.8], [0.8, 0.8, 0.8]]"),
               "production.r is a 3 x 3 matrix but system.species has 2 species");
  expect_error(mixture(two, "", "[[0.9, 0.85], [0.85]]"), "production.r[1] has 1 entries but production.r has 2 rows");
  expect_error(mixture(two, "", "[[0.9, 1.85], [1.85, 0.8]]"), "production.r[0][1] = 1.85 is outside (0, 1]");
  expect_error(mixture(two, "", "[0.9, 0.8]"), "production.r[0] = 0.9 must be a row of numbers");
  // A matrix without species.
  expect_error("[system]\nN = 100\n[production]\nr = [[0.9]]\ntau_max = 1.0\n",
               "production.r_matrix does not apply with no system.species.name: it only has an effect when "
               "`system.species` is given");
}

TEST(SpeciesConfig, WhatCannotTakeAMixtureYetIsRefusedNamingBothKeys) {
  expect_error(mixture(two, "", "0.9", ""), "system.species is not available with system.solver = \"edmd\" yet");
  EXPECT_TRUE(errors_of(mixture(two)).empty()) << joined(errors_of(mixture(two)));
  expect_error(replaced(mixture(two), "[production]\n", "[production]\nrule = \"rough\"\nbeta = 0.5\n"),
               "production.rule = \"rough\" is not available with system.species");
  expect_error(replaced(mixture(two), "[production]\nr = 0.9\n",
                        "[production]\nrule = \"viscoelastic\"\n"
                        "viscoelastic_b = 0.1\n"),
               "production.rule = \"viscoelastic\" is not available with system.species");
  expect_error(mixture(two, "[thermostat]\nkind = \"white_noise_poisson\"\n"),
               "thermostat.kind = \"white_noise_poisson\" is not available with system.species");
  expect_error(mixture(two, "", "0.9", "solver = \"dsmc\"\nmass = 2.0\n"),
               "system.mass does not apply with system.species.name = [\"light\", \"heavy\"]");
  expect_error(mixture(two, "", "0.9", "solver = \"dsmc\"\nsigma = 2.0\n"),
               "system.sigma does not apply with system.species.name = [\"light\", \"heavy\"]");
}

TEST(SpeciesConfig, NoiseScalingIsAWhiteNoiseKey) {
  const auto c =
      test::load(mixture(two, "[thermostat]\nkind = \"white_noise\"\nnoise_scaling = \"velocity\"\n")).config;
  EXPECT_EQ(c.thermostat.noise_scaling, NoiseScaling::velocity);
  EXPECT_TRUE(c.thermostat.dt.has_value()) << "the default kick interval from the mixture's mean values";
  expect_error(mixture(two, "[thermostat]\nkind = \"white_noise\"\nnoise_scaling = \"mass\"\n"),
               "thermostat.noise_scaling = \"mass\" is not allowed");
}

}  // namespace
}  // namespace haff::md::config
