#pragma once
// The narrow front every velocity policy sits behind: the second plug-in family beside the path
// planners (plan/planner.hpp). A velocity policy (potential fields, ORCA, closest-approach
// resolution, an MDP's policy) is asked at every decision step while its UAV avoids, and
// answers with what to fly for the step: a heading, a turn, or straight at the waypoint. It
// returns no path: the simulator's guidance flies the command (sim/guidance.hpp,
// command_path) through the UAV's own kinematics, and the policy is asked again at the next
// decision step. What it counted to decide is its own work, in its own unit (half-planes,
// force terms, ...), never search nodes. A policy has no expected failure: it always commands.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "detect/cpa.hpp"
#include "plan/intent.hpp"
#include "world/kinematics.hpp"
#include "world/uav.hpp"

namespace uavca {

struct PolicyRequest {
  double step_s = 1.0;  // the decision step: the policy is asked again one step later
  Pose own;
  Vec2 own_velocity_mps;  // from its last movement, as its intruders see it
  UavSpec spec;
  Vec2 goal_m;  // the UAV's next waypoint
  // Intruders as the detector sees them: position now and velocity from their last movement.
  std::span<const Track> intruders;
  // What each intruder shares of its intent, in the order of `intruders`: whether it avoids
  // too (a policy reads no claimed path). Empty: every intruder cooperative.
  std::span<const Intent> intruder_intents;
  // Who each intruder is, in the order of `intruders` (PlanRequest::intruder_ids); may be empty.
  std::span<const std::uint64_t> intruder_ids;
  double now_s = 0.0;
  // Who the UAV is (PlanRequest::own_id), and its mission after the goal.
  std::uint64_t own_id = 0;
  std::span<const Vec2> later_waypoints;
};

// What a velocity policy commands for the next decision step. A fixed-wing UAV flies at its
// one speed, so a command is where it points; each holds for `hold_s`, after which the UAV
// heads for its waypoint again, unless the policy is asked again first (as it is, every
// decision step while the hold is on). The guidance flies each exactly as it is described here
// (sim/guidance.hpp, command_path).
struct VelocityCommand {
  enum class Kind {
    kToGoal,   // straight at the next waypoint from where the UAV is: nothing to avoid now
    kHeading,  // `heading_rad`, turned to within the turn rate, held for `hold_s` (whole steps)
    kTurn,     // a constant-rate turn at `turn_rate_rad_s` for `hold_s` (0: straight on)
  };
  Kind kind = Kind::kToGoal;
  double heading_rad = 0.0;      // kHeading: clockwise from north
  double turn_rate_rad_s = 0.0;  // kTurn: signed, clockwise (to the right) positive
  double hold_s = 0.0;           // kHeading, kTurn

  [[nodiscard]] static VelocityCommand to_goal() { return {}; }
  [[nodiscard]] static VelocityCommand heading(double heading_rad, double hold_s) {
    return {Kind::kHeading, heading_rad, 0.0, hold_s};
  }
  [[nodiscard]] static VelocityCommand turn(double turn_rate_rad_s, double hold_s) {
    return {Kind::kTurn, 0.0, turn_rate_rad_s, hold_s};
  }
  friend bool operator==(const VelocityCommand&, const VelocityCommand&) = default;
};

struct PolicyResult {
  VelocityCommand command;
  // What the decision counted, in the policy's work_unit(): the results' policy_work sums it.
  std::size_t work = 0;
};

class VelocityPolicy {
 public:
  virtual ~VelocityPolicy() = default;
  // One policy instance serves one UAV, so it may keep state between calls.
  [[nodiscard]] virtual PolicyResult command(const PolicyRequest& request) = 0;
  // What PolicyResult::work counts, in the plural ("half-planes"): the results'
  // policy_work_unit.
  [[nodiscard]] virtual std::string_view work_unit() const = 0;
  // As PathPlanner::plans_independently: whether command() reads nothing but its request and
  // its own instance, so that several UAVs' policies may be asked at once.
  [[nodiscard]] virtual bool plans_independently() const { return false; }
};

}  // namespace uavca
