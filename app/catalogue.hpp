#pragma once
// The registries as data: what `uavca planners --json` and `uavca params --json` print, and what
// the Python module's planners() and params() return.
#include <nlohmann/json.hpp>

#include "run_options.hpp"

namespace uavca::app {

// Every planner of the registry: name, summary, source, family, work unit, whether it plans
// independently, colour, parameters (name, unit, range, default, doc) and aliases.
[[nodiscard]] nlohmann::json planners_json();
// The preset's simulation parameters with their values: {"preset": name, "params": [...]}.
[[nodiscard]] nlohmann::json params_json(const RunOptions& run);

}  // namespace uavca::app
