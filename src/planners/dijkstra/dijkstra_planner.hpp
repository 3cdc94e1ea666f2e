#pragma once
// Dijkstra's algorithm on the thesis's space-time grid (thesis 2.5.1): the A* of 3.3 with the
// zero heuristic, so that a search expands nodes in order of the length flown alone, with the
// same moves and the same dangerous grids. What the thesis's heuristics buy is the difference.
#include "plan/planner.hpp"
#include "planners/astar/astar_planner.hpp"
#include "planners/dijkstra/dijkstra_params.hpp"

namespace uavca {

class DijkstraPlanner final : public PathPlanner {
 public:
  explicit DijkstraPlanner(const DijkstraParams& params) : search_(HeuristicKind::kZero, params) {}
  [[nodiscard]] PlanResult plan(const PlanRequest& request) override {
    return search_.plan(request);
  }
  [[nodiscard]] bool plans_independently() const override { return true; }

 private:
  AstarPlanner search_;
};

}  // namespace uavca
