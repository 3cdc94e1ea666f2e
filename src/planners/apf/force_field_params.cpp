#include "planners/apf/force_field_params.hpp"

namespace uavca {

const ParamTable<ForceFieldParams>& ForceFieldParams::table() {
  static const auto t = [] {
    ParamTable<ForceFieldParams> p;
    p.real("force-field.radius_m", &ForceFieldParams::radius_m, "m", 1, 1e4,
           "a UAV's field reaches this far behind it (and all round at rest)")
        .real("force-field.ahead_s", &ForceFieldParams::ahead_s, "s", 0, 600,
              "... and this many seconds of its travel further ahead")
        .real("force-field.gain", &ForceFieldParams::gain, "", 0, 1e6,
              "repulsion gain (1/rho - 1) / rho^2 in the elliptical distance rho")
        .real("force-field.goal_growth", &ForceFieldParams::goal_growth, "", 0, 100,
              "own field grows by up to this fraction of its size as the waypoint nears")
        .real("force-field.growth_range_m", &ForceFieldParams::growth_range_m, "m", 1e-3, 1e5,
              "goal distance within which own field grows")
        .real("force-field.attraction_gain", &ForceFieldParams::attraction_gain, "", 1e-6, 1e6,
              "size of the unit attraction to the next waypoint")
        .real("force-field.right_bias", &ForceFieldParams::right_bias, "", 0, 10,
              "right-of-way tie-break: push to the right (in unit attractions), intruder ahead");
    return p;
  }();
  return t;
}

}  // namespace uavca
