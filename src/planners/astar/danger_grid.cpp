#include "planners/astar/danger_grid.hpp"

#include <algorithm>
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

const std::vector<IntruderAtStep>& DangerGrid::cells_at(int step) const {
  const auto k = std::size_t(std::max(step, 0));
  while (by_step_all_.size() <= k) {
    const int s = int(by_step_all_.size());
    std::vector<IntruderAtStep> all, present;
    all.reserve(intruders_.size());
    for (std::size_t i = 0; i < intruders_.size(); ++i) {
      const Vec2 p = position_at(i, s);
      IntruderAtStep at{{-1, -1}, intruders_[i].velocity_mps};
      if (field_.contains(p)) {
        at.cell = field_.cell_of(p);
        present.push_back(at);
      }
      all.push_back(at);
    }
    by_step_all_.push_back(std::move(all));
    by_step_present_.push_back(std::move(present));
  }
  return by_step_all_[k];
}

std::span<const IntruderAtStep> DangerGrid::at(int step) const {
  cells_at(step);
  return by_step_present_[std::size_t(std::max(step, 0))];
}

std::optional<Cell> DangerGrid::cell_at(std::size_t i, int step) const {
  const Cell c = cells_at(step)[i].cell;
  if (c.ix < 0) return std::nullopt;
  return c;
}

bool DangerGrid::blocked(Cell cell, int step) const {
  for (const auto& at : this->at(step)) {
    if (std::abs(at.cell.ix - cell.ix) <= radius_cells_ &&
        std::abs(at.cell.iy - cell.iy) <= radius_cells_) {
      return true;
    }
  }
  return false;
}

bool DangerGrid::swaps(Cell from, int step_from, Cell to, int step_to) const {
  const auto& before = cells_at(step_from);
  const auto& after = cells_at(step_to);
  for (std::size_t i = 0; i < intruders_.size(); ++i) {
    if (before[i].cell.ix >= 0 && before[i].cell == to && after[i].cell == from) return true;
  }
  return false;
}

}  // namespace uavca
