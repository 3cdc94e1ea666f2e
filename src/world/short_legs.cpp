#include "world/short_legs.hpp"

#include <cstdio>

namespace uavca {

std::vector<ShortLeg> short_legs(const Scenario& scenario, double acceptance_radius_m) {
  std::vector<ShortLeg> out;
  for (const UavMission& uav : scenario.uavs) {
    Vec2 from = uav.start;
    for (std::size_t w = 0; w < uav.waypoints.size(); ++w) {
      const double leg = distance(from, uav.waypoints[w]);
      if (leg <= acceptance_radius_m) out.push_back({uav.id, int(w) + 1, leg});
      from = uav.waypoints[w];
    }
  }
  return out;
}

std::string describe_short_legs(const std::vector<ShortLeg>& legs, double acceptance_radius_m) {
  if (legs.empty()) return "";
  const ShortLeg& first = legs.front();
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "%s's waypoint %d is %.3g m from the point before it, within the %g m acceptance "
                "radius: it is reached at once, and the mission's deviation ratio means little "
                "(deviation_ratio_pooled weighs it by its length)",
                first.uav.c_str(), first.waypoint, first.length_m, acceptance_radius_m);
  std::string out = buf;
  if (legs.size() > 1) {
    out += "; " + std::to_string(legs.size() - 1) + " more such waypoint";
    if (legs.size() > 2) out += "s";
  }
  return out;
}

std::string describe_short_legs(const Scenario& scenario, double acceptance_radius_m) {
  return describe_short_legs(short_legs(scenario, acceptance_radius_m), acceptance_radius_m);
}

}  // namespace uavca
