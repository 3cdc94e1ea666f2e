#pragma once
// Dynamic Sparse A* Search (Szczerba, Galkowski, Glickstein and Ternullo 2000,
// doi:10.1109/7.869509; the "A*" of Holt's 2012 comparison that thesis 4.6 cites). Sparse: a
// node is where the UAV can be after a leg of the minimum length, turning at most the maximum
// angle from the previous leg, so the search never considers a path the UAV cannot fly.
// Space-time: each node carries its arrival time at constant speed, and a leg is kept only if
// the UAV stays the separation away from every intruder's constant-velocity prediction at the
// same times. Dynamic: re-planned at every decision step from fresh tracks.

#include "plan/planner.hpp"
#include "planners/dsas/dsas_params.hpp"

namespace uavca {

class DsasPlanner final : public PathPlanner {
 public:
  // Throws InputError for invalid parameters (DsasParams::validate).
  explicit DsasPlanner(const DsasParams& params);
  [[nodiscard]] PlanResult plan(const PlanRequest& request) override;
  [[nodiscard]] bool plans_independently() const override { return true; }

 private:
  DsasParams params_;
};

}  // namespace uavca
