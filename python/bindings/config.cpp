#include "python/bindings/config.hpp"

#include <fstream>
#include <sstream>

#include <pybind11/stl.h>

#include "md/config/serialise.hpp"
#include "python/bindings/bindings.hpp"

namespace py = pybind11;

namespace haff::python {

Config::Config(std::string text, std::string source, std::vector<std::string> overrides, md::config::Loaded loaded)
    : text_(std::move(text)),
      source_(std::move(source)),
      overrides_(std::move(overrides)),
      loaded_(std::move(loaded)) {}

Config Config::from_file(const std::string& path) {
  // load_file gives the command line's messages for a missing or unreadable file.
  auto loaded = md::config::load_file(path);
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return Config(text.str(), path, {}, std::move(loaded));
}

Config Config::from_text(std::string text, std::string source) {
  auto loaded = md::config::load_string(text, source);
  return Config(std::move(text), std::move(source), {}, std::move(loaded));
}

namespace {
// overrides with key=value in place of any earlier override of key.
void replace_override(std::vector<std::string>& overrides, const std::string& key, const std::string& toml_value) {
  const std::string prefix = key + "=";
  std::erase_if(overrides, [&](const std::string& o) { return o.starts_with(prefix); });
  overrides.push_back(prefix + toml_value);
}
}  // namespace

void Config::set(const std::string& key, const std::string& toml_value) {
  replace_override(overrides_, key, toml_value);
  stale_ = true;
}

void Config::update(const std::vector<std::pair<std::string, std::string>>& values) {
  auto overrides = overrides_;
  for (const auto& [key, value] : values) replace_override(overrides, key, value);
  loaded_ = md::config::load_string(text_, source_, overrides);
  overrides_ = std::move(overrides);
  stale_ = false;
}

void Config::check() const {
  if (!stale_) return;
  loaded_ = md::config::load_string(text_, source_, overrides_);
  stale_ = false;
}

void bind_config(py::module_& m) {
  // haff.ConfigError: a ValueError whose message lists every problem, one per line, as `haff run`
  // prints them, and whose `errors` attribute holds them as a list.
  static py::exception<md::config::ConfigError> config_error(m, "ConfigError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const md::config::ConfigError& e) {
      py::object instance = py::reinterpret_borrow<py::object>(config_error.ptr())(e.what());
      instance.attr("errors") = py::cast(e.errors());
      PyErr_SetObject(config_error.ptr(), instance.ptr());
    }
  });

  py::class_<Config>(m, "Config")
      .def_static("from_file", &Config::from_file, py::arg("path"))
      .def_static("from_text", &Config::from_text, py::arg("text"), py::arg("source"))
      .def("set", &Config::set, py::arg("key"), py::arg("toml_value"))
      .def("update", &Config::update, py::arg("values"))
      .def("check", &Config::check)
      .def("toml", [](const Config& c) { return md::config::to_toml(c.resolved()); })
      .def("json", [](const Config& c) { return md::config::to_json(c.resolved(), -1); })
      .def_property_readonly("warnings", &Config::warnings)
      .def_property_readonly("source", &Config::source)
      .def_property_readonly("text", &Config::text)
      .def_property_readonly("overrides", &Config::overrides)
      .def("__copy__", [](const Config& c) { return Config(c); });
}

}  // namespace haff::python
