#pragma once
// Parameters of `astar-adaptive` (planners/astar/adaptive_planner.hpp): its threshold, and the
// A* parameters both of its searches take (astar.*, planners/astar/astar_params.hpp).
#include "core/params.hpp"
#include "planners/astar/astar_params.hpp"

namespace uavca {

struct AdaptiveParams {
  // Traffic density (airborne UAVs per km^2 of the field) at and above which the conservative
  // heuristic plans.
  double density_threshold_per_km2 = 8.0;
  AstarParams astar;  // both heuristics' parameters, as the two A* planners take them

  [[nodiscard]] static const ParamTable<AdaptiveParams>& table();
};

}  // namespace uavca
