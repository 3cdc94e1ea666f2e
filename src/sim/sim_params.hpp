#pragma once
// Parameters of the simulation loop and of the world a scenario leaves unsaid (SPEC 1, 5).
#include <string_view>

#include "core/angle.hpp"
#include "core/params.hpp"
#include "world/uav.hpp"

namespace uavca {

enum class CrashRule {
  kDistance,  // closer than crash_distance_m at any moment, between ticks included
  kCell,      // the thesis's grid rule: same cell at a decision step, or swapping cells
  // Closer than crash_distance_m at the end of a tick, as AU_UAV_ROS's evaluator judges each
  // update (which also counts the conflicts then, not at the decision step).
  kSampled,
};

// The crash_rule parameter's names, in the enum's order.
[[nodiscard]] constexpr std::string_view to_string(CrashRule rule) {
  switch (rule) {
    case CrashRule::kDistance:
      return "distance";
    case CrashRule::kCell:
      return "cell";
    case CrashRule::kSampled:
      return "sampled";
  }
  return "distance";
}

// How a tick is flown.
enum class TickKinematics {
  kArc,   // a turn-rate-limited arc (world/kinematics.hpp)
  kStep,  // turn first, by at most the rate times the tick, then straight (AU_UAV_ROS)
  // AU_UAV_ROS's own update, in latitude and longitude (sim/testbed_geometry.hpp): the turn
  // and step of kStep as its simulated plane computes them, aimed at the great-circle bearing;
  // planes are not kept in the field (the test bed did not keep them).
  kTestbed,
};

// How distances between UAVs, and to waypoints, are measured.
enum class Separation {
  kPlanar,     // in the field's local metres
  kHaversine,  // AU_UAV_ROS's: the haversine on a 6,371,000 m sphere (sim/testbed_geometry.hpp)
};

struct SimParams {
  double tick_s = 0.1;  // integration step: turn-rate-limited arcs are flown, not jumped
  double step_s = 1.0;  // decision step: detection and planning ("one cell per second")
  double acceptance_radius_m = 10.0;
  // Three wingspans of the Easy Star (3 x 1.37 m): the thesis's "within thrice the wingspan".
  double crash_distance_m = 4.11;
  CrashRule crash_rule = CrashRule::kDistance;
  double max_time_s = 600.0;  // a run stops here even if missions are unfinished
  // Pure pursuit on a planned path: the UAV aims this far ahead along it, so that a path of
  // 5 m cells with 45 degree corners is flown as a smooth turn-rate-limited curve.
  double path_lookahead_m = 10.0;
  // A traced run keeps this many decision steps of each plan's dangerous grids (the replay
  // viewer fades them out ahead); the searches look further, but a thousand-UAV trace with all
  // of it would not fit in memory.
  int trace_danger_steps = 35;
  // A cooperative UAV's claimed path (plan/intent.hpp) is its autopilot's flight this far
  // ahead: longer than any planner's horizon reads it (`cooperative` reads 35 s).
  double intent_horizon_s = 40.0;

  TickKinematics kinematics = TickKinematics::kArc;
  Separation separation = Separation::kPlanar;
  // Under kinematics=testbed, how bug for bug its plane's update is (TestbedQuirks).
  bool testbed_int_abs = true;
  bool testbed_literal_step = true;
  // A waypoint is reached within the acceptance radius, or (unless radius_only_reach) once the
  // UAV has crossed the line through it across its leg within this many of its turn radii of it
  // (world/mission.hpp). At most one waypoint a tick, unless reach_all (AU_UAV_ROS's
  // coordinator takes, in turn, every waypoint that lies within the radius).
  bool radius_only_reach = false;
  bool reach_all = false;
  double pass_bound_turn_radii = 1.0;
  // A UAV whose scenario gives no heading starts pointed at its first waypoint, or (with
  // start_north, as AU_UAV_ROS starts every plane) north.
  bool start_north = false;

  [[nodiscard]] static const ParamTable<SimParams>& table();
};

// What a scenario file may leave out, and the generator's field and UAVs.
struct WorldDefaults {
  double field_size_m = 500.0;
  double cell_m = 5.0;
  double speed_mps = 5.0;
  double max_turn_rate_dps = 22.0;

  // A UAV of these defaults.
  [[nodiscard]] UavSpec uav_spec() const { return {speed_mps, deg_to_rad(max_turn_rate_dps)}; }

  [[nodiscard]] static const ParamTable<WorldDefaults>& table();
};

}  // namespace uavca
