#include "sim/metric_columns.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <stdexcept>
#include <type_traits>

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

// How a field's type is a column's value, both ways.
template <class T>
struct FieldValue;

template <class T>
requires std::is_integral_v<T> &&(!std::is_same_v<T, bool>)struct FieldValue<T> {
  static ColumnValue get(T v, bool) { return std::int64_t(v); }
  static T set(const ColumnValue& v, bool) {
    if (const auto* i = std::get_if<std::int64_t>(&v)) return T(*i);
    throw std::invalid_argument("expected an integer");
  }
};

template <>
struct FieldValue<bool> {
  static ColumnValue get(bool v, bool) { return std::int64_t(v ? 1 : 0); }
  static bool set(const ColumnValue& v, bool) {
    return FieldValue<std::int64_t>::set(v, false) != 0;
  }
};

// A real; a nullable one is empty when infinite (the least separation with one UAV).
template <>
struct FieldValue<double> {
  static ColumnValue get(double v, bool) {
    return std::isfinite(v) ? ColumnValue(v) : ColumnValue();
  }
  static double set(const ColumnValue& v, bool nullable) {
    if (const auto* d = std::get_if<double>(&v)) return *d;
    if (const auto* i = std::get_if<std::int64_t>(&v)) return double(*i);
    if (nullable && std::holds_alternative<std::monostate>(v)) {
      return std::numeric_limits<double>::infinity();
    }
    throw std::invalid_argument("expected a number");
  }
};

template <class T>
struct FieldValue<std::optional<T>> {
  static ColumnValue get(const std::optional<T>& v, bool) {
    return v ? FieldValue<T>::get(*v, false) : ColumnValue();
  }
  static std::optional<T> set(const ColumnValue& v, bool) {
    if (std::holds_alternative<std::monostate>(v)) return std::nullopt;
    return FieldValue<T>::set(v, false);
  }
};

// A text; a nullable one is empty when it says nothing.
template <>
struct FieldValue<std::string> {
  static ColumnValue get(const std::string& v, bool nullable) {
    return nullable && v.empty() ? ColumnValue() : ColumnValue(v);
  }
  static std::string set(const ColumnValue& v, bool nullable) {
    if (const auto* t = std::get_if<std::string>(&v)) return *t;
    if (nullable && std::holds_alternative<std::monostate>(v)) return {};
    throw std::invalid_argument("expected a text");
  }
};

template <>
struct FieldValue<CrashRule> {
  static ColumnValue get(CrashRule v, bool) { return std::string(to_string(v)); }
  static CrashRule set(const ColumnValue& v, bool) {
    const std::string text = FieldValue<std::string>::set(v, false);
    for (const CrashRule r : {CrashRule::kDistance, CrashRule::kCell, CrashRule::kSampled}) {
      if (to_string(r) == text) return r;
    }
    throw std::invalid_argument("'" + text + "' is not a crash rule");
  }
};

template <class T>
inline constexpr bool kIsOptional = false;
template <class T>
inline constexpr bool kIsOptional<std::optional<T>> = true;

// A column that is one field of its row, read and set through it; an optional field is
// nullable, and so is any other that `nullable` says.
template <auto Field>
struct MemberField;
template <class Row, class T, T Row::*Field>
struct MemberField<Field> {
  template <bool kNullable>
  static ColumnValue get(const Row& row) {
    return FieldValue<T>::get(row.*Field, kNullable);
  }
  template <bool kNullable>
  static void set(Row& row, const ColumnValue& v) {
    row.*Field = FieldValue<T>::set(v, kNullable);
  }
  using RowType = Row;
  static constexpr bool kAlwaysNullable = kIsOptional<T>;
};

