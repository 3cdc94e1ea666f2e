#pragma once
// Safe interval path planning (Phillips and Likhachev, ICRA 2011) on the kinematic lattice: A*
// over (lattice pose, safe interval of its position), as libMultiRobotPlanning builds SIPP as
// an adaptor around its A*. A move is taken only if it keeps clear of every obstacle over its
// whole duration (checked along the arc, not only at its ends); its arrival time fixes the
// safe interval of the pose it reaches, of which the earliest arrival is kept.
//
// Costs are seconds of flight (at constant speed, path length), the heuristic the straight
// distance through the remaining waypoints over the speed. A waypoint counts as reached anywhere
// within the acceptance radius, so the heuristic may overstate the rest by that radius's flight
// (1.6 s) a waypoint: the first plan popped is the quickest to the mission's end, or to the
// horizon, with respect to the obstacles as given, to within that. (The admissible estimate,
// the distance less the radius, was tried: its searches ran out of nodes far more often, and
// `cooperative` lost UAVs at 32 in the 500 m field that it keeps with this one.) A right turn
// costs nothing more, a left one a millisecond: the rules of the air break ties. Two things
// differ from the paper, both because a fixed-wing UAV cannot wait. (1) There is no wait action, so
// a UAV can reach a pose later only by a longer way, and an earlier arrival in a safe interval no
// longer dominates a later one in every case (the later one may slip behind an obstacle that the
// earlier one meets): keeping the earliest is SIPP's rule, kept for its small search space, and the
// plan is optimal among plans that enter each (pose, interval) at the earliest time the search
// found. (2) Beyond the horizon the obstacles are not known, so a pose reached at the horizon ends
// the search, costed by the heuristic: the rest of the way is taken as clear.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "plan/best_first_search.hpp"
#include "planners/sipp/kinematic_lattice.hpp"
#include "planners/sipp/moving_obstacle.hpp"
#include "planners/sipp/obstacle_index.hpp"
#include "planners/sipp/safe_intervals.hpp"
#include "world/field.hpp"

namespace uavca {

struct SippState {
  Vec2 position_m;
  double time_s = 0.0;
  std::int16_t interval = 0;
  std::int8_t heading = -1;  // lattice heading; -1 at the start, which is off the lattice
  std::uint8_t leg = 0;      // waypoints reached: targets[leg] is the one flown to
};

struct SippQuery {
  const Field* field = nullptr;
  Pose start;
  UavSpec spec;
  double step_s = 1.0;
  std::span<const Vec2> targets;  // the goal, then the rest of the mission
  double acceptance_radius_m = 10.0;
  std::span<const MovingObstacle> obstacles;
  double horizon_s = 35.0;
  double resolution_m = 2.5;  // poses closer than this (same heading) are one configuration
  std::size_t node_limit = 5000;
};

struct SippPlan {
  SearchOutcome outcome = SearchOutcome::kExhausted;
  bool complete = false;  // it reaches the mission's end or the horizon
  // The poses flown through after the start, in order, each with its arrival time. When no
  // plan was found: the one that stays clear the longest.
  std::vector<SippState> states;
  std::size_t nodes_expanded = 0;
};

class SippSearch {
 public:
  [[nodiscard]] SippPlan plan(const SippQuery& query);
  // When no plan keeps the obstacles' full radii, a plan that keeps a half or a quarter of
  // them is better than the longest clear path at full radius, which may be a few metres long
  // (the crash distance is 4.11 m; the radii are 12-20 m): it searches again at those. A plan
  // found so is still a fallback (kNoPath), and carries its path; with none, the path that
  // stays clear of the quarter-radius discs the longest, which keeps the UAV out of a crash
  // longer than any path clear of the full discs for a shorter while. `obstacles` are those of
  // `query`, scaled and restored.
  [[nodiscard]] SippPlan plan_or_relax(const SippQuery& query, std::span<MovingObstacle> obstacles);
  // The search's memory (its node table and heap, the obstacle index, the safe intervals) is
  // the thread's (plan/thread_scratch.hpp), shared by every SIPP search on it.
};

}  // namespace uavca
