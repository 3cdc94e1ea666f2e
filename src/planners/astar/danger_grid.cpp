#include "planners/astar/danger_grid.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace uavca {

DangerGrid::DangerGrid(const Field& field, std::span<const Track> intruders, double step_s,
                       int radius_cells)
    : field_(field),
      intruders_(intruders.begin(), intruders.end()),
      step_s_(step_s),
      radius_cells_(radius_cells) {}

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
  for (const auto& at : this->at(step)) {
    for (int dx = -radius_cells_; dx <= radius_cells_; ++dx) {
      for (int dy = -radius_cells_; dy <= radius_cells_; ++dy) {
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
    if (std::abs(c.ix - to.ix) <= radius_cells_ && std::abs(c.iy - to.iy) <= radius_cells_)
      return true;
    if (c == from && before[i].cell == to) return true;
  }
  return false;
}

}  // namespace uavca
