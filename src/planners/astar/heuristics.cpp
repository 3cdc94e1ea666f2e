#include "planners/astar/heuristics.hpp"

#include <algorithm>
#include <cstdlib>

namespace uavca {

double conservative_heuristic(Cell node, Vec2 dir, Cell goal,
                              std::span<const IntruderAtStep> intruders,
                              const AstarParams& params) {
  const double goal_cells = manhattan_cells(node, goal);
  if (intruders.empty()) return goal_cells;
  const double goal_term = params.alpha * goal_cells;
  double h = 0.0;
  for (const auto& intruder : intruders) {
    const double gain = awareness_gain(node, dir, intruder, params);
    const double proximity =
        std::max(0.0, params.lambda_cells - manhattan_cells(intruder.cell, node));
    h += gain * (goal_term + params.beta * proximity);
  }
  return h;
}

double aggressive_heuristic(Cell node, Vec2 dir, Cell goal,
                            std::span<const IntruderAtStep> intruders, int field_cells,
                            const AstarParams& params) {
  const double goal_cells = manhattan_cells(node, goal);
  if (intruders.empty()) return params.aggressive_weight * goal_cells;
  double spread = 0.0;
  double tie_break = 0.0;
  for (const auto& intruder : intruders) {
    spread += std::min<double>(manhattan_cells(intruder.cell, node), params.aggressive_reach_cells);
    const Vec2 rel{double(intruder.cell.ix - node.ix), double(intruder.cell.iy - node.iy)};
    if (dot(rel, intruder.velocity_mps) < 0.0 && cross(dir, rel) < 0.0) {
      tie_break += params.aggressive_tie_break;
    }
  }
  return params.aggressive_weight *
             (goal_cells + params.aggressive_k * (2.0 * field_cells - spread)) +
         tie_break;
}

}  // namespace uavca
