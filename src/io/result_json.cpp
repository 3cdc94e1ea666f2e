#include "io/result_json.hpp"

#include <cmath>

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
    uavs.push_back({{"id", u.id},
                    {"crashed", u.crashed},
                    {"crash_time_s", optional_number(u.crash_time_s)},
                    {"waypoints_reached", u.waypoints_reached},
                    {"waypoints_total", u.waypoints_total},
                    {"completed", u.completed},
                    {"completion_time_s", optional_number(u.completion_time_s)},
                    {"distance_flown_m", u.distance_flown_m},
                    {"straight_length_m", u.straight_length_m},
                    {"deviation_ratio", optional_number(u.deviation_ratio)},
                    {"planner_calls", u.planner_calls},
                    {"fallbacks", u.fallbacks}});
  }
  return {{"planner", m.planner},
          {"crash_rule", m.crash_rule == CrashRule::kCell ? "cell" : "distance"},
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

}  // namespace uavca
