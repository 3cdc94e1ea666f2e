#pragma once
// Dangerous grids (thesis 3.3.2): the map rebuilt at each time step from the intruders'
// predicted positions (constant velocity from their last movement). Two rules, as SPEC 4 has
// them:
// - the thesis's `cell` rule: at time step k an intruder's predicted cell is blocked, and so is
//   a move that swaps cells with it. It checks a move at its arrival step only, so a diagonal
//   move (1.41 s) never sees the step it passes through, and two tracks that cross inside a
//   2 x 2 block of cells are never blocked: it is kept for the reproduction.
// - the `swept` rule: a move is blocked if, at any moment of its whole time interval, the UAV
//   would come within the clearance of an intruder's predicted position.
// The predictions of a step are computed once, the first time the search reaches that step.
#include <cstdint>
#include <span>
#include <vector>

#include "detect/cpa.hpp"
#include "planners/astar/astar_params.hpp"
#include "world/field.hpp"

namespace uavca {

struct DangerRule {
  DangerModel model = DangerModel::kCell;
  int radius_cells = 0;      // the cell rule: blocked within this Chebyshev distance of the cell
  double clearance_m = 0.0;  // the swept rule: blocked closer than this to a prediction
};

// An intruder as the search sees it at one time step.
struct IntruderAtStep {
  Cell cell;
  Vec2 velocity_mps;
};

class DangerGrid {
 public:
  DangerGrid(const Field& field, std::span<const Track> intruders, double step_s,
             const DangerRule& rule);

  // Every intruder at `step`. A cell may lie outside the grid: an intruder predicted to have
  // left the field still counts in the heuristics (were it dropped, H would fall by its whole
  // term the moment it left, and the search would be rewarded for flying loops until then).
  // The span is valid until a later step than any asked before is asked for.
  [[nodiscard]] std::span<const IntruderAtStep> at(int step) const {
    const auto k = std::size_t(step < 0 ? 0 : step);
    if (k >= steps_) extend_to(k);
    return {by_step_.data() + k * intruders_.size(), intruders_.size()};
  }
  [[nodiscard]] const DangerRule& rule() const { return rule_; }
  // The cell rule: a move from `from` (at step_from) to `to` (at step_to) is blocked when some
  // intruder is predicted within the danger radius of `to` at step_to, or makes the move the
  // other way (a swap of cells between the two steps).
  [[nodiscard]] bool move_blocked(Cell from, int step_from, Cell to, int step_to) const;
  // The swept rule: a straight move from `from_m` at `from_s` to `to_m` at `to_s` (seconds since
  // the plan began) is blocked when, at some moment of it, the UAV is closer than the clearance
  // to some intruder's predicted position.
  [[nodiscard]] bool sweep_blocked(Vec2 from_m, double from_s, Vec2 to_m, double to_s) const;
  // The blocked cells of the grid at `step`: under the cell rule each intruder's cell and its
  // danger radius; under the swept rule the cells whose centre is within the clearance of an
  // intruder's predicted position at that step (what the replay viewer draws).
  [[nodiscard]] std::vector<Cell> blocked_cells(int step) const;

 private:
  [[nodiscard]] Vec2 position_at(std::size_t intruder, int step) const;
  void extend_to(std::size_t step) const;

  Field field_;
  std::vector<Track> intruders_;
  double step_s_;
  DangerRule rule_;
  // Every intruder at each step reached so far, one step after another: one allocation that
  // grows, not one per step (those were a tenth of a re-plan's time).
  mutable std::vector<IntruderAtStep> by_step_;
  mutable std::size_t steps_ = 0;
};

}  // namespace uavca
