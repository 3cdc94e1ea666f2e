#include "io/result_json.hpp"

#include <cmath>
#include <limits>
#include <optional>

#include "core/error.hpp"
#include "sim/metric_columns.hpp"

namespace uavca {
namespace {

using nlohmann::json;

json json_of(const ColumnValue& v, ColumnType type) {
  if (const auto* i = std::get_if<std::int64_t>(&v)) {
    return type == ColumnType::kBool ? json(*i != 0) : json(*i);
  }
  if (const auto* d = std::get_if<double>(&v)) return *d;
  if (const auto* t = std::get_if<std::string>(&v)) return *t;
  return nullptr;
}

// The columns of the metric schema that the result JSON holds, into `out`.
template <class Row>
void put_columns(json& out, std::span<const MetricColumn<Row>> columns, const Row& row) {
  for (const auto& c : columns) {
    if (!c.json_key.empty()) out[std::string(c.json_key)] = json_of(c.value(row), c.type);
  }
}

}  // namespace

json metrics_to_json(const RunMetrics& m) {
  json crashes = json::array();
  for (const auto& c : m.crash_events) {
    crashes.push_back({{"time_s", c.time_s},
                       {"uav_a", c.uav_a},
                       {"uav_b", c.uav_b},
                       {"position_m", {c.position_m.x, c.position_m.y}},
                       {"distance_m", c.distance_m}});
  }
  json uavs = json::array();
  for (const auto& u : m.uavs) {
    json passes = json::array();
    for (const WaypointPass& w : u.waypoint_passes) {
      passes.push_back({{"time_s", w.time_s}, {"miss_m", w.miss_m}});
    }
    json uav = {{"waypoint_passes", std::move(passes)}};
    put_columns(uav, uav_metric_columns(), u);
    uavs.push_back(std::move(uav));
  }
  json out = {
      {"planner", m.planner}, {"crash_events", std::move(crashes)}, {"uavs", std::move(uavs)}};
  put_columns(out, run_metric_columns(), m);
  return out;
}

namespace {

std::optional<double> optional_of(const json& v) {
  return v.is_null() ? std::nullopt : std::optional<double>(v.get<double>());
}
std::optional<std::int64_t> optional_integer_of(const json& v) {
  return v.is_null() ? std::nullopt : std::optional<std::int64_t>(v.get<std::int64_t>());
}

}  // namespace

RunMetrics metrics_from_json(const json& j) {
  try {
    RunMetrics m;
    m.planner = j.at("planner").get<std::string>();
    const std::string rule = j.at("crash_rule").get<std::string>();
    m.crash_rule = rule == "cell"      ? CrashRule::kCell
                   : rule == "sampled" ? CrashRule::kSampled
                                       : CrashRule::kDistance;
    m.uav_count = j.at("uavs_total").get<int>();
    m.crashes = j.at("crashes").get<int>();
    m.crashed_uavs = j.at("crashed_uavs").get<int>();
    m.conflicts = j.at("conflicts").get<std::int64_t>();
    m.survival_rate = j.at("survival_rate").get<double>();
    m.deviation_ratio_mean = optional_of(j.at("deviation_ratio_mean"));
    m.deviation_ratio_max = optional_of(j.at("deviation_ratio_max"));
    m.min_separation_m = j.at("min_separation_m").is_null()
                             ? std::numeric_limits<double>::infinity()
                             : j.at("min_separation_m").get<double>();
    m.missions_completed = j.at("missions_completed").get<int>();
    m.time_to_complete_s_mean = optional_of(j.at("time_to_complete_s_mean"));
    m.duration_s = j.at("duration_s").get<double>();
    m.planner_calls = j.at("planner_calls").get<std::int64_t>();
    m.plan_time_ms_p50 = j.at("plan_time_ms_p50").get<double>();
    m.plan_time_ms_p99 = j.at("plan_time_ms_p99").get<double>();
    m.plan_time_ms_max = j.at("plan_time_ms_max").get<double>();
    m.nodes_expanded = optional_integer_of(j.at("nodes_expanded"));
    // Results of before velocity policies counted their own work have neither key.
    m.policy_work = optional_integer_of(j.value("policy_work", json()));
    m.policy_work_unit = j.value("policy_work_unit", json()).is_null()
                             ? std::string()
                             : j.at("policy_work_unit").get<std::string>();
    m.fallbacks = j.at("fallbacks").get<std::int64_t>();
    m.boundary_clamps = j.at("boundary_clamps").get<std::int64_t>();
    for (const auto& c : j.at("crash_events")) {
      m.crash_events.push_back(
          {c.at("time_s").get<double>(),
           c.at("uav_a").get<std::string>(),
           c.at("uav_b").get<std::string>(),
           {c.at("position_m")[0].get<double>(), c.at("position_m")[1].get<double>()},
           c.at("distance_m").get<double>()});
    }
    for (const auto& u : j.at("uavs")) {
      UavOutcome o;
      o.id = u.at("id").get<std::string>();
      o.cooperative = u.value("cooperative", true);  // results of before non-cooperative UAVs
      o.crashed = u.at("crashed").get<bool>();
      o.crash_time_s = optional_of(u.at("crash_time_s"));
      o.waypoints_reached = u.at("waypoints_reached").get<int>();
      o.waypoints_total = u.at("waypoints_total").get<int>();
      if (u.contains("waypoint_passes")) {  // results of before the passes were recorded
        for (const auto& w : u.at("waypoint_passes")) {
          o.waypoint_passes.push_back({w.at("time_s").get<double>(), w.at("miss_m").get<double>()});
        }
      }
      o.completed = u.at("completed").get<bool>();
      o.completion_time_s = optional_of(u.at("completion_time_s"));
      o.distance_flown_m = u.at("distance_flown_m").get<double>();
      o.straight_length_m = u.at("straight_length_m").get<double>();
      o.deviation_ratio = optional_of(u.at("deviation_ratio"));
      o.planner_calls = u.at("planner_calls").get<std::int64_t>();
      o.fallbacks = u.at("fallbacks").get<std::int64_t>();
      m.uavs.push_back(std::move(o));
    }
    return m;
  } catch (const json::exception& e) {
    throw InputError(std::string("malformed run metrics: ") + e.what());
  }
}

}  // namespace uavca
