#pragma once
// Guidance: the heading a UAV asks of its autopilot. The kinematics then turn toward it within
// the turn-rate limit, so guidance can never make a UAV fly what it cannot.
#include <cstddef>
#include <span>
#include <vector>

#include "plan/velocity_policy.hpp"
#include "world/field.hpp"
#include "world/kinematics.hpp"

namespace uavca {

[[nodiscard]] double heading_to(const Pose& pose, Vec2 target);

// Pure pursuit along a polyline: aim at the point `lookahead_m` ahead of the UAV's projection
// on the path. `progress` (the segment the UAV is on) only moves forward.
class PathPursuit {
 public:
  PathPursuit() = default;
  // `path` starts where the UAV is when the plan is handed over.
  explicit PathPursuit(std::vector<Vec2> path) : path_(std::move(path)) {}

  [[nodiscard]] bool empty() const { return path_.size() < 2; }
  [[nodiscard]] double command(const Pose& pose, double lookahead_m);
  // The points of the path still ahead of the UAV: the ends of its current segment and after.
  [[nodiscard]] std::span<const Vec2> ahead() const {
    if (empty()) return {};
    return std::span<const Vec2>(path_).subspan(progress_ + 1);
  }

 private:
  std::vector<Vec2> path_;
  std::size_t progress_ = 0;
};

// The path that flies a velocity policy's command (plan/velocity_policy.hpp) from `own` at
// `speed_mps`, for PathPursuit (after the UAV's position), ending at the goal:
// - kToGoal: the goal alone;
// - kHeading: a point at every decision step of the hold along the heading, then the goal (the
//   pursuit turns the UAV onto the line within its turn rate);
// - kTurn: the arc the kinematics fly at that rate from the UAV's pose, two chords a decision
//   step (a straight one, at rate 0, is one chord), then the goal.
[[nodiscard]] std::vector<Vec2> command_path(const VelocityCommand& command, const Pose& own,
                                             double speed_mps, double step_s, Vec2 goal_m);

// Keeps the UAV in the field. Within one turn radius (plus a few metres) of the edge a UAV
// heading out, or asked to, flies along the edge instead (a UAV heading straight at the edge
// needs one turn radius to come about), and a turn that would sweep through the outward
// direction is made the other way round. Heading into a corner, within two turn radii of both
// walls, it turns out of the corner along the diagonal. Elsewhere the command passes unchanged.
[[nodiscard]] double guard_field(const Field& field, const Pose& pose, double commanded_rad,
                                 double turn_radius_m);

}  // namespace uavca
