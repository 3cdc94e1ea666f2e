#pragma once
// Headings are clockwise from north (ArduPilot and AU_UAV_ROS convention); radians inside.
#include <numbers>

#include "core/vec2.hpp"

namespace uavca {

inline constexpr double kPi = std::numbers::pi;

[[nodiscard]] constexpr double deg_to_rad(double deg) { return deg * kPi / 180.0; }
[[nodiscard]] constexpr double rad_to_deg(double rad) { return rad * 180.0 / kPi; }
// Degrees as a user gave them, for what is written out: a value in degrees that went through
// radians comes back within an ulp or two (22 deg/s as 21.999999999999996), so it is rounded to
// 1e-9 deg, far below anything given.
[[nodiscard]] double degrees_as_given(double rad);

// Wraps to (-pi, pi]: the signed smallest turn; positive is clockwise (a right turn).
[[nodiscard]] double wrap_pi(double rad);
// Wraps to [0, 2 pi).
[[nodiscard]] double wrap_two_pi(double rad);

// Unit vector of a heading: north is (0, 1), east is (1, 0).
[[nodiscard]] Vec2 heading_unit(double heading_rad);
// Heading of a direction vector; north for the zero vector.
[[nodiscard]] double heading_of(Vec2 direction);

}  // namespace uavca
