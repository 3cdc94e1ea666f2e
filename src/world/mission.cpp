#include "world/mission.hpp"

#include "core/angle.hpp"
#include "world/uav.hpp"

namespace uavca {

bool waypoint_reached(Vec2 position, Vec2 leg_from, Vec2 waypoint, double acceptance_radius_m,
                      double pass_bound_m) {
  const double miss = distance(position, waypoint);
  if (miss <= acceptance_radius_m) return true;
  if (miss > pass_bound_m) return false;
  const Vec2 leg = waypoint - leg_from;
  // A waypoint on top of the previous one has no line: the UAV reached that one within the
  // bound a tick ago, and is within it still.
  if (norm2(leg) == 0.0) return true;
  return dot(position - waypoint, leg) >= 0.0;
}

double UavMission::initial_heading_rad() const {
  if (heading_rad) return *heading_rad;
  return waypoints.empty() ? 0.0 : heading_of(waypoints.front() - start);
}

double UavMission::straight_length_m() const {
  double length = 0.0;
  Vec2 from = start;
  for (const Vec2 wp : waypoints) {
    length += distance(from, wp);
    from = wp;
  }
  return length;
}

}  // namespace uavca
