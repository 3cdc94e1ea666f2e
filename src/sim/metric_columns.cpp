#include "sim/metric_columns.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

namespace uavca {

std::string_view to_string(ColumnType type) {
  switch (type) {
    case ColumnType::kInteger:
      return "integer";
    case ColumnType::kReal:
      return "real";
    case ColumnType::kText:
      return "text";
    case ColumnType::kBool:
      return "bool";
  }
  return "unknown";
}

std::string_view sql_type(ColumnType type) {
  switch (type) {
    case ColumnType::kReal:
      return "REAL";
    case ColumnType::kText:
      return "TEXT";
    case ColumnType::kInteger:
    case ColumnType::kBool:
      break;
  }
  return "INTEGER";
}

namespace {

ColumnValue integer(std::int64_t v) { return v; }
ColumnValue boolean(bool v) { return std::int64_t(v ? 1 : 0); }
// A real, or nothing for an infinite one (the least separation with one UAV).
ColumnValue real(double v) { return std::isfinite(v) ? ColumnValue(v) : ColumnValue(); }
ColumnValue optional(const std::optional<double>& v) { return v ? ColumnValue(*v) : ColumnValue(); }
ColumnValue optional_integer(const std::optional<std::int64_t>& v) {
  return v ? ColumnValue(*v) : ColumnValue();
}
// A text, or nothing for an empty one.
ColumnValue text_or_null(const std::string& v) {
  return v.empty() ? ColumnValue() : ColumnValue(v);
}

constexpr auto kInt = ColumnType::kInteger;
constexpr auto kReal = ColumnType::kReal;
constexpr auto kText = ColumnType::kText;
constexpr auto kBool = ColumnType::kBool;

}  // namespace

std::span<const RunColumn> run_metric_columns() {
  using M = RunMetrics;
  static const RunColumn columns[] = {
      {"uavs_total", "UAVs", kInt, true, "UAVs in the run",
       [](const M& m) { return integer(m.uav_count); }, "uavs_total", /*stored=*/false},
      {"crash_rule", "", kText, true, "`distance`, `sampled` or `cell`",
       [](const M& m) { return ColumnValue(std::string(to_string(m.crash_rule))); }, "crash_rule",
       true, "NOT NULL"},
      {"crashes", "pairs", kInt, true, "crash events: pairs of UAVs that crashed",
       [](const M& m) { return integer(m.crashes); }, "crashes"},
      {"crashed_uavs", "UAVs", kInt, true, "UAVs removed by crashes",
       [](const M& m) { return integer(m.crashed_uavs); }, "crashed_uavs"},
      {"conflicts", "pair-steps", kInt, true,
       "at every decision step, the airborne pairs closer than the conflict distance, summed "
       "over the run (thesis 4.1 b)",
       [](const M& m) { return integer(m.conflicts); }, "conflicts"},
      {"survival_rate", "", kReal, true, "(UAVs - crashed UAVs) / UAVs",
       [](const M& m) { return real(m.survival_rate); }, "survival_rate"},
      {"deviation_ratio_mean", "", kReal, true,
       "flown length / straight legs, mean over the UAVs that completed",
       [](const M& m) { return optional(m.deviation_ratio_mean); }, "deviation_ratio_mean"},
      {"deviation_ratio_max", "", kReal, true,
       "flown length / straight legs, largest of the UAVs that completed",
       [](const M& m) { return optional(m.deviation_ratio_max); }, "deviation_ratio_max"},
      {"min_separation_m", "m", kReal, true, "least distance between two airborne UAVs, ever",
       [](const M& m) { return real(m.min_separation_m); }, "min_separation_m"},
      {"missions_completed", "UAVs", kInt, true, "UAVs that reached all their waypoints",
       [](const M& m) { return integer(m.missions_completed); }, "missions_completed"},
      {"time_to_complete_s_mean", "s", kReal, true, "mean mission completion time of those UAVs",
       [](const M& m) { return optional(m.time_to_complete_s_mean); }, "time_to_complete_s_mean"},
      {"duration_s", "s", kReal, true, "simulated time until no UAV was left in the air",
       [](const M& m) { return real(m.duration_s); }, "duration_s"},
      {"planner_calls", "calls", kInt, true, "re-plans asked for",
       [](const M& m) { return integer(m.planner_calls); }, "planner_calls"},
      {"plan_time_ms_p50", "ms", kReal, false, "wall time of one planner call, median",
       [](const M& m) { return real(m.plan_time_ms_p50); }, "plan_time_ms_p50"},
      {"plan_time_ms_p99", "ms", kReal, false, "wall time of one planner call, 99th percentile",
       [](const M& m) { return real(m.plan_time_ms_p99); }, "plan_time_ms_p99"},
      {"plan_time_ms_max", "ms", kReal, false, "wall time of one planner call, largest",
       [](const M& m) { return real(m.plan_time_ms_max); }, "plan_time_ms_max"},
      {"nodes_expanded", "nodes", kInt, true,
       "search nodes expanded, summed; null for a velocity policy, which does not search",
       [](const M& m) { return optional_integer(m.nodes_expanded); }, "nodes_expanded"},
      {"policy_work", "per policy_work_unit", kInt, true,
       "what a velocity policy counted to decide, summed, in its policy_work_unit; null for a "
       "path planner",
       [](const M& m) { return optional_integer(m.policy_work); }, "policy_work"},
      {"policy_work_unit", "", kText, true,
       "what policy_work counts: `half-planes` (orca: one per neighbour), `force terms` (apf, "
       "force-field: one per intruder), `closest approaches` (pca: one per intruder and heading "
       "tried), `value backups` (mdp: one per intruder on its grid and manoeuvre); null for a "
       "path planner",
       [](const M& m) { return text_or_null(m.policy_work_unit); }, "policy_work_unit"},
      {"fallbacks", "calls", kInt, true, "planner calls that ran out of budget or found no path",
       [](const M& m) { return integer(m.fallbacks); }, "fallbacks"},
      {"boundary_clamps", "ticks", kInt, true, "ticks on which a UAV was held at the field's edge",
       [](const M& m) { return integer(m.boundary_clamps); }, "boundary_clamps"},
  };
  return columns;
}

namespace {

// The farthest a UAV was from a waypoint when it counted as reached.
ColumnValue waypoint_miss_max_m(const UavOutcome& u) {
  std::optional<double> most;
  for (const WaypointPass& w : u.waypoint_passes) most = std::max(most.value_or(0.0), w.miss_m);
  return optional(most);
}

// Every miss distance in order, to the millimetre, separated by spaces.
ColumnValue waypoint_misses_m(const UavOutcome& u) {
  std::string out;
  for (const WaypointPass& w : u.waypoint_passes) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%s%.3f", out.empty() ? "" : " ", w.miss_m);
    out += buf;
  }
  return out;
}

}  // namespace

