#include "planners/none/straight_planner.hpp"

namespace uavca {

PlanResult StraightPlanner::plan(const PlanRequest&) {
  PlanResult keep;
  keep.status = PlanStatus::kKeepRoute;
  return keep;
}

}  // namespace uavca
