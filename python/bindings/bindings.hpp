#pragma once
// The extension module haff._haff: one function per part, each adding its classes and
// functions to the module. The pure-Python package python/haff/ wraps them (docstrings, numpy
// broadcasting, progress bars); nothing here is meant to be called by users directly.

#include <pybind11/pybind11.h>

namespace haff::python {

void bind_config(pybind11::module_& m);
void bind_result(pybind11::module_& m);
void bind_run(pybind11::module_& m);
void bind_theory(pybind11::module_& m);
void bind_validate(pybind11::module_& m);

}  // namespace haff::python
