#include "planners/astar/danger_grid.hpp"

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

std::optional<Cell> DangerGrid::cell_at(std::size_t i, int step) const {
  const Vec2 p = position_at(i, step);
  if (!field_.contains(p)) return std::nullopt;
  return field_.cell_of(p);
}

bool DangerGrid::blocked(Cell cell, int step) const {
  for (std::size_t i = 0; i < intruders_.size(); ++i) {
    const auto c = cell_at(i, step);
    if (c && std::abs(c->ix - cell.ix) <= radius_cells_ && std::abs(c->iy - cell.iy) <= radius_cells_) {
      return true;
    }
  }
  return false;
}

bool DangerGrid::swaps(Cell from, int step_from, Cell to, int step_to) const {
  for (std::size_t i = 0; i < intruders_.size(); ++i) {
    if (cell_at(i, step_from) == std::optional<Cell>(to) &&
        cell_at(i, step_to) == std::optional<Cell>(from)) {
      return true;
    }
  }
  return false;
}

}  // namespace uavca
