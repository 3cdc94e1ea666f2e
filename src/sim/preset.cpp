#include "sim/preset.hpp"

#include "sim/testbed_geometry.hpp"

namespace uavca {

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
  given.push_back(o.key);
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
    p.planner_defaults = {{"astar.motion", "flyable"},
                          {"astar.danger_model", "swept"},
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
    p.world.speed_mps = kTestbedSpeed_mps;
    p.world.max_turn_rate_dps = 22.5;
    p.sim.tick_s = 1.0;
    p.sim.step_s = 1.0;
    p.sim.acceptance_radius_m = 12.0;
    p.sim.crash_distance_m = 12.0;
    p.sim.crash_rule = CrashRule::kSampled;
    p.sim.kinematics = TickKinematics::kTestbed;
    p.sim.separation = Separation::kHaversine;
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
