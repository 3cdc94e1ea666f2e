#include "planners/cooperative/cooperative_planner.hpp"

#include "planners/sipp/sipp_plan_path.hpp"
#include "planners/sipp/sipp_planner.hpp"

namespace uavca {

CooperativePlanner::CooperativePlanner(const CooperativeParams& params) : params_(params) {
  CooperativeParams::table().check(params_);
}

PlanResult CooperativePlanner::plan(const PlanRequest& request) {
  reservations_.clear();
  for (std::size_t i = 0; i < request.intruders.size(); ++i) {
    const bool claimed = i < request.intruder_intents.size() &&
                         request.intruder_intents[i].cooperative() &&
                         !request.intruder_intents[i].path_m.empty();
    reservations_.push_back(
        claimed
            ? MovingObstacle::claimed(request.intruder_intents[i], params_.separation_m,
                                      params_.horizon_s)
            : MovingObstacle::predicted(request.intruders[i], params_.noncooperative_separation_m,
                                        params_.horizon_s, params_.noncooperative_growth_mps));
  }
  // The claim that stands is kept while it keeps clear of every claim made since: the UAVs
  // after it in the order planned around it, so re-planning would only trade it for another.
  if (claim_clear(request.own_intent, reservations_, params_.horizon_s)) {
    PlanResult keep;
    keep.status = PlanStatus::kKeepPlan;
    return keep;
  }
  SippQuery q =
      sipp_query(request, targets_, params_.horizon_s, params_.resolution_m, params_.node_limit);
  q.obstacles = reservations_;
  return to_plan_result(search_.plan_or_relax(q, reservations_), request.goal_m);
}

}  // namespace uavca
