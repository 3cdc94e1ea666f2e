#include "planners/apf/apf_planner.hpp"

#include <algorithm>

#include "core/angle.hpp"
#include "planners/apf/steering.hpp"

namespace uavca {

Vec2 apf_repulsion(const PolicyRequest& request, const ApfParams& params) {
  const Track own{request.own.position, request.own_velocity_mps};
  const Vec2 heading = heading_unit(request.own.heading_rad);
  Vec2 total;
  for (const Track& intruder : request.intruders) {
    const Vec2 r = intruder.position_m - own.position_m;
    const Vec2 c = intruder.velocity_mps - own.velocity_mps;
    const ClosestApproach cpa = closest_approach(own, intruder);
    const Vec2 closest = r + c * std::clamp(cpa.tau_s, 0.0, params.lead_s);
    const double magnitude = firas_magnitude(norm(closest), params.influence_m, params.eta_m3);
    if (magnitude == 0.0) continue;
    // Away from where the intruder will be; if the pair is predicted to meet (a head-on on the
    // line), away from where it is now, and the tie-break chooses the side.
    const Vec2 away = norm(closest) >= kNearestDistance_m ? -closest / norm(closest)
                      : norm(r) > 0.0                     ? -r / norm(r)
                                                          : Vec2{};
    total += away * magnitude + right_of_way_push(heading, r, c, params.right_bias);
  }
  return total;
}

Vec2 apf_resultant(const PolicyRequest& request, const ApfParams& params) {
  return attraction(request.own.position, request.goal_m, params.attraction,
                    params.attraction_gain) +
         apf_repulsion(request, params);
}

ApfPlanner::ApfPlanner(const ApfParams& params) : params_(params) {
  ApfParams::table().check(params_);
}

PolicyResult ApfPlanner::command(const PolicyRequest& request) {
  PolicyResult out;
  out.command = steered_command(request, steered_heading(request, apf_resultant(request, params_)));
  out.work = request.intruders.size();  // one force term per intruder
  return out;
}

}  // namespace uavca
