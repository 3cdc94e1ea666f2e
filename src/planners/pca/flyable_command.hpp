#pragma once
// From a commanded velocity to what a fixed-wing UAV can fly: constant speed, so only the
// direction of the command counts, and at most the turn-rate limit times the decision step of
// heading change, since the planner is asked again at the next step.
#include "core/vec2.hpp"

namespace uavca {

// The signed turn (positive clockwise, to the right) from `heading_rad` toward the direction of
// `desired`, at most `max_turn_rad` either way. A command (nearly) straight back is turned into
// on the right, the rules-of-the-air side, so that the side is the planner's choice and not the
// rounding's. A vanishing command keeps the heading: a fixed-wing UAV cannot stop.
[[nodiscard]] double flyable_turn(double heading_rad, Vec2 desired, double max_turn_rad);

}  // namespace uavca
