#pragma once
// Every UAV's flown trajectory, tick by tick, and the plans it was handed: what the trace file
// (docs/trace-format.md), the plots and the replay viewer read.
#include <cstddef>
#include <string_view>
#include <vector>

#include "core/vec2.hpp"
#include "plan/planner.hpp"
#include "world/field.hpp"

namespace uavca {

enum class UavPhase { kCruise, kAvoiding, kCrashed, kDone };
[[nodiscard]] std::string_view to_string(UavPhase phase);

struct TraceSample {
  double time_s = 0.0;
  Vec2 position_m;
  double heading_rad = 0.0;
  UavPhase phase = UavPhase::kCruise;
};

struct TracePlan {
  double time_s = 0.0;
  std::size_t uav = 0;
  PlanStatus status = PlanStatus::kPlanned;  // a fallback's partial path is recorded too
  std::vector<Vec2> path_m;  // from the UAV's position at time_s to its goal (or as far as it got)
  // The planner's dangerous grids, decision step by decision step from time_s (grid planners).
  CellsByStep dangerous_cells_by_step;
};

// The conflict metric as the simulator counted it at one decision step: a viewer that
// recounted from the trace's millimetre-rounded positions would disagree on pairs that were
// within a millimetre of the conflict distance.
struct TraceConflicts {
  double time_s = 0.0;
  int pairs = 0;
};

// One time a planner was asked, whatever it answered: what the checker counts planner_calls and
// fallbacks from (plans holds only the answers that carried a path).
struct TraceCall {
  double time_s = 0.0;
  std::size_t uav = 0;
  PlanStatus status = PlanStatus::kPlanned;
};

struct Trace {
  double tick_s = 0.1;
  std::vector<std::vector<TraceSample>> samples;  // per UAV, in scenario order
  std::vector<TracePlan> plans;
  std::vector<TraceCall> calls;
  std::vector<TraceConflicts> conflicts;  // decision steps with at least one pair in conflict
};

}  // namespace uavca
