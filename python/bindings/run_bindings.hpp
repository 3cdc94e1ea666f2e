#pragma once
// simulate and study, as the command line runs them, with planners by name or written in Python.
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "core/params.hpp"
#include "plan/planner.hpp"
#include "run_options.hpp"
#include "sim/preset.hpp"
#include "world/scenario.hpp"

namespace uavca::python {

// --preset and --set as the command line takes them.
[[nodiscard]] app::RunOptions run_options(const std::string& preset,
                                          const std::vector<std::string>& sets);

// A planner by its registered name, configured as `simulate --planner` configures it (the
// preset's defaults, then the overrides), or one written in Python.
struct FlownPlanner {
  std::string name;
  PlannerFactory make;
};
[[nodiscard]] FlownPlanner flown_planner(pybind11::handle planner,
                                         const std::vector<ParamOverride>& overrides,
                                         const Preset& preset);

// The scenario as `uavca simulate` flies it: a world value set over the preset is flown over the
// scenario's, and `preset.world` is made to say what is flown; what the command line would say
// of it is added to `notes`.
[[nodiscard]] Scenario flown_scenario(const Scenario& scenario, Preset& preset,
                                      const std::string& source, std::vector<std::string>& notes);

void bind_runs(pybind11::module_& m);

}  // namespace uavca::python
