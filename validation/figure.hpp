#pragma once
// Figure data the checks produce and the plotting script draws (validation/plots/plot_report.py):
// theory as lines, simulation as points with error bars.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace haff::validation {

enum class PlotStyle { points, line, dashed };

struct PlotSeries {
  std::string label;
  PlotStyle style = PlotStyle::points;
  std::vector<double> x, y, yerr;  // yerr: empty, or one per point (NaN: no bar)
};

struct Figure {
  std::string id;  // file name stem, unique within a report (set by the suite)
  std::string title;
  std::string xlabel, ylabel;
  std::string xscale = "linear", yscale = "linear";  // matplotlib scales: linear, log, symlog
  std::string caption;
  std::vector<PlotSeries> series;
  std::vector<double> vlines;  // vertical marker lines (e.g. an onset)
};

nlohmann::json to_json(const Figure& f);

}  // namespace haff::validation
