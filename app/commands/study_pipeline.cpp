#include "app/commands/study_pipeline.hpp"

#include <iostream>

#include "md/config/load.hpp"
#include "md/config/schema.hpp"
#include "md/run/ensemble.hpp"
#include "md/run/job.hpp"

namespace haff::app {

std::string toml_array(const std::vector<double>& values) {
  std::string s = "[";
  for (std::size_t k = 0; k < values.size(); ++k) s += (k ? ", " : "") + md::config::format_real(values[k]);
  return s + "]";
}

md::config::RunConfig study_config(std::string_view toml, std::string_view study) {
  return md::config::load_string(toml, study).config;
}

md::io::EnsembleResults run_study(const md::config::RunConfig& config, std::int64_t threads, std::string_view command) {
  md::run::RunOptions options;
  options.threads = threads;
  options.progress = [&config, command](const md::run::EnsembleProgress& p) {
    std::cerr << "haff bench " << command << ": " << md::run::progress_text(config, p) << '\n';
  };
  return md::run::run_ensemble(config, options).results;
}

}  // namespace haff::app
