#pragma once
// The simulation loop. Every decision step (1 s) each UAV's detector looks at one snapshot of
// the airspace and, while avoiding, its planner is asked for a path; then every tick (0.1 s)
// all UAVs fly from the same old state, and only then are crashes and waypoints checked (the
// two phases of RVO2's doStep). The simulator knows planners only through PathPlanner.
#include <optional>
#include <string>

#include "plan/planner.hpp"
#include "sim/metrics.hpp"
#include "sim/preset.hpp"
#include "sim/trace.hpp"
#include "world/scenario.hpp"

namespace uavca {

struct SimOptions {
  std::string planner_name;
  bool record_trace = false;
  // Threads on which the re-plans of a decision step are asked at once, when the planner plans
  // independently (PathPlanner::plans_independently): the metrics are the same whatever the
  // count, but for the planning times. 1 for studies, whose runs are already parallel.
  int planning_threads = 1;
};

struct RunOutput {
  RunMetrics metrics;
  std::optional<Trace> trace;
};

// Refuses a run that would exhaust the machine (core/limits.hpp): too many UAVs, a field of too
// many cells, too long a run, too large a trace. simulate() checks this before it allocates.
void check_run_limits(std::size_t uavs, const Field& field, const SimParams& sim, bool tracing);

[[nodiscard]] RunOutput simulate(const Scenario& scenario, const Preset& preset,
                                 const PlannerFactory& make_planner, const SimOptions& options);

}  // namespace uavca
