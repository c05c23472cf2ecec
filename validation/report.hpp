#pragma once
// The report of a validation run, in one directory:
//   summary.json   machine-readable: run metadata, the false-alarm budget, counts, scenarios and
//                  the list `checks` (name, observable, measured, stderr, predicted, tolerance, z,
//                  status, and the details of each); regression checks are in `regression`
//   report.md      the same for people: summary table, then each scenario with its rationale,
//                  configuration, checks (estimator, prediction, model terms and sources), figures
//   report.html    self-contained: the same content with every figure embedded as a base64 PNG,
//                  no external resources (a small inline script records that the images decoded)
//   plot_data.json the figure data the C++ side computed, input of validation/plots/plot_report.py
//   figures/       <id>.png and <id>.pdf drawn by that script with matplotlib (/usr/bin/python3)

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "validation/suite.hpp"

namespace haff::validation {

struct ReportOptions {
  std::filesystem::path directory;
  std::string command_line;                 // recorded in the report
  bool plots = true;                        // run the plotting script
  std::string python = "/usr/bin/python3";  // Debian's, with matplotlib
  std::filesystem::path plot_script;        // validation/plots/plot_report.py
  std::string figure_formats = "png,pdf";   // what the script writes (the HTML embeds the PNGs)
  std::vector<Check> regression;            // compare_with_reference() results, if any
  std::string regression_reference;         // the reference file compared with
};

struct ReportFiles {
  std::filesystem::path summary, markdown, html, plot_data;
  std::vector<std::filesystem::path> figures;  // PNGs drawn
  std::string plot_error;                      // why figures are missing, if they are
};

nlohmann::json summary_json(const SuiteResult& suite, const ReportOptions& options);
ReportFiles write_report(const SuiteResult& suite, const ReportOptions& options);

// RFC 4648 base64 of bytes (for the embedded figures).
std::string base64(const std::string& bytes);

}  // namespace haff::validation
