#pragma once
// What a UAV's autopilot flies: its plan if it has one, else its mission, kept in the field.
// The simulator flies it, flies a copy ahead to predict a cooperative UAV's claimed path, and
// `uavca sitl` flies its simulated vehicles with it, so all three fly alike.
#include <cstddef>
#include <optional>

#include "sim/guidance.hpp"
#include "sim/sim_params.hpp"
#include "sim/testbed_geometry.hpp"
#include "world/field.hpp"
#include "world/kinematics.hpp"
#include "world/uav.hpp"

namespace uavca {

// A heading or a turn rate commanded tick by tick, flown exactly within the turn limit (and kept
// in the field as any command is): how a driver outside the simulator steers a UAV directly
// (the Python environment), rather than through a planned path.
struct Steering {
  enum class Kind { kHeading, kTurn };
  Kind kind = Kind::kHeading;
  double value = 0.0;  // kHeading: rad clockwise from north; kTurn: rad/s, clockwise positive
  [[nodiscard]] static Steering heading(double rad) { return {Kind::kHeading, rad}; }
  [[nodiscard]] static Steering turn(double rad_s) { return {Kind::kTurn, rad_s}; }
};

struct Autopilot {
  Pose pose;
  std::size_t next_waypoint = 0;
  Vec2 leg_from;
  PathPursuit pursuit;               // empty: fly the mission
  std::optional<Steering> steering;  // when set, flown instead of the plan or the mission
  // Where the field lies on the earth, for the test bed's geometry (kinematics=testbed,
  // separation=haversine); without one, where the test bed's courses lie.
  std::optional<TestbedGeometry> earth;

  // One tick; returns the pose flown to, unclamped.
  [[nodiscard]] FlownTick fly(const Field& field, const UavMission& m, const SimParams& sim);
  // Moves on past the next waypoint if it is reached (one a call); how far from it the UAV
  // was then.
  std::optional<double> advance(const Field& field, const UavMission& m, const SimParams& sim);
  [[nodiscard]] bool finished(const UavMission& m) const {
    return next_waypoint >= m.waypoints.size();
  }
  // The distance from here to `p` as sim.separation measures it.
  [[nodiscard]] double distance_to(Vec2 p, const Field& field, const SimParams& sim) const;
};

}  // namespace uavca
