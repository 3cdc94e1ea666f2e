#include "sim/sim_params.hpp"

namespace uavca {

const ParamTable<SimParams>& SimParams::table() {
  static const auto t = [] {
    ParamTable<SimParams> p;
    p.real("tick_s", &SimParams::tick_s, "s", 0.001, 10, "integration step of the kinematics")
        .real("step_s", &SimParams::step_s, "s", 0.001, 60,
              "decision step: detection, planning, conflict counting")
        .real("acceptance_radius_m", &SimParams::acceptance_radius_m, "m", 0, 1e5,
              "a waypoint is reached this close (or once passed)")
        .real("crash_distance_m", &SimParams::crash_distance_m, "m", 0, 1e4,
              "two UAVs this close at any moment crash (crash_rule=distance)")
        .choice("crash_rule", &SimParams::crash_rule, {"distance", "cell", "sampled"},
                "distance: closer than crash_distance_m between ticks too; cell: thesis grid "
                "rule; sampled: closer than crash_distance_m at a tick's end")
        .choice("kinematics", &SimParams::kinematics, {"arc", "step", "testbed"},
                "arc: a turn-rate-limited arc per tick; step: turn, then straight; testbed: "
                "AU_UAV_ROS's own update in latitude and longitude, planes not kept in the field")
        .choice("separation", &SimParams::separation, {"planar", "haversine"},
                "distances between UAVs and to waypoints: local metres, or AU_UAV_ROS's "
                "haversine on a 6,371,000 m sphere")
        .flag("testbed_int_abs", &SimParams::testbed_int_abs,
              "kinematics=testbed: the heading gap truncated to whole degrees (its int abs)")
        .flag("testbed_literal_step", &SimParams::testbed_literal_step,
              "kinematics=testbed: the longitude step hard-coded for 11.176 m, as the test bed")
        .flag("reach_all", &SimParams::reach_all,
              "every waypoint within the radius in one tick, not one a tick (AU_UAV_ROS)")
        .flag("radius_only_reach", &SimParams::radius_only_reach,
              "a waypoint is reached only within the acceptance radius, not once passed")
        .real("pass_bound_turn_radii", &SimParams::pass_bound_turn_radii, "", 0, 1e6,
              "a waypoint passed counts as reached only within this many turn radii of it")
        .flag("start_north", &SimParams::start_north,
              "a UAV with no heading starts north, not toward its first waypoint")
        .real("max_time_s", &SimParams::max_time_s, "s", 0, kUnbounded, "a run ends at this time")
        .real("path_lookahead_m", &SimParams::path_lookahead_m, "m", 0.1, 1e4,
              "pure-pursuit distance along a planned path")
        .integer("trace_danger_steps", &SimParams::trace_danger_steps, "", 0, 100000,
                 "decision steps of each plan's dangerous grids a trace keeps")
        .real("intent_horizon_s", &SimParams::intent_horizon_s, "s", 0, 1e4,
              "a cooperative UAV's claimed path is its autopilot's flight this far ahead");
    return p;
  }();
  return t;
}

const ParamTable<WorldDefaults>& WorldDefaults::table() {
  static const auto t = [] {
    ParamTable<WorldDefaults> p;
    p.real("field_size_m", &WorldDefaults::field_size_m, "m", 1, kUnbounded,
           "side of the square field when the scenario leaves it out")
        .real("cell_m", &WorldDefaults::cell_m, "m", 1e-9, 1e4, "side of a grid cell")
        .real("speed_mps", &WorldDefaults::speed_mps, "m/s", 1e-3, 1e4,
              "UAV speed when the scenario leaves it out")
        .real("max_turn_rate_dps", &WorldDefaults::max_turn_rate_dps, "deg/s", 1e-3, 3600,
              "UAV turn-rate limit when the scenario leaves it out");
    return p;
  }();
  return t;
}

}  // namespace uavca
