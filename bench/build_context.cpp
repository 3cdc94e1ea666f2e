// Which build the numbers come from, in every benchmark's context header (and its JSON): the
// build type and whether link-time optimisation was on, which moves an A* re-plan by about 20 %.
#include <benchmark/benchmark.h>

namespace {

const bool registered = [] {
  benchmark::AddCustomContext("uavca_build", UAVCA_BUILD_TYPE);
  benchmark::AddCustomContext("uavca_lto", UAVCA_LTO ? "on" : "off");
  return true;
}();

}  // namespace
