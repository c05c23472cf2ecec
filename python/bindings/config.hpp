#pragma once
// haff.Config on the C++ side: a run configuration kept as the TOML text it came from plus the
// overrides set on it, and loaded through md/config exactly as `haff run FILE --set k=v` loads
// it, so that it has the same schema, defaults and error messages as the command line. As there,
// the overrides are checked together, once: set() only records one, and the configuration is
// loaded again when it is next read (resolved()), so the order of two sets never matters.

#include <string>
#include <utility>
#include <vector>

#include "md/config/load.hpp"

namespace haff::python {

class Config {
 public:
  // The file read as `haff run FILE` reads it; throws md::config::ConfigError.
  static Config from_file(const std::string& path);
  // TOML text; `source` names it in error messages.
  static Config from_text(std::string text, std::string source);

  // Records the override of one key as `--set key=value` does (value in TOML syntax), replacing
  // an earlier override of the same key; checked with the others when the configuration is read.
  void set(const std::string& key, const std::string& toml_value);
  // Records several overrides and checks the whole configuration at once: on an error
  // (md::config::ConfigError) the configuration is unchanged.
  void update(const std::vector<std::pair<std::string, std::string>>& values);
  // Loads the configuration with its overrides now if it changed since; throws ConfigError.
  void check() const;

  [[nodiscard]] const md::config::RunConfig& resolved() const {
    check();
    return loaded_.config;
  }
  [[nodiscard]] const std::vector<std::string>& warnings() const {
    check();
    return loaded_.warnings;
  }
  [[nodiscard]] const std::string& source() const { return source_; }
  [[nodiscard]] const std::string& text() const { return text_; }
  [[nodiscard]] const std::vector<std::string>& overrides() const { return overrides_; }

 private:
  Config(std::string text, std::string source, std::vector<std::string> overrides, md::config::Loaded loaded);
  std::string text_, source_;
  std::vector<std::string> overrides_;
  mutable md::config::Loaded loaded_;
  mutable bool stale_ = false;  // overrides set since loaded_ was loaded
};

}  // namespace haff::python
