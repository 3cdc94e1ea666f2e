#include "io/trace_json.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/angle.hpp"
#include "io/result_json.hpp"

namespace uavca {
namespace {

using nlohmann::json;

// Millimetres and millidegrees: finer than anything the simulation resolves, and compact.
double mm(double v) { return std::round(v * 1000.0) / 1000.0; }

}  // namespace

std::string trace_to_json(const Scenario& scenario, const Preset& preset, const RunMetrics& metrics,
                          const Trace& trace) {
  json params = json::object();
  for (const auto& p : preset.describe()) params[p.name] = p.value;

  json uavs = json::array();
  for (std::size_t i = 0; i < scenario.uavs.size(); ++i) {
    const UavMission& m = scenario.uavs[i];
    json t = json::array(), x = json::array(), y = json::array(), h = json::array(),
         phase = json::array();
    for (const auto& s : trace.samples[i]) {
      t.push_back(mm(s.time_s));
      x.push_back(mm(s.position_m.x));
      y.push_back(mm(s.position_m.y));
      h.push_back(mm(rad_to_deg(s.heading_rad)));
      phase.push_back(to_string(s.phase));
    }
    json wps = json::array();
    for (const Vec2 w : m.waypoints) wps.push_back({w.x, w.y});
    uavs.push_back(
        {{"id", m.id},
         {"start", {m.start.x, m.start.y}},
         {"waypoints", std::move(wps)},
         {"speed_mps", m.spec.speed_mps},
         {"max_turn_rate_dps", rad_to_deg(m.spec.max_turn_rate_rad_s)},
         {"samples", {{"t", t}, {"x", x}, {"y", y}, {"heading_deg", h}, {"phase", phase}}}});
  }
  json plans = json::array();
  for (const auto& p : trace.plans) {
    json path = json::array();
    for (const Vec2 q : p.path_m) path.push_back({mm(q.x), mm(q.y)});
    json plan = {{"t", mm(p.time_s)},
                 {"uav", scenario.uavs[p.uav].id},
                 {"status", to_string(p.status)},
                 {"path", std::move(path)}};
    if (!p.dangerous_cells_by_step.empty()) {
      json steps = json::array();
      for (const auto& cells : p.dangerous_cells_by_step) {
        json step = json::array();
        for (const Cell c : cells) step.push_back({c.ix, c.iy});
        steps.push_back(std::move(step));
      }
      plan["danger"] = std::move(steps);
    }
    plans.push_back(std::move(plan));
  }
  json doc = {{"format", "uavca-trace"},
              {"version", kTraceFormatVersion},
              {"planner", metrics.planner},
              {"preset", preset.name},
              {"tick_s", trace.tick_s},
              {"field", {{"size_m", scenario.field.size_m}, {"cell_m", scenario.field.cell_m}}},
              {"params", std::move(params)},
              {"uavs", std::move(uavs)},
              {"plans", std::move(plans)},
              {"metrics", metrics_to_json(metrics)}};
  return doc.dump() + "\n";
}

}  // namespace uavca
