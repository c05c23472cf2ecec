#include "validation/check.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace haff::validation {

namespace {
nlohmann::json number(double x) {
  return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
}
}  // namespace

double Check::model_tolerance() const {
  double sum = 0.0;
  for (const auto& term : model) {
    if (!(term.value >= 0.0))
      throw std::invalid_argument("check '" + name + "': model term '" + term.source + "' must be >= 0");
    sum += term.value;
  }
  return sum;
}

double Check::tolerance() const {
  if (stderr_ < 0.0) throw std::invalid_argument("check '" + name + "': stderr must be >= 0");
  if (std::isnan(stderr_)) return std::numeric_limits<double>::quiet_NaN();  // unknown: cannot pass
  const double model_part = model_tolerance();
  if (stderr_ == 0.0) return model_part;  // an exact measurement: only the model part
  return k_sigma * stderr_ + model_part;
}

double Check::z() const {
  const double diff = measured - predicted;
  if (std::isnan(diff) || std::isnan(stderr_)) return std::numeric_limits<double>::quiet_NaN();
  if (stderr_ > 0.0) return diff / stderr_;
  if (diff == 0.0) return 0.0;
  return std::copysign(std::numeric_limits<double>::infinity(), diff);
}

Status Check::status() const {
  if (skipped) return Status::skipped;
  if (!expect_agreement) return Status::deviation;
  if (!std::isfinite(measured) || !std::isfinite(predicted) || !std::isfinite(stderr_)) return Status::fail;
  const double tol = tolerance();
  if (!std::isfinite(tol)) return Status::fail;
  return std::abs(measured - predicted) <= tol ? Status::pass : Status::fail;
}

const char* to_string(Status s) {
  switch (s) {
    case Status::pass:
      return "pass";
    case Status::fail:
      return "fail";
    case Status::deviation:
      return "deviation";
    case Status::skipped:
      return "skipped";
  }
  return "unknown";
}

const char* to_string(Distribution d) {
  switch (d) {
    case Distribution::normal:
      return "normal";
    case Distribution::student_t:
      return "student_t";
    case Distribution::chi_squared:
      return "chi_squared";
  }
  return "unknown";
}

nlohmann::json to_json(const Check& c) {
  nlohmann::json model = nlohmann::json::array();
  for (const auto& term : c.model) model.push_back({{"value", number(term.value)}, {"source", term.source}});
  const bool evaluated = !c.skipped;
  double tolerance = std::numeric_limits<double>::quiet_NaN();
  if (evaluated && c.expect_agreement) tolerance = c.tolerance();
  return {{"name", c.name},
          {"observable", c.observable},
          {"measured", evaluated ? number(c.measured) : nullptr},
          {"stderr", evaluated ? number(c.stderr_) : nullptr},
          {"predicted", number(c.predicted)},
          {"tolerance", number(tolerance)},
          {"z", evaluated ? number(c.z()) : nullptr},
          {"status", to_string(c.status())},
          {"scenario", c.scenario},
          {"estimator", c.estimator},
          {"prediction", c.prediction},
          {"distribution", to_string(c.distribution)},
          {"dof", number(c.dof)},
          {"k", number(c.k_sigma)},
          {"false_alarm", number(c.false_alarm)},
          {"model_tolerance", evaluated ? number(c.model_tolerance()) : nullptr},
          {"model", model},
          {"expect_agreement", c.expect_agreement},
          {"note", c.note}};
}

nlohmann::json summary_entry(const Check& c) {
  const auto full = to_json(c);
  nlohmann::json out;
  for (const char* key : {"name", "observable", "measured", "stderr", "predicted", "tolerance", "z", "status"})
    out[key] = full.at(key);
  return out;
}

nlohmann::json details_entry(const Check& c) {
  auto full = to_json(c);
  for (const char* key : {"observable", "measured", "stderr", "predicted", "tolerance", "z", "status"}) full.erase(key);
  return full;
}

Check skipped_check(std::string name, std::string scenario, std::string observable, std::string reason) {
  Check c;
  c.name = std::move(name);
  c.scenario = std::move(scenario);
  c.observable = std::move(observable);
  c.skipped = true;
  c.note = std::move(reason);
  return c;
}

}  // namespace haff::validation
