#include "plan/planner.hpp"

namespace uavca {

std::string_view to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::kPlanned:
      return "planned";
    case PlanStatus::kKeepRoute:
      return "keep_route";
    case PlanStatus::kKeepPlan:
      return "keep_plan";
    case PlanStatus::kNoPath:
      return "no_path";
    case PlanStatus::kBudgetExhausted:
      return "budget_exhausted";
  }
  return "unknown";
}

std::string_view to_string(PlannerFamily family) {
  return family == PlannerFamily::kVelocityPolicy ? "velocity policy" : "path planner";
}

PolicyRequest policy_request(const PlanRequest& request) {
  PolicyRequest asked;
  asked.step_s = request.step_s;
  asked.own = request.own;
  asked.own_velocity_mps = request.own_velocity_mps;
  asked.spec = request.spec;
  asked.goal_m = request.goal_m;
  asked.intruders = request.intruders;
  asked.intruder_intents = request.intruder_intents;
  asked.intruder_ids = request.intruder_ids;
  asked.now_s = request.now_s;
  asked.own_id = request.own_id;
  asked.later_waypoints = request.later_waypoints;
  return asked;
}

}  // namespace uavca
