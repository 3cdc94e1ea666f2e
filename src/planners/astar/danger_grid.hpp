#pragma once
// Dangerous grids (thesis 3.3.2): the map rebuilt at each time step from the intruders'
// predicted positions (constant velocity from their last movement). At time step k an
// intruder's predicted cell is blocked, and so is a move that swaps cells with it. The
// predictions of a step are computed once, the first time the search reaches that step.
#include <cstdint>
#include <span>
#include <vector>

#include "detect/cpa.hpp"
#include "world/field.hpp"

namespace uavca {

// An intruder as the search sees it at one time step.
struct IntruderAtStep {
  Cell cell;
  Vec2 velocity_mps;
};

class DangerGrid {
 public:
  DangerGrid(const Field& field, std::span<const Track> intruders, double step_s, int radius_cells);

  // Every intruder at `step`. A cell may lie outside the grid: an intruder predicted to have
  // left the field still counts in the heuristics (were it dropped, H would fall by its whole
  // term the moment it left, and the search would be rewarded for flying loops until then).
  // The span is valid until a later step than any asked before is asked for.
  [[nodiscard]] std::span<const IntruderAtStep> at(int step) const {
    const auto k = std::size_t(step < 0 ? 0 : step);
    if (k >= steps_) extend_to(k);
    return {by_step_.data() + k * intruders_.size(), intruders_.size()};
  }
  // A move from `from` (at step_from) to `to` (at step_to) is blocked when some intruder is
  // predicted within the danger radius of `to` at step_to, or makes the move the other way
  // (a swap of cells between the two steps).
  [[nodiscard]] bool move_blocked(Cell from, int step_from, Cell to, int step_to) const;
  // The blocked cells of the grid at `step` (each intruder's cell and its danger radius).
  [[nodiscard]] std::vector<Cell> blocked_cells(int step) const;

 private:
  [[nodiscard]] Vec2 position_at(std::size_t intruder, int step) const;
  void extend_to(std::size_t step) const;

  Field field_;
  std::vector<Track> intruders_;
  double step_s_;
  int radius_cells_;
  // Every intruder at each step reached so far, one step after another: one allocation that
  // grows, not one per step (those were a tenth of a re-plan's time).
  mutable std::vector<IntruderAtStep> by_step_;
  mutable std::size_t steps_ = 0;
};

}  // namespace uavca
