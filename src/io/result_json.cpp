#include "io/result_json.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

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

// A column's value from the result JSON, by the column's type.
ColumnValue column_value_of(const json& v, ColumnType type) {
  if (v.is_null()) return {};
  switch (type) {
    case ColumnType::kInteger:
      return v.get<std::int64_t>();
    case ColumnType::kBool:
      return std::int64_t(v.get<bool>() ? 1 : 0);
    case ColumnType::kReal:
      return v.get<double>();
    case ColumnType::kText:
      break;
  }
  return v.get<std::string>();
}

// The row's fields from the columns of the metric schema that the result JSON holds.
template <class Row>
void read_columns(const json& in, std::span<const MetricColumn<Row>> columns, Row& row) {
  for (const auto& c : columns) {
    if (c.json_key.empty() || c.assign == nullptr) continue;
    const std::string key(c.json_key);
    try {
      c.assign(row, column_value_of(in.at(key), c.type));
    } catch (const std::invalid_argument& e) {
      throw InputError("malformed run metrics: " + key + ": " + e.what());
    }
  }
}

}  // namespace

RunMetrics metrics_from_json(const json& j) {
  try {
    RunMetrics m;
    m.planner = j.at("planner").get<std::string>();
    read_columns(j, run_metric_columns(), m);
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
      read_columns(u, uav_metric_columns(), o);
      for (const auto& w : u.at("waypoint_passes")) {
        o.waypoint_passes.push_back({w.at("time_s").get<double>(), w.at("miss_m").get<double>()});
      }
      m.uavs.push_back(std::move(o));
    }
    return m;
  } catch (const json::exception& e) {
    throw InputError(std::string("malformed run metrics: ") + e.what());
  }
}

}  // namespace uavca
