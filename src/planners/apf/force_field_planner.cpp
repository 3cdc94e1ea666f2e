#include "planners/apf/force_field_planner.hpp"

#include <algorithm>

#include "core/angle.hpp"
#include "planners/apf/forces.hpp"
#include "planners/apf/steering.hpp"

namespace uavca {

namespace {

// Inside a field the repulsion is capped where rho reaches this (a UAV on top of another): the
// force is then as large as it gets; only its direction matters any more.
constexpr double kNearestRho = 0.01;

}  // namespace

double goal_growth_scale(double goal_distance_m, const ForceFieldParams& params) {
  const double nearness = std::clamp(1.0 - goal_distance_m / params.growth_range_m, 0.0, 1.0);
  return 1.0 + params.goal_growth * nearness;
}

EllipticalField own_field(const PolicyRequest& request, const ForceFieldParams& params) {
  const double scale = goal_growth_scale(distance(request.own.position, request.goal_m), params);
  // The heading, not the last movement: it is where the UAV's field points as it decides.
  const Vec2 velocity = heading_unit(request.own.heading_rad) * norm(request.own_velocity_mps);
  return EllipticalField::of_motion(request.own.position, velocity, params.radius_m, params.ahead_s,
                                    scale);
}

EllipticalField intruder_field(const Track& intruder, const ForceFieldParams& params) {
  return EllipticalField::of_motion(intruder.position_m, intruder.velocity_mps, params.radius_m,
                                    params.ahead_s, 1.0);
}

double field_magnitude(double elliptical_distance, double gain) {
  if (elliptical_distance >= 1.0) return 0.0;
  const double rho = std::max(elliptical_distance, kNearestRho);
  return gain * (1.0 / rho - 1.0) / (rho * rho);
}

Vec2 force_field_repulsion(const PolicyRequest& request, const ForceFieldParams& params) {
  const Vec2 own_m = request.own.position;
  const Vec2 heading = heading_unit(request.own.heading_rad);
  const EllipticalField mine = own_field(request, params);
  Vec2 total;
  for (const Track& intruder : request.intruders) {
    const Vec2 r = intruder.position_m - own_m;
    // Own UAV inside the intruder's field: pushed out of it along the field's normal, which
    // leads out sideways and back, behind the intruder, rather than along its path.
    const EllipticalField theirs = intruder_field(intruder, params);
    const double in_theirs = field_magnitude(theirs.elliptical_distance(own_m), params.gain);
    // The intruder inside own field: own field wards it off, and own UAV moves away from it.
    const double in_mine =
        field_magnitude(mine.elliptical_distance(intruder.position_m), params.gain);
    if (in_theirs == 0.0 && in_mine == 0.0) continue;
    const double range = norm(r);
    const Vec2 away = range > 0.0 ? -r / range : -heading;
    const Vec2 push =
        theirs.outward(own_m) * in_theirs + away * in_mine +
        right_of_way_push(heading, r, intruder.velocity_mps - request.own_velocity_mps,
                          params.right_bias);
    total += push;
  }
  return total;
}

Vec2 force_field_resultant(const PolicyRequest& request, const ForceFieldParams& params) {
  return attraction(request.own.position, request.goal_m, AttractionKind::kUnit,
                    params.attraction_gain) +
         force_field_repulsion(request, params);
}

ForceFieldPlanner::ForceFieldPlanner(const ForceFieldParams& params) : params_(params) {
  ForceFieldParams::table().check(params_);
}

PolicyResult ForceFieldPlanner::command(const PolicyRequest& request) {
  PolicyResult out;
  out.command =
      steered_command(request, steered_heading(request, force_field_resultant(request, params_)));
  out.work = request.intruders.size();  // one force term per intruder
  return out;
}

}  // namespace uavca
