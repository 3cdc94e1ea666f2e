#pragma once
// When a waypoint counts as reached (SPEC 1): within the acceptance radius, or once the UAV has
// crossed the line through the waypoint perpendicular to its leg, if it is then within the pass
// bound of it. The line is what keeps a UAV whose turn circle (13 m radius) is wider than the
// acceptance radius (10 m) from orbiting a waypoint forever; the bound is what keeps a UAV that
// crossed the line far to one side (a detour, a field edge) from scoring a waypoint it never
// came near. With the bound one turn radius, a UAV orbiting a waypoint inside its turn circle
// still crosses the line within it: of the two points where the line cuts the circle, the
// waypoint lies between them and so within a radius of one.
#include "core/vec2.hpp"

namespace uavca {

[[nodiscard]] bool waypoint_reached(Vec2 position, Vec2 leg_from, Vec2 waypoint,
                                    double acceptance_radius_m, double pass_bound_m);

}  // namespace uavca
