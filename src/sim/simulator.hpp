#pragma once
// A whole run: the World (sim/world.hpp) stepped from its scenario until every UAV has finished
// or crashed, or the time is up.
#include <cstddef>

#include "plan/planner.hpp"
#include "sim/preset.hpp"
#include "sim/world.hpp"
#include "world/scenario.hpp"

namespace uavca {

// Refuses a run that would exhaust the machine (core/limits.hpp): too many UAVs, a field of too
// many cells, too long a run, too large a trace. simulate() checks this before it allocates.
void check_run_limits(std::size_t uavs, const Field& field, const SimParams& sim, bool tracing);

[[nodiscard]] RunOutput simulate(const Scenario& scenario, const Preset& preset,
                                 const PlannerFactory& make_planner, const SimOptions& options);

}  // namespace uavca
