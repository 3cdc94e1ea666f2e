#include "planners/astar/heuristics.hpp"

#include <algorithm>
#include <cstdlib>

namespace uavca {

namespace {

// No duties given (the grid form): every intruder is only kept clear of, as the thesis has it.
Duty duty_of(std::span<const Duty> duties, std::size_t i) {
  return duties.empty() ? Duty::kKeepClear : duties[i];
}

}  // namespace

double conservative_heuristic(Cell node, Vec2 velocity, double left_of_start_rad, Cell goal,
                              std::span<const IntruderAtStep> intruders,
                              std::span<const Duty> duties, const AstarParams& params) {
  const double goal_cells = manhattan_cells(node, goal);
  if (intruders.empty()) return goal_cells;
  const double goal_term = params.alpha * goal_cells;
  double h = 0.0;
  for (std::size_t i = 0; i < intruders.size(); ++i) {
    const auto& intruder = intruders[i];
    const Duty duty = duty_of(duties, i);
    const double gain = duty_gain(node, velocity, left_of_start_rad, intruder, duty, params);
    const double proximity =
        std::max(0.0, params.lambda_cells - manhattan_cells(intruder.cell, node));
    // Toward an intruder under the rules the factor prices only the proximity, so that the goal
    // distance stays what it is and the side of passing is priced by the rules' move cost
    // (astar_planner.cpp); toward any other, Eq. 3.4 as printed.
    h += duty == Duty::kKeepClear ? gain * (goal_term + params.beta * proximity)
                                  : goal_term + gain * params.beta * proximity;
  }
  return h;
}

double aggressive_heuristic(Cell node, Vec2 velocity, double left_of_start_rad, Cell goal,
                            std::span<const IntruderAtStep> intruders, std::span<const Duty> duties,
                            int field_cells, const AstarParams& params) {
  const double goal_cells = manhattan_cells(node, goal);
  if (intruders.empty()) return params.aggressive_weight * goal_cells;
  double spread = 0.0;
  double rules = 0.0;
  for (std::size_t i = 0; i < intruders.size(); ++i) {
    const auto& intruder = intruders[i];
    spread += std::min<double>(manhattan_cells(intruder.cell, node), params.aggressive_reach_cells);
    const Vec2 rel{double(intruder.cell.ix - node.ix), double(intruder.cell.iy - node.iy)};
    const Duty duty = duty_of(duties, i);
    if (duty == Duty::kKeepClear) {  // the thesis's tie-break
      if (dot(rel, intruder.velocity_mps) < 0.0 && cross(velocity, rel) < 0.0) {
        rules += params.aggressive_tie_break;
      }
      continue;
    }
    const bool closing = dot(rel, intruder.velocity_mps - velocity) < 0.0;
    if (!closing || duty == Duty::kNone) continue;
    if (duty == Duty::kStandOn) {
      if (left_of_start_rad > params.stand_on_left_rad)
        rules += params.aggressive_right_of_way_cells;
      continue;
    }
    const double scale = norm(rel) * norm(velocity);
    if (scale == 0.0) continue;  // abaft the beam as well: still closing (duty_gain)
    const double sn = cross(velocity, rel) / scale;
    rules += params.aggressive_right_of_way_cells * 0.5 * (1.0 - sn);
  }
  return params.aggressive_weight *
             (goal_cells + params.aggressive_k * (2.0 * field_cells - spread)) +
         rules;
}

}  // namespace uavca
