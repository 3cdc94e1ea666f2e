#pragma once
// The decide phase of a decision step, the one copy of it: from the step's picture of the
// airspace, which UAVs avoid (the 35 s hold of thesis 3.3), which of them re-plan now (the
// re-plan cadence), what each planner is asked (its own state, its intruders, their shared
// intent) and in what order the answers are applied. A planner is of either family: a path
// planner is asked for a path, a velocity policy for a command, which the controller turns into
// the path that flies it (sim/guidance.hpp, command_path); the driver is handed a path either
// way. The simulator's World, the live link and anything else that drives UAVs step by step hand
// it their picture and pilots, and do with the answers what their UAVs can: the World hands a
// path to the autopilot, the link uploads it as a mission.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "detect/conflict_detector.hpp"
#include "plan/planner.hpp"

namespace uavca {

// What a driver knows of the airspace at a decision step: every UAV it sees, as a track.
struct AirPicture {
  std::vector<Track> tracks;
  // Who each is, stable from step to step (PlanRequest::intruder_ids).
  std::vector<std::uint64_t> ids;
  // Whether each shares its intent (a cooperative UAV of ours, not ADS-B traffic or a
  // non-cooperative intruder).
  std::vector<char> cooperative;
  AlertPicture alerts;  // see(): the detector's verdicts on these tracks

  void add(Track track, std::uint64_t id, bool shares_intent) {
    tracks.push_back(track);
    ids.push_back(id);
    cooperative.push_back(shares_intent ? 1 : 0);
  }
  // Runs the detector over the tracks.
  void see(const DetectParams& detect) { alerts = alert_picture(tracks, detect); }
};

// What the controller keeps of one UAV between decision steps; the driver owns it.
struct AvoidanceState {
  AvoidanceHold hold;
  // Decision steps since its planner was last asked; "long ago" until it first is.
  int steps_since_plan = std::numeric_limits<int>::max() / 2;
  [[nodiscard]] bool avoiding() const { return hold.active(); }
};

// One UAV the controller decides for at this step: one of the driver's, cooperative, with a
// waypoint still to make.
struct Pilot {
  std::size_t track = 0;  // its own track in the picture
  Planner* planner = nullptr;
  AvoidanceState* state = nullptr;
  Pose pose;
  UavSpec spec;
  Vec2 goal_m;
  std::span<const Vec2> later_waypoints;
};

// A planner's answer at a decision step, as the controller hands it to the driver.
struct Decision {
  // What to fly: a path planner's result as it came; for a velocity policy, kPlanned with the
  // path that flies its command (command_path) and no nodes expanded.
  PlanResult plan;
  // A velocity policy's work (PolicyResult::work, in its work_unit()); none for a path
  // planner, whose work is plan.nodes_expanded.
  std::optional<std::size_t> policy_work;
};

// What the driver does with the controller's decisions about its pilots.
class PilotDriver {
 public:
  virtual ~PilotDriver() = default;
  // The claimed path of the cooperative UAV of track `track`, as its intruders see it.
  [[nodiscard]] virtual Intent claimed_path(std::size_t track) = 0;
  // The pilot is not avoiding at this step: it flies its own mission.
  virtual void cruise(const Pilot& pilot) = 0;
  // Whether the pilot's planner may be asked now (the link: not while the last plan is still
  // being uploaded, nor from outside its field). A pilot refused is asked at the next step.
  [[nodiscard]] virtual bool may_plan(const Pilot&) { return true; }
  // The planner's answer, `elapsed_ms` after it was asked. Returns whether the pilot's claimed
  // path changed with it (a UAV planning later in the step then sees the new claim).
  virtual bool apply(const Pilot& pilot, Decision& decision, double elapsed_ms) = 0;
};

struct ControllerSettings {
  DetectParams detect;
  double step_s = 1.0;
  double acceptance_radius_m = 10.0;
  // Threads on which the re-plans of one step are asked at once when the planner plans
  // independently; the decisions are the same whatever the count.
  int planning_threads = 1;
  // PlanRequest::explain_steps (the replay viewer's dangerous grids); 0 in studies.
  int explain_steps = 0;
};

class AvoidanceController {
 public:
  explicit AvoidanceController(ControllerSettings settings);

  // One decision step at `now_s`: `picture` has been seen; `pilots` in priority order (the
  // scenario's; the link's system ids), their states updated in place.
  void decide(double now_s, const AirPicture& picture, std::span<const Pilot> pilots,
              const Field& field, PilotDriver& driver) const;

  [[nodiscard]] const ControllerSettings& settings() const { return settings_; }
  // Decision steps between two re-plans of an avoiding UAV.
  [[nodiscard]] int replan_steps() const { return replan_steps_; }

 private:
  ControllerSettings settings_;
  int replan_steps_ = 1;
};

}  // namespace uavca
