#include "planners/none/straight_planner.hpp"

namespace uavca {

PlanResult StraightPlanner::plan(const PlanRequest&) { return {PlanStatus::kKeepRoute, {}, 0}; }

}  // namespace uavca