template <auto Field, bool kExtraNullable = false>
MetricColumn<typename MemberField<Field>::RowType> member_column(
    std::string_view name, std::string_view unit, ColumnType type, bool deterministic,
    std::string_view description, std::string_view json_key, std::string_view sql_constraint = {}) {
  using M = MemberField<Field>;
  constexpr bool nullable = M::kAlwaysNullable || kExtraNullable;
  return {name,
          unit,
          type,
          deterministic,
          description,
          &M::template get<nullable>,
          &M::template set<nullable>,
          nullable,
          json_key,
          true,
          sql_constraint};
}

constexpr auto kInt = ColumnType::kInteger;
constexpr auto kReal = ColumnType::kReal;
constexpr auto kText = ColumnType::kText;
constexpr auto kBool = ColumnType::kBool;

}  // namespace

std::span<const RunColumn> run_metric_columns() {
  using M = RunMetrics;
  static const RunColumn columns[] = {
      [] {
        auto c = member_column<&M::uav_count>("uavs_total", "UAVs", kInt, true, "UAVs in the run",
                                              "uavs_total");
        c.stored = false;  // the run key's own column
        return c;
      }(),
      member_column<&M::crash_rule>("crash_rule", "", kText, true,
                                    "`distance`, `sampled` or `cell`", "crash_rule", "NOT NULL"),
      member_column<&M::crashes>("crashes", "pairs", kInt, true,
                                 "crash events: pairs of UAVs that crashed", "crashes"),
      member_column<&M::crashed_uavs>("crashed_uavs", "UAVs", kInt, true, "UAVs removed by crashes",
                                      "crashed_uavs"),
      member_column<&M::conflicts>(
          "conflicts", "pair-steps", kInt, true,
          "at every decision step, the airborne pairs closer than the conflict "
          "distance, summed over the run (thesis 4.1 b)",
          "conflicts"),
      member_column<&M::survival_rate>("survival_rate", "", kReal, true,
                                       "(UAVs - crashed UAVs) / UAVs", "survival_rate"),
      member_column<&M::deviation_ratio_mean>(
          "deviation_ratio_mean", "", kReal, true,
          "flown length / straight legs, mean over the UAVs that completed",
          "deviation_ratio_mean"),
      member_column<&M::deviation_ratio_max>(
          "deviation_ratio_max", "", kReal, true,
          "flown length / straight legs, largest of the UAVs that completed",
          "deviation_ratio_max"),
      member_column<&M::deviation_ratio_pooled>(
          "deviation_ratio_pooled", "", kReal, true,
          "total flown length / total straight legs of the UAVs that completed: a mission of a "
          "few metres weighs only its length",
          "deviation_ratio_pooled"),
      member_column<&M::min_separation_m, true>("min_separation_m", "m", kReal, true,
                                                "least distance between two airborne UAVs, ever",
                                                "min_separation_m"),
      member_column<&M::missions_completed>("missions_completed", "UAVs", kInt, true,
                                            "UAVs that reached all their waypoints",
                                            "missions_completed"),
      member_column<&M::time_to_complete_s_mean>("time_to_complete_s_mean", "s", kReal, true,
                                                 "mean mission completion time of those UAVs",
                                                 "time_to_complete_s_mean"),
      member_column<&M::duration_s>("duration_s", "s", kReal, true,
                                    "simulated time until no UAV was left in the air",
                                    "duration_s"),
      member_column<&M::planner_calls>("planner_calls", "calls", kInt, true, "re-plans asked for",
                                       "planner_calls"),
      member_column<&M::plan_time_ms_p50>("plan_time_ms_p50", "ms", kReal, false,
                                          "wall time of one planner call, median",
                                          "plan_time_ms_p50"),
      member_column<&M::plan_time_ms_p99>("plan_time_ms_p99", "ms", kReal, false,
                                          "wall time of one planner call, 99th percentile",
                                          "plan_time_ms_p99"),
      member_column<&M::plan_time_ms_max>("plan_time_ms_max", "ms", kReal, false,
                                          "wall time of one planner call, largest",
                                          "plan_time_ms_max"),
      member_column<&M::nodes_expanded>(
          "nodes_expanded", "nodes", kInt, true,
          "search nodes expanded, summed; null for a velocity policy, which does not search",
          "nodes_expanded"),
      member_column<&M::policy_work>("policy_work", "per policy_work_unit", kInt, true,
                                     "what a velocity policy counted to decide, summed, in its "
                                     "policy_work_unit; null for a path planner",
                                     "policy_work"),
      member_column<&M::policy_work_unit, true>(
          "policy_work_unit", "", kText, true,
          "what policy_work counts: `half-planes` (orca: one per neighbour), `force terms` (apf, "
          "force-field: one per intruder), `closest approaches` (pca: one per intruder and "
          "heading tried), `value backups` (mdp: one per intruder on its grid and manoeuvre); "
          "null for a path planner",
          "policy_work_unit"),
      member_column<&M::fallbacks>("fallbacks", "calls", kInt, true,
                                   "planner calls that ran out of budget or found no path",
                                   "fallbacks"),
      member_column<&M::boundary_clamps>("boundary_clamps", "ticks", kInt, true,
                                         "ticks on which a UAV was held at the field's edge",
                                         "boundary_clamps"),
  };
  return columns;
}

