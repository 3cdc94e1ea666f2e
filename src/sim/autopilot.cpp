#include "sim/autopilot.hpp"

#include <algorithm>

#include "core/angle.hpp"
#include "world/mission.hpp"

namespace uavca {

namespace {

TestbedGeometry earth_of(const std::optional<TestbedGeometry>& earth, const Field& field) {
  return earth ? *earth : TestbedGeometry(kTestbedNorthWest, field.size_m);
}

}  // namespace

FlownTick Autopilot::fly(const Field& field, const UavMission& m, const SimParams& sim) {
  const Vec2 waypoint = m.waypoints[next_waypoint];
  double command =
      pursuit.empty() ? heading_to(pose, waypoint) : pursuit.command(pose, sim.path_lookahead_m);
  if (steering) {
    // A turn rate is the heading it turns to in a tick, which the kinematics turn to exactly.
    command = steering->kind == Steering::Kind::kHeading
                  ? steering->value
                  : pose.heading_rad + steering->value * sim.tick_s;
  }
  if (sim.kinematics == TickKinematics::kTestbed) {
    // AU_UAV_ROS's plane flies to a point (its destination); a plan's heading becomes the point
    // that far ahead along it. Nothing keeps it in the field.
    const Vec2 aim = pursuit.empty() && !steering
                         ? waypoint
                         : pose.position + heading_unit(command) * sim.path_lookahead_m;
    const Pose next = earth_of(earth, field)
                          .step(pose, aim, m.spec.speed_mps * sim.tick_s,
                                rad_to_deg(m.spec.max_turn_rate_rad_s) * sim.tick_s,
                                {sim.testbed_int_abs, sim.testbed_literal_step});
    return {next, wrap_pi(next.heading_rad - pose.heading_rad) / sim.tick_s};
  }
  command = guard_field(field, pose, command, m.spec.turn_radius_m());
  if (sim.kinematics == TickKinematics::kStep) {
    // AU_UAV_ROS: the heading turns by at most the rate times the tick, then the plane flies
    // straight along it for the whole tick.
    const double limit = m.spec.max_turn_rate_rad_s * sim.tick_s;
    const double turn = std::clamp(wrap_pi(command - pose.heading_rad), -limit, limit);
    const double heading = wrap_two_pi(pose.heading_rad + turn);
    return {{pose.position + heading_unit(heading) * (m.spec.speed_mps * sim.tick_s), heading},
            turn / sim.tick_s};
  }
  return fly_tick(pose, m.spec, command, sim.tick_s);
}

double Autopilot::distance_to(Vec2 p, const Field& field, const SimParams& sim) const {
  return sim.separation == Separation::kHaversine
             ? earth_of(earth, field).distance_m(pose.position, p)
             : distance(pose.position, p);
}

std::optional<double> Autopilot::advance(const Field& field, const UavMission& m,
                                         const SimParams& sim) {
  if (next_waypoint >= m.waypoints.size()) return std::nullopt;
  const Vec2 w = m.waypoints[next_waypoint];
  const double miss = distance_to(w, field, sim);
  const bool reached = sim.radius_only_reach
                           ? miss <= sim.acceptance_radius_m
                           : waypoint_reached(pose.position, leg_from, w, sim.acceptance_radius_m,
                                              sim.pass_bound_turn_radii * m.spec.turn_radius_m());
  if (!reached) return std::nullopt;
  leg_from = w;
  ++next_waypoint;
  pursuit = PathPursuit();  // the plan led to the waypoint just reached
  return miss;
}

}  // namespace uavca
