#pragma once
// What a run measures (thesis 4.1, SPEC 5), per run and per UAV.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/vec2.hpp"
#include "sim/sim_params.hpp"

namespace uavca {

struct CrashEvent {
  double time_s = 0.0;
  std::string uav_a;
  std::string uav_b;
  Vec2 position_m;        // midway between the two at the crash
  double distance_m = 0;  // their least distance (0 for a same-cell crash under the cell rule)
};

// A waypoint counted as reached: when, and how far from it the UAV then was.
struct WaypointPass {
  double time_s = 0.0;
  double miss_m = 0.0;
};

struct UavOutcome {
  std::string id;
  bool cooperative = true;  // false: it never avoided (UavMission::cooperative)
  bool crashed = false;
  std::optional<double> crash_time_s;
  int waypoints_reached = 0;
  int waypoints_total = 0;
  std::vector<WaypointPass> waypoint_passes;  // one per waypoint reached, in order
  bool completed = false;
  std::optional<double> completion_time_s;
  double distance_flown_m = 0.0;
  double straight_length_m = 0.0;
  // Flown length (plus what it was short of its last waypoint on reaching it) over the
  // straight legs through its waypoints; only for a finished mission (a crashed or unfinished
  // UAV has no achieved distance to compare with).
  std::optional<double> deviation_ratio;
  std::int64_t planner_calls = 0;
  std::int64_t fallbacks = 0;
};

struct RunMetrics {
  std::string planner;
  CrashRule crash_rule = CrashRule::kDistance;
  int uav_count = 0;
  int crashes = 0;       // crash events (pairs)
  int crashed_uavs = 0;  // UAVs removed by crashes
  // Pair-steps within the conflict distance: at every decision step, the number of alive pairs
  // that close, summed over the run (thesis 4.1 b).
  std::int64_t conflicts = 0;
  double survival_rate = 1.0;
  std::optional<double> deviation_ratio_mean;
  std::optional<double> deviation_ratio_max;
  // A time as the metrics and traces write it: to the nanosecond, so that a sum or product of
  // 0.1 s ticks reads 12.7, not 12.700000000000001.
  [[nodiscard]] double to_written_time_s(double time_s);

  // Total flown over total straight length of the UAVs that completed: a mission of a few
  // metres, whose ratio can be anything, weighs only its length (deviation_ratio_mean, SPEC 5,
  // weighs it as much as a long one).
  std::optional<double> deviation_ratio_pooled;
  // Least distance between any two airborne UAVs, ever; infinite with fewer than two UAVs.
  double min_separation_m = 0.0;
  int missions_completed = 0;
  std::optional<double> time_to_complete_s_mean;
  double duration_s = 0.0;  // simulated time until every UAV finished, crashed or timed out
  std::int64_t planner_calls = 0;
  double plan_time_ms_p50 = 0.0;
  double plan_time_ms_p99 = 0.0;
  double plan_time_ms_max = 0.0;
  // Search nodes expanded, summed: a path planner's work; none for a velocity policy, which
  // does not search.
  std::optional<std::int64_t> nodes_expanded = 0;
  // What a velocity policy counted to decide (PolicyResult::work), summed, and what that is
  // (its work unit: "half-planes", ...); none, and empty, for a path planner.
  std::optional<std::int64_t> policy_work;
  std::string policy_work_unit;
  std::int64_t fallbacks = 0;
  // Ticks on which a UAV would have left the field and was held at its edge (expected 0 for
  // generated scenarios; a hand-written start at the edge pointing out can cause it).
  std::int64_t boundary_clamps = 0;
  std::vector<CrashEvent> crash_events;
  std::vector<UavOutcome> uavs;
};

// A time as the metrics and traces write it: to the nanosecond, so that a sum or product of
// 0.1 s ticks reads 12.7, not 12.700000000000001.
[[nodiscard]] double to_written_time_s(double time_s);

// Total flown over total straight length of the UAVs with a deviation ratio, in their order;
// none without one. Summed as ratio x straight length, so that the results store, which keeps
// both per UAV, recomputes a run's value bit for bit.
[[nodiscard]] std::optional<double> pooled_deviation_ratio(const std::vector<UavOutcome>& uavs);

// Nearest-rank percentile (q in [0, 1]) of unsorted samples; 0 for none.
[[nodiscard]] double percentile(std::vector<double> samples, double q);

}  // namespace uavca
