#include "validation/figure.hpp"

#include <cmath>

namespace haff::validation {

namespace {
nlohmann::json numbers(const std::vector<double>& v) {
  nlohmann::json a = nlohmann::json::array();
  for (double x : v) a.push_back(std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr));
  return a;
}
const char* style_name(PlotStyle s) {
  switch (s) {
    case PlotStyle::points:
      return "points";
    case PlotStyle::line:
      return "line";
    case PlotStyle::dashed:
      return "dashed";
  }
  return "points";
}
}  // namespace

nlohmann::json to_json(const Figure& f) {
  nlohmann::json series = nlohmann::json::array();
  for (const auto& s : f.series)
    series.push_back({{"label", s.label},
                      {"style", style_name(s.style)},
                      {"x", numbers(s.x)},
                      {"y", numbers(s.y)},
                      {"yerr", numbers(s.yerr)}});
  return {{"id", f.id},           {"title", f.title},   {"xlabel", f.xlabel},
          {"ylabel", f.ylabel},   {"xscale", f.xscale}, {"yscale", f.yscale},
          {"caption", f.caption}, {"series", series},   {"vlines", numbers(f.vlines)}};
}

}  // namespace haff::validation