std::span<const UavColumn> uav_metric_columns() {
  using U = UavOutcome;
  static const UavColumn columns[] = {
      {"uav_id", "", kText, true, "the UAV's id in the scenario",
       [](const U& u) { return ColumnValue(u.id); }, "id", true, "NOT NULL"},
      {"crashed", "", kBool, true, "whether it crashed",
       [](const U& u) { return boolean(u.crashed); }, "crashed"},
      {"crash_time_s", "s", kReal, true, "when it crashed",
       [](const U& u) { return optional(u.crash_time_s); }, "crash_time_s"},
      {"waypoints_reached", "waypoints", kInt, true, "waypoints counted as reached",
       [](const U& u) { return integer(u.waypoints_reached); }, "waypoints_reached"},
      {"waypoints_total", "waypoints", kInt, true, "waypoints of its mission",
       [](const U& u) { return integer(u.waypoints_total); }, "waypoints_total"},
      {"completed", "", kBool, true, "whether it reached all its waypoints",
       [](const U& u) { return boolean(u.completed); }, "completed"},
      {"completion_time_s", "s", kReal, true, "when it reached its last waypoint",
       [](const U& u) { return optional(u.completion_time_s); }, "completion_time_s"},
      {"distance_flown_m", "m", kReal, true, "length flown",
       [](const U& u) { return real(u.distance_flown_m); }, "distance_flown_m"},
      {"straight_length_m", "m", kReal, true, "straight legs from its start through its waypoints",
       [](const U& u) { return real(u.straight_length_m); }, "straight_length_m"},
      {"deviation_ratio", "", kReal, true, "flown length / straight legs, for a finished mission",
       [](const U& u) { return optional(u.deviation_ratio); }, "deviation_ratio"},
      {"planner_calls", "calls", kInt, true, "re-plans asked of its planner",
       [](const U& u) { return integer(u.planner_calls); }, "planner_calls"},
      {"fallbacks", "calls", kInt, true, "of those, out of budget or with no path",
       [](const U& u) { return integer(u.fallbacks); }, "fallbacks"},
      {"cooperative", "", kBool, true, "false: it flew its mission and never avoided",
       [](const U& u) { return boolean(u.cooperative); }, "cooperative", true,
       "NOT NULL DEFAULT 1"},
      {"waypoint_miss_max_m", "m", kReal, true,
       "the farthest it was from a waypoint when it counted as reached", &waypoint_miss_max_m, "",
       true, ""},
      {"waypoint_misses_m", "m", kText, true,
       "every waypoint's miss distance in order, to the millimetre, separated by spaces",
       &waypoint_misses_m, "", true, ""},
  };
  return columns;
}

}  // namespace uavca
