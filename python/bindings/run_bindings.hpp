#pragma once
// simulate and study, as the command line runs them, with planners by name or written in Python.
#include <pybind11/pybind11.h>

namespace uavca::python {

void bind_runs(pybind11::module_& m);

}  // namespace uavca::python
