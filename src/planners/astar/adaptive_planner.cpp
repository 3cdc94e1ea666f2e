#include "planners/astar/adaptive_planner.hpp"

namespace uavca {

AdaptivePlanner::AdaptivePlanner(const AdaptiveParams& params)
    : threshold_(params.density_threshold_per_km2),
      aggressive_(HeuristicKind::kAggressive, params.astar),
      conservative_(HeuristicKind::kConservative, params.astar) {}

PlanResult AdaptivePlanner::plan(const PlanRequest& request) {
  // Both searches keep only their workspaces between calls, so switching loses nothing.
  return request.traffic_density_per_km2 >= threshold_ ? conservative_.plan(request)
                                                       : aggressive_.plan(request);
}

}  // namespace uavca
