#pragma once
// The thesis planner (3.3; SPEC 4): space-time A* over (cell, heading, time step) with
// dangerous grids and the conservative (Eq. 3.4) or aggressive (Eq. 3.5, corrected) heuristic;
// or, with motion=flyable, the same search over moves the UAV can fly.
#include <cstdint>
#include <vector>

#include "plan/planner.hpp"
#include "planners/astar/astar_params.hpp"
#include "planners/astar/danger_grid.hpp"
#include "planners/astar/right_of_way.hpp"

namespace uavca {

class AstarPlanner final : public PathPlanner {
 public:
  AstarPlanner(HeuristicKind kind, const AstarParams& params);
  [[nodiscard]] PlanResult plan(const PlanRequest& request) override;
  [[nodiscard]] bool plans_independently() const override { return true; }

 private:
  [[nodiscard]] PlanResult plan_flyable(const PlanRequest& request, const DangerRule& rule);
  // This UAV's duty toward each intruder of the request: held for the encounter, so that an
  // overtaker drawing abeam does not turn the overtaken UAV's "stand on" into "give way".
  [[nodiscard]] std::vector<Duty> duties_of(const PlanRequest& request);

  // A duty decided at an encounter's start, and when the intruder was last in a request.
  struct HeldDuty {
    std::uint64_t intruder_id = 0;
    Duty duty = Duty::kNone;
    double seen_s = 0.0;
  };

  HeuristicKind kind_;
  AstarParams params_;
  std::vector<HeldDuty> held_;
};

}  // namespace uavca
