#include "planners/astar/danger_grid.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace uavca {

DangerGrid::DangerGrid(const Field& field, std::span<const Track> intruders, double step_s,
                       const DangerRule& rule)
    : field_(field), intruders_(intruders.begin(), intruders.end()), step_s_(step_s), rule_(rule) {}

Vec2 DangerGrid::position_at(std::size_t i, int step) const {
  return intruders_[i].position_m + intruders_[i].velocity_mps * (step * step_s_);
}

void DangerGrid::extend_to(std::size_t k) const {
  for (; steps_ <= k; ++steps_) {
    const int s = int(steps_);
    for (std::size_t i = 0; i < intruders_.size(); ++i) {
      const Vec2 p = position_at(i, s);
      // Not clamped to the grid: outside the field a cell matches no node of the search.
      by_step_.push_back(
          {{int(std::floor(p.x / field_.cell_m)), int(std::floor(p.y / field_.cell_m))},
           intruders_[i].velocity_mps});
    }
  }
}

std::vector<Cell> DangerGrid::blocked_cells(int step) const {
  std::vector<Cell> cells;
  if (rule_.model == DangerModel::kSwept) {
    for (std::size_t i = 0; i < intruders_.size(); ++i) {
      const int reach = int(std::ceil(rule_.clearance_m / field_.cell_m));
      const Vec2 p = position_at(i, step);
      const Cell at = field_.cell_of(p);
      for (int dx = -reach; dx <= reach; ++dx) {
        for (int dy = -reach; dy <= reach; ++dy) {
          const Cell c{at.ix + dx, at.iy + dy};
          if (field_.in_grid(c) && distance(field_.center_of(c), p) < rule_.clearance_m) {
            cells.push_back(c);
          }
        }
      }
    }
    return cells;
  }
  const int radius = rule_.radius_cells;
  for (const auto& at : this->at(step)) {
    for (int dx = -radius; dx <= radius; ++dx) {
      for (int dy = -radius; dy <= radius; ++dy) {
        const Cell c{at.cell.ix + dx, at.cell.iy + dy};
        if (field_.in_grid(c)) cells.push_back(c);
      }
    }
  }
  return cells;
}

bool DangerGrid::move_blocked(Cell from, int step_from, Cell to, int step_to) const {
  (void)at(std::max(step_from, step_to));  // reached first, so that neither span moves after
  const auto before = at(step_from);
  const auto after = at(step_to);
  for (std::size_t i = 0; i < intruders_.size(); ++i) {
    const Cell c = after[i].cell;
    if (std::abs(c.ix - to.ix) <= rule_.radius_cells &&
        std::abs(c.iy - to.iy) <= rule_.radius_cells)
      return true;
    if (c == from && before[i].cell == to) return true;
  }
  return false;
}

bool DangerGrid::sweep_blocked(Vec2 from_m, double from_s, Vec2 to_m, double to_s) const {
  const double duration_s = to_s - from_s;
  const Track own{from_m, duration_s > 0.0 ? (to_m - from_m) / duration_s : Vec2{}};
  for (std::size_t i = 0; i < intruders_.size(); ++i) {
    const Track& t = intruders_[i];
    // Both fly straight over the move: their nearest moment is the closest approach from the
    // move's start, clamped to the move's interval.
    const Track intruder{t.position_m + t.velocity_mps * from_s, t.velocity_mps};
    const double s = std::clamp(closest_approach(own, intruder).tau_s, 0.0, duration_s);
    const Vec2 apart =
        intruder.position_m + intruder.velocity_mps * s - (own.position_m + own.velocity_mps * s);
    if (norm(apart) < rule_.clearance_m) return true;
  }
  return false;
}

}  // namespace uavca
