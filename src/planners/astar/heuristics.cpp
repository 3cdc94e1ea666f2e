#include "planners/astar/heuristics.hpp"

#include <algorithm>
#include <array>
#include <cstdlib>

namespace uavca {

Cell heading_offset(int heading_index) {
  static constexpr std::array<Cell, 8> kOffsets{
      {{0, 1}, {1, 1}, {1, 0}, {1, -1}, {0, -1}, {-1, -1}, {-1, 0}, {-1, 1}}};
  return kOffsets[std::size_t(((heading_index % 8) + 8) % 8)];
}

int manhattan_cells(Cell a, Cell b) { return std::abs(a.ix - b.ix) + std::abs(a.iy - b.iy); }

double awareness_gain(Cell node, int heading_index, const IntruderAtStep& intruder,
                      const AstarParams& params) {
  const Vec2 rel{double(intruder.cell.ix - node.ix), double(intruder.cell.iy - node.iy)};
  const Cell off = heading_offset(heading_index);
  const Vec2 dir{double(off.ix), double(off.iy)};
  // Per-axis products of relative position and the intruder's velocity, summed: negative when
  // the intruder closes on the node.
  const bool node_ahead_of_intruder = dot(rel, intruder.velocity_mps) < 0.0;
  if (!node_ahead_of_intruder) return params.behind_gain;
  double gain = dot(dir, rel) > 0.0 ? params.approach_gain : params.retreat_gain;
  if (cross(dir, rel) < 0.0) gain *= params.right_of_way_gain;
  return gain;
}

double conservative_heuristic(Cell node, int heading_index, Cell goal,
                              std::span<const IntruderAtStep> intruders,
                              const AstarParams& params) {
  const double goal_cells = manhattan_cells(node, goal);
  if (intruders.empty()) return goal_cells;
  // awareness_gain inlined over all intruders: this loop is most of a re-plan's time.
  const Cell off = heading_offset(heading_index);
  const double goal_term = params.alpha * goal_cells;
  double h = 0.0;
  for (const auto& intruder : intruders) {
    const int dx = intruder.cell.ix - node.ix;
    const int dy = intruder.cell.iy - node.iy;
    const double ahead = dx * intruder.velocity_mps.x + dy * intruder.velocity_mps.y;  // < 0
    const int toward = off.ix * dx + off.iy * dy;                                      // > 0
    const int side = off.ix * dy - off.iy * dx;  // cross(dir, rel): < 0 on the right
    double gain = toward > 0 ? params.approach_gain : params.retreat_gain;
    if (side < 0) gain *= params.right_of_way_gain;
    if (!(ahead < 0.0)) gain = params.behind_gain;
    const double proximity = std::max(0.0, params.lambda_cells - (std::abs(dx) + std::abs(dy)));
    h += gain * (goal_term + params.beta * proximity);
  }
  return h;
}

double aggressive_heuristic(Cell node, int heading_index, Cell goal,
                            std::span<const IntruderAtStep> intruders, int field_cells,
                            const AstarParams& params) {
  const double goal_cells = manhattan_cells(node, goal);
  if (intruders.empty()) return params.aggressive_weight * goal_cells;
  double spread = 0.0;
  double tie_break = 0.0;
  const Cell off = heading_offset(heading_index);
  const Vec2 dir{double(off.ix), double(off.iy)};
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
