#include "sim/preset.hpp"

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

bool Preset::apply(const ParamOverride& o) {
  if (WorldDefaults::table().has(o.key))
    WorldDefaults::table().set(world, o.key, o.value);
  else if (DetectParams::table().has(o.key))
    DetectParams::table().set(detect, o.key, o.value);
  else if (SimParams::table().has(o.key))
    SimParams::table().set(sim, o.key, o.value);
  else if (GeneratorParams::table().has(o.key))
    GeneratorParams::table().set(generator, o.key, o.value);
  else
    return false;
  return true;
}

std::vector<ParamInfo> Preset::describe() const {
  std::vector<ParamInfo> all;
  for (auto&& part :
       {WorldDefaults::table().describe(world), DetectParams::table().describe(detect),
        SimParams::table().describe(sim), GeneratorParams::table().describe(generator)}) {
    all.insert(all.end(), part.begin(), part.end());
  }
  return all;
}

std::vector<std::string> preset_names() { return {"thesis", "compare", "auburn", "airspace"}; }

Preset preset_by_name(std::string_view name) {
  if (name == "thesis") return Preset{};
  // The comparison study (issue 5) flies the thesis's world; the name tells `uavca study` to
  // run every planner on the thesis grid and 32 UAVs. The thesis's A* is compared in the form
  // its UAVs can fly (issue 17): moves at the turn rate from the UAV's own pose, and dangerous
  // grids swept over each move's whole time (Dijkstra's search too, which shows what the
  // heuristics buy in that form); the thesis preset keeps the printed form.
  if (name == "compare") {
    Preset p;
    p.name = "compare";
    p.planner_defaults = {{"motion", "flyable"},
                          {"danger_model", "swept"},
                          {"dijkstra.motion", "flyable"},
                          {"dijkstra.danger_model", "swept"}};
    return p;
  }
  // Auburn's AU_UAV_ROS test bed, its simulator and evaluator as its source defines them: 1 Hz
  // updates; 11.176 m/s (25 mph); each update the plane turns toward its next waypoint by at
  // most 22.5 degrees, then flies straight; planes start heading north; a waypoint is reached
  // within 12 m; a conflict is a pair closer than 24 m at an update; a collision, a pair closer
  // than 12 m at an update, and both planes are removed; a run ends at 600 s.
  if (name == "auburn") {
    Preset p;
    p.name = "auburn";
    p.world.speed_mps = 11.176;
    p.world.max_turn_rate_dps = 22.5;
    p.sim.tick_s = 1.0;
    p.sim.step_s = 1.0;
    p.sim.acceptance_radius_m = 12.0;
    p.sim.crash_distance_m = 12.0;
    p.sim.crash_rule = int(CrashRule::kSampled);
    p.sim.kinematics = int(TickKinematics::kTestbed);
    p.sim.separation = int(Separation::kHaversine);
    p.sim.radius_only_reach = true;
    p.sim.reach_all = true;
    p.sim.start_north = true;
    p.sim.max_time_s = 600.0;
    // Pure pursuit must aim beyond one update's flight (11.2 m), or a plane that overshoots
    // its aim point turns back to it: two updates' flight. (On a head-on course the 10 m of the
    // other presets made two `sipp` planes collide; 22 m passes them.)
    p.sim.path_lookahead_m = 2.0 * p.world.speed_mps * p.sim.tick_s;
    p.detect.conflict_distance_m = 24.0;
    // The thesis's alert range is the distance flown in the 35 s lookahead.
    p.detect.alert_range_m = p.detect.lookahead_s * p.world.speed_mps;
    return p;
  }
  // Large airspaces (issue 8): the thesis's UAVs (5 m/s, 22 deg/s) and its world, with legs of
  // 500 m to 2 km, so that thousands of UAVs fly long missions across a field of kilometres
  // (`uavca generate --preset airspace --uavs 10000 --field 20000`).
  if (name == "airspace") {
    Preset p;
    p.name = "airspace";
    p.generator.leg_m = 500.0;
    p.generator.leg_max_m = 2000.0;
    return p;
  }
  throw InputError("unknown preset '" + std::string(name) +
                   "' (known: thesis, compare, auburn, airspace)");
}

}  // namespace uavca