namespace {

ColumnValue optional(const std::optional<double>& v) { return v ? ColumnValue(*v) : ColumnValue(); }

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

// A column worked out from the waypoint passes, which the result JSON holds as they are.
UavColumn from_passes(std::string_view name, std::string_view unit, ColumnType type,
                      std::string_view description, ColumnValue (*value)(const UavOutcome&)) {
  return {name, unit, type, true, description, value, nullptr, true, "", true, ""};
}

}  // namespace

std::span<const UavColumn> uav_metric_columns() {
  using U = UavOutcome;
  static const UavColumn columns[] = {
      member_column<&U::id>("uav_id", "", kText, true, "the UAV's id in the scenario", "id",
                            "NOT NULL"),
      member_column<&U::crashed>("crashed", "", kBool, true, "whether it crashed", "crashed"),
      member_column<&U::crash_time_s>("crash_time_s", "s", kReal, true, "when it crashed",
                                      "crash_time_s"),
      member_column<&U::waypoints_reached>("waypoints_reached", "waypoints", kInt, true,
                                           "waypoints counted as reached", "waypoints_reached"),
      member_column<&U::waypoints_total>("waypoints_total", "waypoints", kInt, true,
                                         "waypoints of its mission", "waypoints_total"),
      member_column<&U::completed>("completed", "", kBool, true,
                                   "whether it reached all its waypoints", "completed"),
      member_column<&U::completion_time_s>("completion_time_s", "s", kReal, true,
                                           "when it reached its last waypoint",
                                           "completion_time_s"),
      member_column<&U::distance_flown_m>("distance_flown_m", "m", kReal, true, "length flown",
                                          "distance_flown_m"),
      member_column<&U::straight_length_m>("straight_length_m", "m", kReal, true,
                                           "straight legs from its start through its waypoints",
                                           "straight_length_m"),
      member_column<&U::deviation_ratio>("deviation_ratio", "", kReal, true,
                                         "flown length / straight legs, for a finished mission",
                                         "deviation_ratio"),
      member_column<&U::planner_calls>("planner_calls", "calls", kInt, true,
                                       "re-plans asked of its planner", "planner_calls"),
      member_column<&U::fallbacks>("fallbacks", "calls", kInt, true,
                                   "of those, out of budget or with no path", "fallbacks"),
      member_column<&U::cooperative>("cooperative", "", kBool, true,
                                     "false: it flew its mission and never avoided", "cooperative",
                                     "NOT NULL DEFAULT 1"),
      from_passes("waypoint_miss_max_m", "m", kReal,
                  "the farthest it was from a waypoint when it counted as reached",
                  &waypoint_miss_max_m),
      from_passes("waypoint_misses_m", "m", kText,
                  "every waypoint's miss distance in order, to the millimetre, separated by spaces",
                  &waypoint_misses_m),
  };
  return columns;
}

}  // namespace uavca
