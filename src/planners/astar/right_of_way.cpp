#include "planners/astar/right_of_way.hpp"

#include <algorithm>
#include <cmath>

#include "core/angle.hpp"

namespace uavca {

namespace {

// Within 70 degrees of the tail: COLREG's overtaking sector (22.5 degrees abaft the beam).
constexpr double kTailSector = 110.0 * kPi / 180.0;
// Headings within 20 degrees of opposite are head-on.
constexpr double kHeadOn = 20.0 * kPi / 180.0;

// Bearing of `to` from `from`, relative to `heading` (clockwise, in (-pi, pi]).
double relative_bearing(Vec2 from, double heading, Vec2 to) {
  return wrap_pi(heading_of(to - from) - heading);
}

}  // namespace

Duty duty_toward(const Pose& own, Vec2 own_velocity_mps, const Track& intruder, double margin_rad) {
  const Vec2 rel = intruder.position_m - own.position;
  if (dot(rel, intruder.velocity_mps - own_velocity_mps) >= 0.0) return Duty::kNone;
  if (norm2(intruder.velocity_mps) == 0.0) return Duty::kGiveWay;  // a fixed obstacle
  const double theirs = heading_of(intruder.velocity_mps);
  if (std::abs(wrap_pi(theirs - own.heading_rad - kPi)) <= kHeadOn) return Duty::kGiveWay;
  if (std::abs(relative_bearing(intruder.position_m, theirs, own.position)) >=
      kTailSector - margin_rad) {
    return Duty::kGiveWay;  // overtaking it
  }
  const double bearing = relative_bearing(own.position, own.heading_rad, intruder.position_m);
  if (std::abs(bearing) >= kTailSector + margin_rad) return Duty::kStandOn;  // being overtaken
  // On the right (or within the margin of dead ahead or of the tail sector): give way.
  if (bearing > -margin_rad || std::abs(bearing) >= kTailSector - margin_rad) {
    return Duty::kGiveWay;
  }
  return Duty::kStandOn;
}

double wrong_way_round_m(Vec2 from, Vec2 to, Vec2 intruder_from, Vec2 intruder_to, double range_m) {
  const Vec2 p0 = from - intruder_from;
  const Vec2 p1 = to - intruder_to;
  if (norm(p0) > range_m || norm(p1) > range_m) return 0.0;
  if (norm2(p0) == 0.0 || norm2(p1) == 0.0) return 0.0;
  // The signed angle from p0 to p1, anticlockwise positive (x east, y north).
  const double swept = std::atan2(cross(p0, p1), dot(p0, p1));
  return std::max(0.0, -swept) * 0.5 * (norm(p0) + norm(p1));
}

}  // namespace uavca
