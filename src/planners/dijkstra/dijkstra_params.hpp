#pragma once
// Parameters of `dijkstra`: the thesis A*'s search and dangerous grids, without a heuristic, so
// none of the heuristics' weights; each key prefixed with the planner's name, so that a study
// can set Dijkstra's budget apart from A*'s.
#include "core/params.hpp"
#include "planners/astar/astar_params.hpp"

namespace uavca {

struct DijkstraParams : AstarParams {
  [[nodiscard]] static const ParamTable<DijkstraParams>& table();
};

}  // namespace uavca
