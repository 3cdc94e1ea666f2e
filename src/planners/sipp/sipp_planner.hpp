#pragma once
// `sipp`: safe interval path planning on a flyable lattice (Phillips and Likhachev, ICRA 2011,
// doi:10.1109/ICRA.2011.5980306) against the intruders' predicted swept discs. Optimal with
// respect to the predictions, in the sense of planners/sipp/sipp_search.hpp, and flyable by
// construction.
#include "plan/planner.hpp"
#include "planners/sipp/sipp_params.hpp"
#include "planners/sipp/sipp_search.hpp"

namespace uavca {

class SippPlanner final : public PathPlanner {
 public:
  explicit SippPlanner(const SippParams& params);
  [[nodiscard]] PlanResult plan(const PlanRequest& request) override;
  [[nodiscard]] bool plans_independently() const override { return true; }

 private:
  SippParams params_;
  SippSearch search_;
  std::vector<MovingObstacle> obstacles_;
  std::vector<Vec2> targets_;
};

// The query of a request, less its obstacles: the goal and the mission after it as targets.
[[nodiscard]] SippQuery sipp_query(const PlanRequest& request, std::vector<Vec2>& targets,
                                   double horizon_s, double resolution_m, int node_limit);

}  // namespace uavca
