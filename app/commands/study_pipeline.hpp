#pragma once
// What the studies of `haff bench` (dt-study, dsmc-study) share: they describe their runs as a
// run configuration in the TOML of `haff run` (docs/config.md), so that the schema checks it and
// the ensemble driver (md/run/ensemble.hpp) runs it with the standard observers; they then read
// means and errors out of the results with the validation harness's readers and estimators
// (validation/series.hpp, validation/estimators.hpp).

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "md/config/config.hpp"
#include "md/io/results.hpp"

namespace haff::app {

// A TOML array of floats, each printed to read back as the same double.
std::string toml_array(const std::vector<double>& values);

// The configuration of `toml` (checked and resolved as `haff run` does; a bad value is reported
// naming its key), run in memory: no output file, no checkpoint.
md::config::RunConfig study_config(std::string_view toml, std::string_view study);
// Progress goes to stderr every two seconds as "haff bench <command>: ..." (md/run/job.hpp's text).
md::io::EnsembleResults run_study(const md::config::RunConfig& config, std::int64_t threads, std::string_view command);

}  // namespace haff::app
