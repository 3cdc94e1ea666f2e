#pragma once
// A uniform grid over the field of the obstacles' segments, each in every cell that its swept
// box, grown by its radius and by `reach_m`, touches: a move that starts in a cell and is
// shorter than `reach_m` can only come near the segments of that cell. A search asks about
// thousands of moves against a few dozen claims of some forty segments each; the grid turns each
// question from all of them into the handful nearby.
//
// The grid covers only the cells the segments touch (their bounding rectangle of cells), not
// the whole field: a search is asked about a few hundred metres around its UAV, and a field of
// 20 km would otherwise cost 640,000 cells at every re-plan. A point outside that rectangle has
// no segment near it. Cells are those of a field-wide grid (positions outside the field count
// in its edge cells), so what near() answers does not depend on the rectangle.
#include <cstdint>
#include <span>
#include <vector>

#include "planners/sipp/moving_obstacle.hpp"

namespace uavca {

struct SegmentRef {
  std::uint32_t obstacle = 0;
  std::uint32_t segment = 0;
};

class ObstacleIndex {
 public:
  void build(std::span<const MovingObstacle> obstacles, double field_m, double reach_m);
  [[nodiscard]] std::span<const SegmentRef> near(Vec2 p) const;

 private:
  [[nodiscard]] int cell(double v) const;  // in the field-wide grid, clamped to it

  double cell_m_ = 25.0;
  int cells_ = 1;  // per side of the field-wide grid
  // The rectangle of cells held: x in [x0_, x0_ + nx_), y in [y0_, y0_ + ny_).
  int x0_ = 0, y0_ = 0, nx_ = 0, ny_ = 0;
  std::vector<std::uint32_t> start_;  // per cell of the rectangle, into refs_ (compressed rows)
  std::vector<SegmentRef> refs_;
};

}  // namespace uavca
