#pragma once
// haff.Config on the C++ side: a run configuration kept as the TOML text it came from plus the
// overrides set on it, and loaded through md/config exactly as `haff run FILE --set k=v` loads
// it, so that it has the same schema, defaults and error messages as the command line.

#include <string>
#include <vector>

#include "md/config/load.hpp"

namespace haff::python {

class Config {
 public:
  // The file read as `haff run FILE` reads it; throws md::config::ConfigError.
  static Config from_file(const std::string& path);
  // TOML text; `source` names it in error messages.
  static Config from_text(std::string text, std::string source);

  // Overrides one key as `--set key=value` does (value in TOML syntax). On an error the
  // configuration is unchanged.
  void set(const std::string& key, const std::string& toml_value);

  [[nodiscard]] const md::config::RunConfig& resolved() const { return loaded_.config; }
  [[nodiscard]] const std::vector<std::string>& warnings() const { return loaded_.warnings; }
  [[nodiscard]] const std::string& source() const { return source_; }
  [[nodiscard]] const std::string& text() const { return text_; }
  [[nodiscard]] const std::vector<std::string>& overrides() const { return overrides_; }

 private:
  Config(std::string text, std::string source, std::vector<std::string> overrides, md::config::Loaded loaded);
  std::string text_, source_;
  std::vector<std::string> overrides_;
  md::config::Loaded loaded_;
};

}  // namespace haff::python
