#pragma once
// When a waypoint counts as reached (SPEC 1): within the acceptance radius, or once the UAV has
// crossed the line through the waypoint perpendicular to its leg. The second rule is what keeps
// a UAV whose turn circle (13 m radius) is wider than the acceptance radius (10 m) from
// orbiting a waypoint forever.
#include "core/vec2.hpp"

namespace uavca {

[[nodiscard]] bool waypoint_reached(Vec2 position, Vec2 leg_from, Vec2 waypoint,
                                    double acceptance_radius_m);

}  // namespace uavca
