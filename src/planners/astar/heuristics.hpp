#pragma once
// The thesis's two heuristics (3.3.3), as pure functions over cells so they can be checked by
// hand. Distances are Manhattan, in cells: "every unit of the x, y difference can be treated
// as moving one grid" (3.2.1).
#include <algorithm>
#include <cstdlib>
#include <span>

#include "core/vec2.hpp"
#include "planners/astar/astar_params.hpp"
#include "planners/astar/danger_grid.hpp"
#include "planners/astar/right_of_way.hpp"
#include "world/field.hpp"

namespace uavca {

// The 8 headings of the search, clockwise from north: N, NE, E, SE, S, SW, W, NW.
[[nodiscard]] inline Cell heading_offset(int heading_index) {
  static constexpr Cell kOffsets[8] = {{0, 1},  {1, 1},   {1, 0},  {1, -1},
                                       {0, -1}, {-1, -1}, {-1, 0}, {-1, 1}};
  return kOffsets[((heading_index % 8) + 8) % 8];
}

[[nodiscard]] inline int manhattan_cells(Cell a, Cell b) {
  return std::abs(a.ix - b.ix) + std::abs(a.iy - b.iy);
}

// The direction of a move along heading `heading_index` of the grid, as a vector (not unit:
// only the signs of products with it count).
[[nodiscard]] inline Vec2 heading_direction(int heading_index) {
  const Cell off = heading_offset(heading_index);
  return {double(off.ix), double(off.iy)};
}

// The intruder-awareness sign tests of 3.2.1 turned into the factor on alpha_i and beta_i, for a
// move in direction `dir` into `node`:
// - the node lies ahead of the intruder (relative position times its velocity is negative,
//   "the UAV is in front of the intruder") and the move heads toward it: approach_gain;
// - ahead of it and heading away: retreat_gain;
// - behind it (the intruder moves away from the node): behind_gain;
// - ahead of it with the intruder on the move's right (crossing in front of it, a left turn in
//   a head-on): times right_of_way_gain, the rules of the air.
// Inline: it runs for every intruder of every node a search generates.
[[nodiscard]] inline double awareness_gain(Cell node, Vec2 dir, const IntruderAtStep& intruder,
                                           const AstarParams& params) {
  const Vec2 rel{double(intruder.cell.ix - node.ix), double(intruder.cell.iy - node.iy)};
  // Per-axis products of relative position and the intruder's velocity, summed: negative when
  // the intruder closes on the node.
  const bool node_ahead_of_intruder = dot(rel, intruder.velocity_mps) < 0.0;
  if (!node_ahead_of_intruder) return params.behind_gain;
  double gain = dot(dir, rel) > 0.0 ? params.approach_gain : params.retreat_gain;
  if (cross(dir, rel) < 0.0) gain *= params.right_of_way_gain;
  return gain;
}
[[nodiscard]] inline double awareness_gain(Cell node, int heading_index,
                                           const IntruderAtStep& intruder,
                                           const AstarParams& params) {
  return awareness_gain(node, heading_direction(heading_index), intruder, params);
}

// The flyable form's factor, where the rules of the air (planners/astar/right_of_way.hpp) set
// the side: toward an intruder it gives way to, a move that keeps it on the left (passing
// behind it, or to the right of it) costs retreat_gain and one that keeps it on the right or
// dead ahead approach_gain x right_of_way_gain, graded by the sine of the angle between the
// move and the intruder so that every turn toward the right side pays; toward one it stands on
// for, a move turned left of the plan's start heading costs approach_gain x right_of_way_gain
// and any other retreat_gain. A node behind the intruder, or an intruder owed nothing, costs
// behind_gain; toward one it only keeps clear of, the thesis's sign tests. `velocity` is the
// move's (m/s): a node counts as behind the intruder when the two are not closing there, so
// that an overtaking UAV, always behind the one it overtakes, still gives way.
[[nodiscard]] inline double duty_gain(Cell node, Vec2 velocity, double left_of_start_rad,
                                      const IntruderAtStep& intruder, Duty duty,
                                      const AstarParams& params) {
  if (duty == Duty::kKeepClear) return awareness_gain(node, velocity, intruder, params);
  if (duty == Duty::kNone) return params.behind_gain;  // not closing: nothing owed
  const Vec2 rel{double(intruder.cell.ix - node.ix), double(intruder.cell.iy - node.iy)};
  if (dot(rel, intruder.velocity_mps - velocity) >= 0.0) return params.behind_gain;
  const Vec2 dir = velocity / std::max(norm(velocity), 1e-12);
  const double wrong = params.approach_gain * params.right_of_way_gain;
  if (duty == Duty::kStandOn) {
    return left_of_start_rad > params.stand_on_left_rad ? wrong : params.retreat_gain;
  }
  const double d = norm(rel);
  // Abaft the move's beam too: the two still close (above), so this UAV is crossing ahead of
  // it or racing it, and only a turn that puts it on the left ends that.
  if (d == 0.0) return params.retreat_gain;
  const double sn = cross(dir, rel) / d;  // +1: on the left, -1: on the right
  return params.retreat_gain + (wrong - params.retreat_gain) * 0.5 * (1.0 - sn);
}

// Eq. 3.4: H = sum_i [ alpha_i (|X0-Xg| + |Y0-Yg|) + beta_i (lambda - (|Xi-X0| + |Yi-Y0|)) ],
// alpha_i = alpha * gain_i, beta_i = beta * gain_i. The proximity term is floored at zero, so
// an intruder beyond lambda adds nothing (rather than rewarding distance without bound). With
// no intruder, H is the Manhattan distance. The flyable form gives `duties`, one per intruder
// (in the order of `intruders`; empty: all kKeepClear, the thesis's), `velocity`, the move's
// (m/s), and `left_of_start_rad`, how far the node's heading is left of the plan's start:
// toward an intruder under the rules the factor scales only the proximity term.
[[nodiscard]] double conservative_heuristic(Cell node, Vec2 velocity, double left_of_start_rad,
                                            Cell goal, std::span<const IntruderAtStep> intruders,
                                            std::span<const Duty> duties,
                                            const AstarParams& params);
[[nodiscard]] inline double conservative_heuristic(Cell node, Vec2 dir, Cell goal,
                                                   std::span<const IntruderAtStep> intruders,
                                                   const AstarParams& params) {
  return conservative_heuristic(node, dir, 0.0, goal, intruders, {}, params);
}
[[nodiscard]] inline double conservative_heuristic(Cell node, int heading_index, Cell goal,
                                                   std::span<const IntruderAtStep> intruders,
                                                   const AstarParams& params) {
  return conservative_heuristic(node, heading_direction(heading_index), goal, intruders, params);
}

// Eq. 3.5 as SPEC 4 corrects it (the printed form puts the goal distance inside the negated
// sum, which would reward moving away from the goal):
// H = w [ (|X0-Xg| + |Y0-Yg|) + k (2 * fieldsize - sum_i (|Xi-X0| + |Yi-Y0|)) ], fieldsize in
// cells, w = aggressive_weight (the weight of H against G), k = aggressive_k; plus
// aggressive_tie_break for each intruder the node is ahead of with it on the move's right. Each
// distance in the sum is capped at aggressive_reach_cells (see AstarParams).
// The flyable form's rules of the air (with `duties`, as in conservative_heuristic): for each
// intruder the node is ahead of, aggressive_right_of_way_cells times how far the move keeps a
// give-way intruder to its right (0 on the left, 1 on the right, graded by the sine), or the
// whole of it for a move turned left of the start while standing on, in place of the tie-break.
[[nodiscard]] double aggressive_heuristic(Cell node, Vec2 velocity, double left_of_start_rad,
                                          Cell goal, std::span<const IntruderAtStep> intruders,
                                          std::span<const Duty> duties, int field_cells,
                                          const AstarParams& params);
[[nodiscard]] inline double aggressive_heuristic(Cell node, Vec2 dir, Cell goal,
                                                 std::span<const IntruderAtStep> intruders,
                                                 int field_cells, const AstarParams& params) {
  return aggressive_heuristic(node, dir, 0.0, goal, intruders, {}, field_cells, params);
}
[[nodiscard]] inline double aggressive_heuristic(Cell node, int heading_index, Cell goal,
                                                 std::span<const IntruderAtStep> intruders,
                                                 int field_cells, const AstarParams& params) {
  return aggressive_heuristic(node, heading_direction(heading_index), goal, intruders, field_cells,
                              params);
}

}  // namespace uavca
