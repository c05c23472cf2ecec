#include <pybind11/pybind11.h>

#include "haff/version.hpp"
#include "python/bindings/bindings.hpp"

PYBIND11_MODULE(_haff, m) {
  m.doc() = "haff's C++ library (md, theory, validation) for the Python package haff";
  m.attr("version") = haff::version;
  haff::python::bind_config(m);
  haff::python::bind_result(m);
  haff::python::bind_run(m);
  haff::python::bind_theory(m);
  haff::python::bind_validate(m);
}
