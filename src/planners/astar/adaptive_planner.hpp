#pragma once
// The thesis's own future work (chapter 5): the aggressive heuristic where the airspace is
// sparse enough for it to be reliable, the conservative one where it is not. The thesis finds
// the aggressive A* reliable below about 8 UAVs per km^2; above that it loses UAVs the
// conservative one keeps.
#include "planners/astar/adaptive_params.hpp"
#include "planners/astar/astar_planner.hpp"

namespace uavca {

class AdaptivePlanner final : public PathPlanner {
 public:
  explicit AdaptivePlanner(const AdaptiveParams& params);
  [[nodiscard]] PlanResult plan(const PlanRequest& request) override;

 private:
  double threshold_;
  AstarPlanner aggressive_;
  AstarPlanner conservative_;
};

}  // namespace uavca
