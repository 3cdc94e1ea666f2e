#pragma once
// The thesis planner (3.3; SPEC 4): space-time A* over (cell, heading, time step) with
// dangerous grids and the conservative (Eq. 3.4) or aggressive (Eq. 3.5, corrected) heuristic;
// or, with motion=flyable, the same search over moves the UAV can fly.
#include "plan/planner.hpp"
#include "planners/astar/astar_params.hpp"
#include "planners/astar/danger_grid.hpp"

namespace uavca {

class AstarPlanner final : public PathPlanner {
 public:
  AstarPlanner(HeuristicKind kind, const AstarParams& params);
  [[nodiscard]] PlanResult plan(const PlanRequest& request) override;
  [[nodiscard]] bool plans_independently() const override { return true; }

 private:
  [[nodiscard]] PlanResult plan_flyable(const PlanRequest& request, const DangerGrid& danger) const;

  HeuristicKind kind_;
  AstarParams params_;
};

}  // namespace uavca
