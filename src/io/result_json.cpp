#include "io/result_json.hpp"

#include <cmath>
#include <limits>
#include <optional>

#include "core/error.hpp"

namespace uavca {
namespace {

using nlohmann::json;

json optional_number(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }
json finite_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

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
    uavs.push_back({{"id", u.id},
                    {"cooperative", u.cooperative},
                    {"crashed", u.crashed},
                    {"crash_time_s", optional_number(u.crash_time_s)},
                    {"waypoints_reached", u.waypoints_reached},
                    {"waypoints_total", u.waypoints_total},
                    {"waypoint_passes", std::move(passes)},
                    {"completed", u.completed},
                    {"completion_time_s", optional_number(u.completion_time_s)},
                    {"distance_flown_m", u.distance_flown_m},
                    {"straight_length_m", u.straight_length_m},
                    {"deviation_ratio", optional_number(u.deviation_ratio)},
                    {"planner_calls", u.planner_calls},
                    {"fallbacks", u.fallbacks}});
  }
  return {{"planner", m.planner},
          {"crash_rule", std::string(to_string(m.crash_rule))},
          {"uavs_total", m.uav_count},
          {"crashes", m.crashes},
          {"crashed_uavs", m.crashed_uavs},
          {"conflicts", m.conflicts},
          {"survival_rate", m.survival_rate},
          {"deviation_ratio_mean", optional_number(m.deviation_ratio_mean)},
          {"deviation_ratio_max", optional_number(m.deviation_ratio_max)},
          {"min_separation_m", finite_or_null(m.min_separation_m)},
          {"missions_completed", m.missions_completed},
          {"time_to_complete_s_mean", optional_number(m.time_to_complete_s_mean)},
          {"duration_s", m.duration_s},
          {"planner_calls", m.planner_calls},
          {"plan_time_ms_p50", m.plan_time_ms_p50},
          {"plan_time_ms_p99", m.plan_time_ms_p99},
          {"plan_time_ms_max", m.plan_time_ms_max},
          {"nodes_expanded", m.nodes_expanded},
          {"fallbacks", m.fallbacks},
          {"boundary_clamps", m.boundary_clamps},
          {"crash_events", std::move(crashes)},
          {"uavs", std::move(uavs)}};
}

namespace {

std::optional<double> optional_of(const json& v) {
  return v.is_null() ? std::nullopt : std::optional<double>(v.get<double>());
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
    m.nodes_expanded = j.at("nodes_expanded").get<std::int64_t>();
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
