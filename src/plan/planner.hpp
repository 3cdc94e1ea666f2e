#pragma once
// The narrow front every path planner sits behind, and the one planner handle of both plug-in
// families (a path planner, or a velocity policy: plan/velocity_policy.hpp) that the registry
// makes and the simulator holds. A path planner is asked, at a decision step while its UAV is
// avoiding, for a timed path toward the UAV's next waypoint; the simulator flies whatever comes
// back through the UAV's own guidance and kinematics, so no planner can make a UAV do what it
// cannot fly. An expected failure is a status, never an exception.
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string_view>
#include <utility>
#include <vector>

#include "detect/cpa.hpp"
#include "plan/cells_by_step.hpp"
#include "plan/intent.hpp"
#include "plan/velocity_policy.hpp"
#include "world/field.hpp"
#include "world/kinematics.hpp"
#include "world/uav.hpp"

namespace uavca {

struct PlanRequest {
  const Field* field = nullptr;
  double now_s = 0.0;
  double step_s = 1.0;  // the decision step: the time unit of space-time searches
  Pose own;
  Vec2 own_velocity_mps;
  UavSpec spec;
  Vec2 goal_m;                            // the UAV's next waypoint
  std::span<const Vec2> later_waypoints;  // the mission after the goal
  double acceptance_radius_m = 10.0;      // a waypoint passed this close counts as reached
  // Intruders as the detector sees them: position now and velocity from their last movement.
  std::span<const Track> intruders;
  // What each intruder shares of its intent, in the order of `intruders` (empty when the
  // simulator shares none, as in unit tests: treat every intruder as cooperative with no
  // known path). A UAV planning later in a decision step sees the intents claimed earlier in
  // it: the intent channel is ordered by priority, the scenario's order.
  std::span<const Intent> intruder_intents;
  // Who each intruder is, in the order of `intruders`, stable from one request of this UAV to
  // the next (the scenario's UAV index; on the link a system id or an ADS-B address): a planner
  // may hold what it decided about an intruder for the encounter. Empty when unknown.
  std::span<const std::uint64_t> intruder_ids;
  // Who the UAV itself is, as its intruders' ids name UAVs (the scenario's UAV index).
  std::uint64_t own_id = 0;
  // The UAV's own claim, as the intruders see it (empty unless the planner reads claimed
  // paths): a planner may find it still clear and keep it.
  Intent own_intent;
  // UAVs airborne in the whole field per square kilometre: what a traffic manager (UTM) knows
  // of the airspace, and the measure of the thesis's reliability limit (8 per km^2, ch. 5).
  double traffic_density_per_km2 = 0.0;
  // Asks the planner to say why it planned what it did (for the replay viewer), for this many
  // decision steps of its plan; 0 (studies) asks nothing.
  int explain_steps = 0;
};

enum class PlanStatus {
  kPlanned,          // `path` holds a new plan
  kKeepRoute,        // no avoidance: fly the mission (the `none` planner)
  kKeepPlan,         // what the UAV flies now (its plan, or its mission) still stands
  kNoPath,           // the search space holds no path to the goal
  kBudgetExhausted,  // the node budget ran out first
};

[[nodiscard]] std::string_view to_string(PlanStatus status);
[[nodiscard]] constexpr bool is_fallback(PlanStatus s) {
  return s == PlanStatus::kNoPath || s == PlanStatus::kBudgetExhausted;
}

struct PlanResult {
  PlanStatus status = PlanStatus::kKeepRoute;
  // Points to fly through, in order; the first is the UAV's next point. A plan ends at the
  // goal. A fallback may carry a partial path that is safe as far as it goes (the search's most
  // promising one); with none, the UAV keeps its last plan, or flies its mission.
  std::vector<Vec2> path_m;
  std::size_t nodes_expanded = 0;
  // With PlanRequest::explain_steps, for a grid planner: the cells it treated as dangerous at
  // each decision step from the plan's start (index 0 = now), as far as its plan reaches.
  CellsByStep dangerous_cells_by_step;
};

class PathPlanner {
 public:
  virtual ~PathPlanner() = default;
  // One planner instance serves one UAV, so it may keep state between calls.
  [[nodiscard]] virtual PlanResult plan(const PlanRequest& request) = 0;
  // Whether the planner reads the intruders' claimed paths (Intent::path_m): predicting them
  // costs the simulator a flight of each intruder's autopilot over the claim horizon, so it
  // shares them only with a planner that asks.
  [[nodiscard]] virtual bool reads_claimed_paths() const { return false; }
  // Whether plan() reads nothing but its request and its own instance, and writes nothing
  // another instance reads (its scratch memory is the thread's: plan/thread_scratch.hpp): the
  // simulator may then ask several UAVs' planners at once, on as many threads, and the run is
  // the same. False unless a planner says so.
  [[nodiscard]] virtual bool plans_independently() const { return false; }
};

// What a velocity policy is asked at a decision step where a path planner would be asked
// `request`: the same UAV, goal and intruders (the spans point into the request's).
[[nodiscard]] PolicyRequest policy_request(const PlanRequest& request);

// What a planner hands back at a decision step: a path to fly (a search, an optimisation), or,
// every step while it avoids, what to fly for the step (a velocity policy).
enum class PlannerFamily { kPathPlanner, kVelocityPolicy };
[[nodiscard]] std::string_view to_string(PlannerFamily family);

// One UAV's planner, of either family: one of path_planner() and velocity_policy(), the other
// null. Made from the instance (implicitly, so that a factory returns its own planner's type).
class Planner {
 public:
  template <std::derived_from<PathPlanner> P>
  Planner(std::unique_ptr<P> planner) : path_(std::move(planner)) {}
  template <std::derived_from<VelocityPolicy> P>
  Planner(std::unique_ptr<P> policy) : policy_(std::move(policy)) {}

  [[nodiscard]] PlannerFamily family() const {
    return policy_ ? PlannerFamily::kVelocityPolicy : PlannerFamily::kPathPlanner;
  }
  [[nodiscard]] PathPlanner* path_planner() const { return path_.get(); }
  [[nodiscard]] VelocityPolicy* velocity_policy() const { return policy_.get(); }
  // A velocity policy reads no claimed path.
  [[nodiscard]] bool reads_claimed_paths() const { return path_ && path_->reads_claimed_paths(); }
  [[nodiscard]] bool plans_independently() const {
    return path_ ? path_->plans_independently() : policy_ && policy_->plans_independently();
  }

 private:
  std::unique_ptr<PathPlanner> path_;
  std::unique_ptr<VelocityPolicy> policy_;
};

// Makes one planner instance per UAV, all with the same checked parameters.
using PlannerFactory = std::function<Planner()>;

}  // namespace uavca
