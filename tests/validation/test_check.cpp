#include <gtest/gtest.h>

#include <cmath>

#include "validation/check.hpp"

namespace haff::validation {
namespace {

Check make(double measured, double stderr_, double predicted, double k, double model) {
  Check c;
  c.name = "t";
  c.observable = "x";
  c.measured = measured;
  c.stderr_ = stderr_;
  c.predicted = predicted;
  c.k_sigma = k;
  if (model > 0) c.model.push_back(ModelTerm{model, "test"});
  return c;
}

TEST(Check, ToleranceIsStatisticalPlusModel) {
  EXPECT_DOUBLE_EQ(make(1.0, 0.1, 1.0, 3.0, 0.05).tolerance(), 0.35);
  auto c = make(1.0, 0.1, 1.0, 3.0, 0.05);
  c.model.push_back(ModelTerm{0.01, "second"});
  EXPECT_DOUBLE_EQ(c.model_tolerance(), 0.06);
  EXPECT_DOUBLE_EQ(c.tolerance(), 0.36);
}

TEST(Check, PassAndFailFollowFromTolerance) {
  EXPECT_EQ(make(1.34, 0.1, 1.0, 3.0, 0.05).status(), Status::pass);
  EXPECT_EQ(make(1.36, 0.1, 1.0, 3.0, 0.05).status(), Status::fail);
  EXPECT_EQ(make(0.64, 0.1, 1.0, 3.0, 0.05).status(), Status::fail);
  EXPECT_DOUBLE_EQ(make(1.3, 0.1, 1.0, 3.0, 0.0).z(), 3.0000000000000004);
}

TEST(Check, ExactMeasurementUsesOnlyTheModelPart) {
  EXPECT_EQ(make(1e-10, 0.0, 0.0, std::nan(""), 1e-9).status(), Status::pass);
  EXPECT_EQ(make(2e-9, 0.0, 0.0, std::nan(""), 1e-9).status(), Status::fail);
  EXPECT_TRUE(std::isinf(make(2e-9, 0.0, 0.0, 0.0, 0.0).z()));
}

TEST(Check, WithoutAssignedKAStatisticalCheckCannotPass) {
  EXPECT_EQ(make(1.0, 0.1, 1.0, std::nan(""), 0.0).status(), Status::fail);
}

TEST(Check, KnownInapplicableTheoryIsADeviation) {
  auto c = make(5.0, 0.1, 1.0, 3.0, 0.0);
  c.expect_agreement = false;
  EXPECT_EQ(c.status(), Status::deviation);
  c.measured = std::nan("");  // a deviation without a value is still only reported
  EXPECT_EQ(c.status(), Status::deviation);
}

TEST(Check, SkippedWins) {
  auto c = skipped_check("a/b", "a", "x", "skipped: not in this build (needs solver.dsmc)");
  EXPECT_EQ(c.status(), Status::skipped);
  const auto j = to_json(c);
  EXPECT_EQ(j["status"], "skipped");
  EXPECT_TRUE(j["measured"].is_null());
  EXPECT_TRUE(j["z"].is_null());
}

TEST(Check, NonFiniteMeasurementOrErrorFails) {
  EXPECT_EQ(make(std::nan(""), 0.1, 1.0, 3.0, 0.0).status(), Status::fail);
  EXPECT_EQ(make(1.0, std::nan(""), 1.0, 3.0, 0.0).status(), Status::fail);
  EXPECT_TRUE(std::isnan(make(1.0, std::nan(""), 1.0, 3.0, 0.0).z()));
}

TEST(Check, NegativeModelTermIsRejected) {
  auto c = make(1.0, 0.1, 1.0, 3.0, 0.0);
  c.model.push_back(ModelTerm{-0.1, "wrong"});
  EXPECT_THROW((void)c.tolerance(), std::invalid_argument);
}

TEST(Check, JsonHasTheSummaryKeys) {
  const auto j = to_json(make(1.1, 0.1, 1.0, 3.0, 0.0));
  for (const char* key : {"name", "observable", "measured", "stderr", "predicted", "tolerance", "z", "status"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["status"], "pass");
  EXPECT_DOUBLE_EQ(j["tolerance"].get<double>(), 0.30000000000000004);
}

}  // namespace
}  // namespace haff::validation
