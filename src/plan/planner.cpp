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

}  // namespace uavca
