#include "planners/sipp/sipp_planner.hpp"

#include "planners/sipp/sipp_plan_path.hpp"

namespace uavca {

SippPlanner::SippPlanner(const SippParams& params) : params_(params) {
  SippParams::table().check(params_);
}

SippQuery sipp_query(const PlanRequest& request, std::vector<Vec2>& targets, double horizon_s,
                     double resolution_m, int node_limit) {
  targets.clear();
  targets.push_back(request.goal_m);
  targets.insert(targets.end(), request.later_waypoints.begin(), request.later_waypoints.end());
  SippQuery q;
  q.field = request.field;
  q.start = request.own;
  q.spec = request.spec;
  q.step_s = request.step_s;
  q.targets = targets;
  q.acceptance_radius_m = kAcceptanceShare * request.acceptance_radius_m;
  q.horizon_s = horizon_s;
  q.resolution_m = resolution_m;
  q.node_limit = std::size_t(node_limit);
  return q;
}

PlanResult SippPlanner::plan(const PlanRequest& request) {
  obstacles_.clear();
  for (const Track& t : request.intruders) {
    obstacles_.push_back(
        MovingObstacle::predicted(t, params_.separation_m, params_.horizon_s, params_.growth_mps));
  }
  SippQuery q =
      sipp_query(request, targets_, params_.horizon_s, params_.resolution_m, params_.node_limit);
  q.obstacles = obstacles_;
  return to_plan_result(search_.plan_or_relax(q, obstacles_), request.goal_m);
}

}  // namespace uavca
