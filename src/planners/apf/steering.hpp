#pragma once
// From a resultant force to something a fixed-wing UAV can fly. Khatib's robot follows the force
// as an acceleration; a UAV at constant speed with a bounded turn rate can only take its
// direction, and only as far as it can turn in one decision step.
#include "core/vec2.hpp"
#include "plan/velocity_policy.hpp"

namespace uavca {

// The heading to hold for the next decision step: the force's direction, reached by turning at
// most the UAV's turn rate over one step. A force pointing (nearly) straight back is turned
// into on the right, the rules-of-the-air side, so that the choice of side is the planner's and
// not the rounding's. A vanishing force (a local minimum) keeps the current heading: a fixed-
// wing UAV cannot stop there.
[[nodiscard]] double steered_heading(const PolicyRequest& request, Vec2 force);

// The command: `heading_rad` held for two decision steps, so that the 10 m pure-pursuit
// look-ahead aims along it; the policy is asked again at the next decision step.
[[nodiscard]] VelocityCommand steered_command(const PolicyRequest& request, double heading_rad);

}  // namespace uavca
