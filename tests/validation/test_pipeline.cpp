// The whole harness on the real scenario files: suite, report, regression reference, with the
// synthetic simulator (and with this build's EDMD simulator, which cannot run yet).
#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <fstream>
#include <set>

#include <unistd.h>

#include "validation/reference.hpp"
#include "validation/report.hpp"
#include "validation/suite.hpp"
#include "validation/synthetic.hpp"

namespace haff::validation {
namespace {

const std::filesystem::path scenario_dir = std::filesystem::path(HAFF_SOURCE_DIR) / "validation" / "scenarios";

std::filesystem::path scratch(const std::string& name) {
  auto p = std::filesystem::temp_directory_path() / ("haff-validation-test-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(p);
  return p;
}

SuiteOptions subset() {
  SuiteOptions o;
  o.tier = Tier::quick;
  o.only = {"free_cooling_3d", "elastic_equilibrium_3d[phi=0.1]", "heated_steady_state[r=0.90]", "dsmc_maxwell_model",
            "free_cooling_3d_clustering"};
  return o;
}

TEST(Pipeline, SyntheticDataPassEveryCheckAndSkipsWhatTheBuildLacks) {
  const auto scenarios = load_scenarios(scenario_dir);
  const auto suite = run_suite(scenarios, synthetic_simulator(), subset());
  EXPECT_TRUE(suite.synthetic);
  EXPECT_FALSE(suite.failed());
  const auto counts = suite.counts();
  EXPECT_GT(counts.at(Status::pass), 15u);
  EXPECT_GE(counts.at(Status::deviation), 4u);  // the clustering box and the mean VACF rates
  EXPECT_GT(counts.at(Status::skipped), 0u);    // DSMC
  for (const auto& c : suite.checks) {
    if (c.status() == Status::fail) {
      ADD_FAILURE() << c.name << ": " << c.note << " z = " << c.z();
    }
    if (c.name.rfind("dsmc", 0) == 0) {
      EXPECT_EQ(c.status(), Status::skipped);
      EXPECT_NE(c.note.find("not in this build"), std::string::npos);
      EXPECT_NE(c.note.find("solver.dsmc"), std::string::npos);
    }
  }
  EXPECT_EQ(suite.tolerances.suite_false_alarm, default_suite_false_alarm);
}

TEST(Pipeline, AnInjectedErrorFailsTheSuite) {
  const auto scenarios = load_scenarios(scenario_dir);
  SyntheticOptions o;
  o.vacf_rate_bias = 0.3;
  auto opts = subset();
  opts.only = {"free_cooling_3d"};
  const auto suite = run_suite(scenarios, synthetic_simulator(o), opts);
  EXPECT_TRUE(suite.failed());
  bool vacf_failed = false;
  for (const auto& c : suite.checks)
    if (c.name == "free_cooling_3d/vacf_initial_rate") {
      vacf_failed = c.status() == Status::fail;
    }
  EXPECT_TRUE(vacf_failed);
}

TEST(Pipeline, ThisBuildsSimulatorRunsEveryScenarioAndALackingOneSkips) {
  // Running the scenarios is the quick tier's job (ctest label validation); here only the
  // capability test: this build's simulator (EDMD and DSMC) lacks nothing any scenario requires,
  // and the same simulator without solver.dsmc skips the DSMC scenarios, saying so.
  auto sim = solver_simulator();
  ASSERT_TRUE(sim.simulate);
  std::vector<std::string> dsmc;
  for (const auto& s : load_scenarios(scenario_dir)) {
    EXPECT_TRUE(sim.missing(s.requires_).empty()) << s.name;
    if (std::find(s.requires_.begin(), s.requires_.end(), capability::dsmc) != s.requires_.end())
      dsmc.push_back(s.name);
  }
  ASSERT_FALSE(dsmc.empty());
  sim.capabilities.erase(capability::dsmc);
  auto opts = subset();
  opts.only = dsmc;
  const auto suite = run_suite(load_scenarios(scenario_dir), sim, opts);
  EXPECT_FALSE(suite.failed());
  ASSERT_FALSE(suite.checks.empty());
  for (const auto& c : suite.checks) {
    EXPECT_EQ(c.status(), Status::skipped) << c.name;
    EXPECT_EQ(c.note.rfind("skipped: not in this build", 0), 0u) << c.note;
  }
}

TEST(Pipeline, ReportFilesAndSummaryKeys) {
  const auto scenarios = load_scenarios(scenario_dir);
  auto opts = subset();
  opts.only = {"free_cooling_3d", "dsmc_maxwell_model"};
  const auto suite = run_suite(scenarios, synthetic_simulator(), opts);
  ReportOptions ro;
  ro.directory = scratch("report");
  ro.command_line = "test";
  ro.plots = false;
  const auto files = write_report(suite, ro);
  for (const auto& f : {files.summary, files.markdown, files.html, files.plot_data})
    EXPECT_TRUE(std::filesystem::exists(f));
  std::ifstream in(files.summary);
  const auto j = nlohmann::json::parse(in);
  // `checks`: exactly the eight summary keys, status pass, fail or deviation; the details in a
  // parallel list, the checks this build cannot run in `skipped`.
  ASSERT_TRUE(j["checks"].is_array());
  ASSERT_FALSE(j["checks"].empty());
  const std::set<std::string> keys{"name", "observable", "measured", "stderr", "predicted", "tolerance", "z", "status"};
  for (const auto& c : j["checks"]) {
    std::set<std::string> have;
    for (const auto& [k, value] : c.items()) have.insert(k);
    EXPECT_EQ(have, keys);
    const auto status = c["status"].get<std::string>();
    EXPECT_TRUE(status == "pass" || status == "fail" || status == "deviation") << status;
  }
  ASSERT_EQ(j["details"].size(), j["checks"].size());
  for (std::size_t i = 0; i < j["checks"].size(); ++i) EXPECT_EQ(j["details"][i]["name"], j["checks"][i]["name"]);
  ASSERT_TRUE(j["skipped"].is_array());
  for (const auto& c : j["skipped"]) EXPECT_FALSE(c["note"].get<std::string>().empty());
  EXPECT_TRUE(j["synthetic"].get<bool>());
  EXPECT_FALSE(j["failed"].get<bool>());
  // The HTML is self-contained: no external resource of any kind.
  std::ifstream h(files.html);
  const std::string html((std::istreambuf_iterator<char>(h)), std::istreambuf_iterator<char>());
  for (const char* bad : {"http://", "https://", "src=\"/", "href=\"http", "<link", "@import"})
    EXPECT_EQ(html.find(bad), std::string::npos) << bad;
  EXPECT_NE(html.find("SYNTHETIC DATA"), std::string::npos);
  std::filesystem::remove_all(ro.directory);
}

// References: written from one fixed-seed ensemble, compared with an independent one (another
// salt) they agree; with an injected drift they do not. Synthetic references need the explicit
// permission that real ones never get.
TEST(Pipeline, RegressionAgainstAReference) {
  const auto scenarios = load_scenarios(scenario_dir);
  auto opts = subset();
  opts.only = {"free_cooling_3d", "elastic_equilibrium_3d[phi=0.1]"};
  SyntheticOptions a, b;
  b.salt = 77;
  const auto ref_suite = run_suite(scenarios, synthetic_simulator(a), opts);
  EXPECT_THROW(make_reference(ref_suite, "test"), std::invalid_argument);
  const auto ref = make_reference(ref_suite, "test", /*allow_synthetic=*/true);
  ASSERT_GT(ref.entries.size(), 10u);
  const auto file = scratch("reference") / "quick.json";
  write_reference(ref, file);
  const auto back = read_reference(file);
  ASSERT_EQ(back.entries.size(), ref.entries.size());
  EXPECT_EQ(back.entries[3].measured, ref.entries[3].measured);
  EXPECT_EQ(back.command, "test");

  // The same seeds reproduce the reference exactly.
  for (const auto& c :
       compare_with_reference(measurements_of(run_suite(scenarios, synthetic_simulator(a), opts)), back, 0.01)) {
    EXPECT_EQ(c.status(), Status::pass) << c.name;
    EXPECT_EQ(c.measured, c.predicted) << c.name;
  }
  // Independent draws agree within the combined error.
  for (const auto& c :
       compare_with_reference(measurements_of(run_suite(scenarios, synthetic_simulator(b), opts)), back, 0.01))
    EXPECT_EQ(c.status(), Status::pass) << c.name << " z = " << c.z();
  // A drift of the cooling rate is caught.
  b.cooling_rate_bias = 0.03;
  bool caught = false;
  for (const auto& c :
       compare_with_reference(measurements_of(run_suite(scenarios, synthetic_simulator(b), opts)), back, 0.01))
    if (c.name == "regression/free_cooling_3d/haff_rate_tau") {
      caught = c.status() == Status::fail;
    }
  EXPECT_TRUE(caught);
  // A check the reference has but the run lacks fails; one the run skipped is skipped.
  std::vector<ReferenceEntry> partial{ReferenceEntry{back.entries[0].name, "", 0, 0, 0, true}};
  const auto cmp = compare_with_reference(partial, back, 0.01);
  EXPECT_EQ(cmp[0].status(), Status::skipped);
  EXPECT_EQ(cmp[1].status(), Status::fail);
  std::filesystem::remove_all(file.parent_path());
}

// The H5MD route: results saved by the harness (haff run's layout) and evaluated again through
// io::read_run give the same measurements; a file from another configuration is refused.
TEST(Pipeline, StoredResultsGiveTheSameMeasurements) {
  const auto scenarios = load_scenarios(scenario_dir);
  auto opts = subset();
  opts.only = {"free_cooling_3d"};
  opts.results_directory = scratch("stored");
  opts.save_results = true;
  const auto first = run_suite(scenarios, synthetic_simulator(), opts);
  ASSERT_TRUE(std::filesystem::exists(opts.results_directory / "free_cooling_3d.h5"));
  opts.save_results = false;
  const auto stored = stored_results_simulator(opts.results_directory.string(), {capability::edmd});
  const auto second = run_suite(scenarios, stored, opts);
  ASSERT_EQ(first.checks.size(), second.checks.size());
  for (std::size_t i = 0; i < first.checks.size(); ++i) {
    EXPECT_EQ(first.checks[i].name, second.checks[i].name);
    if (std::isfinite(first.checks[i].measured)) {
      EXPECT_EQ(first.checks[i].measured, second.checks[i].measured);
    }
  }
  opts.extra_overrides = {"system.seed=2"};
  const auto other = run_suite(scenarios, stored, opts);
  EXPECT_TRUE(other.failed());
  EXPECT_NE(other.variants.at(0).note.find("another configuration"), std::string::npos) << other.variants.at(0).note;
  std::filesystem::remove_all(opts.results_directory);
}

TEST(Pipeline, ANameThatSelectsNothingIsAnError) {
  auto opts = subset();
  opts.only = {"free_cooling_3D"};
  EXPECT_THROW(run_suite(load_scenarios(scenario_dir), synthetic_simulator(), opts), ScenarioError);
}

TEST(Pipeline, Base64) {
  EXPECT_EQ(base64(""), "");
  EXPECT_EQ(base64("f"), "Zg==");
  EXPECT_EQ(base64("fo"), "Zm8=");
  EXPECT_EQ(base64("foo"), "Zm9v");
  EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
}

}  // namespace
}  // namespace haff::validation
