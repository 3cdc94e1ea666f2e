#pragma once
// The baseline `none`: no avoidance, every UAV flies straight to its waypoints. Every result is
// judged against it (SPEC 6).
#include "plan/planner.hpp"

namespace uavca {

class StraightPlanner final : public PathPlanner {
 public:
  [[nodiscard]] PlanResult plan(const PlanRequest& request) override;
  [[nodiscard]] bool plans_independently() const override { return true; }
};

}  // namespace uavca
