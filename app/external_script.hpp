#pragma once
// The figures are drawn by Python scripts of the source tree, run with Debian's python (where
// python3-matplotlib is): /usr/bin/python3, or $UAVCA_PYTHON.
#include <string>
#include <vector>

namespace uavca::app {

// Runs `script` (or $env_override) with `args`, no shell involved; returns its exit status
// (0, 2 for bad input, 1 otherwise). InputError when the script or python is missing.
int run_python_script(const std::string& script, const char* env_override,
                      const std::vector<std::string>& args);

}  // namespace uavca::app
