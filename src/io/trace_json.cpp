#include "io/trace_json.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <tuple>

#include "core/angle.hpp"
#include "core/error.hpp"
#include "io/result_json.hpp"

namespace uavca {
namespace {

using nlohmann::json;

// Whether a document's "format" is "uavca-trace". Compared as JSON: value("format", "") throws
// when "format" is not a string.
bool says_trace(const json& doc) {
  const auto format = doc.find("format");
  return format != doc.end() && *format == "uavca-trace";
}

// Millimetres and millidegrees: finer than anything the simulation resolves, and compact.
double mm(double v) { return std::round(v * 1000.0) / 1000.0; }

// The samples, plans and dangerous grids are written as text directly: a thousand-UAV trace
// has millions of numbers, and a JSON tree of them would cost ten times the text's memory.
class Text {
 public:
  explicit Text(std::string& out) : out_(out) {}
  Text& raw(std::string_view s) {
    out_ += s;
    return *this;
  }
  Text& number(double v) {
    char buf[32];
    if (v == 0.0) v = 0.0;  // no "-0"
    const auto end = std::to_chars(buf, buf + sizeof buf, v).ptr;
    out_.append(buf, end);
    return *this;
  }
  Text& integer(long long v) {
    char buf[24];
    const auto end = std::to_chars(buf, buf + sizeof buf, v).ptr;
    out_.append(buf, end);
    return *this;
  }
  Text& value(const json& j) { return raw(j.dump()); }
  template <class F>
  Text& list(std::size_t n, F&& item) {
    out_ += '[';
    for (std::size_t i = 0; i < n; ++i) {
      if (i) out_ += ',';
      item(i);
    }
    out_ += ']';
    return *this;
  }
  Text& point(Vec2 p) { return raw("[").number(mm(p.x)).raw(",").number(mm(p.y)).raw("]"); }

 private:
  std::string& out_;
};

}  // namespace

std::optional<SampledApproach> closest_sampled_approach(const Trace& trace) {
  // Each UAV's positions by tick, as written (the tick of a sample is its written time over
  // tick_s, rounded); of two samples at one tick the later counts.
  struct AtTick {
    long long tick;
    Vec2 position_m;
  };
  std::vector<std::vector<AtTick>> tracks;
  long long first = std::numeric_limits<long long>::max();
  long long last = std::numeric_limits<long long>::min();
  for (const auto& samples : trace.samples) {
    auto& track = tracks.emplace_back();
    for (const TraceSample& s : samples) {
      const auto k = static_cast<long long>(std::nearbyint(mm(s.time_s) / trace.tick_s));
      const Vec2 p{mm(s.position_m.x), mm(s.position_m.y)};
      if (!track.empty() && track.back().tick == k) {
        track.back().position_m = p;
      } else {
        track.push_back({k, p});
      }
      first = std::min(first, k);
      last = std::max(last, k);
    }
  }
  // The least (distance, first UAV, second UAV, tick): a tick's UAVs sorted by x, each pair
  // measured only while their x are no farther apart than the least distance so far. A pair at
  // that distance always is (|dx| <= hypot(dx, dy)); the slack covers hypot's last bit.
  constexpr double kSlack_m = 1e-9;
  std::optional<std::tuple<double, std::size_t, std::size_t, long long>> best;
  Vec2 best_i, best_j;  // the best pair's positions
  std::vector<std::size_t> cursor(tracks.size(), 0);
  std::vector<std::pair<Vec2, std::size_t>> present;
  for (long long k = first; k <= last; ++k) {
    present.clear();
    for (std::size_t u = 0; u < tracks.size(); ++u) {
      while (cursor[u] < tracks[u].size() && tracks[u][cursor[u]].tick < k) ++cursor[u];
      if (cursor[u] < tracks[u].size() && tracks[u][cursor[u]].tick == k) {
        present.emplace_back(tracks[u][cursor[u]].position_m, u);
      }
    }
    std::sort(present.begin(), present.end(),
              [](const auto& a, const auto& b) { return a.first.x < b.first.x; });
    for (std::size_t a = 0; a < present.size(); ++a) {
      for (std::size_t b = a + 1; b < present.size(); ++b) {
        if (best && present[b].first.x - present[a].first.x > std::get<0>(*best) + kSlack_m) break;
        const auto [i, j] = std::minmax(present[a].second, present[b].second);
        const Vec2 pi = tracks[i][cursor[i]].position_m;
        const Vec2 pj = tracks[j][cursor[j]].position_m;
        const auto candidate = std::tuple{std::hypot(pj.x - pi.x, pj.y - pi.y), i, j, k};
        if (!best || candidate < *best) {
          best = candidate;
          best_i = pi;
          best_j = pj;
        }
      }
    }
  }
  if (!best) return std::nullopt;
  const auto [d, i, j, k] = *best;
  return SampledApproach{i,
                         j,
                         double(k) * trace.tick_s,
                         d,
                         {(best_i.x + best_j.x) / 2.0, (best_i.y + best_j.y) / 2.0}};
}

std::string trace_to_json(const Scenario& scenario, const Preset& preset, const RunMetrics& metrics,
                          const Trace& trace) {
  json params = json::object();
  for (const auto& p : preset.describe()) params[p.name] = p.value;

  std::string out;
  Text w(out);
  w.raw("{\"format\":\"uavca-trace\",\"version\":").integer(kTraceFormatVersion);
  w.raw(",\"planner\":").value(metrics.planner).raw(",\"preset\":").value(preset.name);
  w.raw(",\"tick_s\":").number(trace.tick_s);
  w.raw(",\"field\":{\"size_m\":").number(scenario.field.size_m);
  w.raw(",\"cell_m\":").number(scenario.field.cell_m).raw("}");
  if (scenario.north_west) {
    // Where the field lies on the earth (a course's corner), for the test bed's geometry.
    w.raw(",\"north_west\":[").number(scenario.north_west->lat_deg);
    w.raw(",").number(scenario.north_west->lon_deg).raw("]");
  }
  w.raw(",\"params\":").value(params);

  w.raw(",\"uavs\":").list(scenario.uavs.size(), [&](std::size_t i) {
    const UavMission& m = scenario.uavs[i];
    const auto& s = trace.samples[i];
    const auto column = [&](auto value) {
      w.list(s.size(), [&](std::size_t k) { w.number(mm(value(s[k]))); });
    };
    w.raw("{\"id\":").value(m.id);
    w.raw(",\"start\":[").number(m.start.x).raw(",").number(m.start.y).raw("]");
    w.raw(",\"waypoints\":").list(m.waypoints.size(), [&](std::size_t k) {
      w.raw("[").number(m.waypoints[k].x).raw(",").number(m.waypoints[k].y).raw("]");
    });
    w.raw(",\"speed_mps\":").number(m.spec.speed_mps);
    w.raw(",\"max_turn_rate_dps\":").number(degrees_as_given(m.spec.max_turn_rate_rad_s));
    w.raw(",\"samples\":{\"t\":");
    column([](const TraceSample& x) { return x.time_s; });
    w.raw(",\"x\":");
    column([](const TraceSample& x) { return x.position_m.x; });
    w.raw(",\"y\":");
    column([](const TraceSample& x) { return x.position_m.y; });
    w.raw(",\"heading_deg\":");
    column([](const TraceSample& x) { return rad_to_deg(x.heading_rad); });
    w.raw(",\"phase\":").list(s.size(), [&](std::size_t k) {
      w.raw("\"").raw(to_string(s[k].phase)).raw("\"");
    });
    w.raw("}}");
  });

  w.raw(",\"plans\":").list(trace.plans.size(), [&](std::size_t i) {
    const TracePlan& p = trace.plans[i];
    w.raw("{\"t\":").number(mm(p.time_s));
    w.raw(",\"uav\":").value(scenario.uavs[p.uav].id);
    w.raw(",\"status\":\"").raw(to_string(p.status)).raw("\"");
    w.raw(",\"path\":").list(p.path_m.size(), [&](std::size_t k) { w.point(p.path_m[k]); });
    if (!p.dangerous_cells_by_step.empty()) {
      const CellsByStep& danger = p.dangerous_cells_by_step;
      w.raw(",\"danger\":").list(danger.steps(), [&](std::size_t k) {
        const auto cells = danger.step(k);
        w.list(cells.size(), [&](std::size_t c) {
          w.raw("[").integer(cells[c].ix).raw(",").integer(cells[c].iy).raw("]");
        });
      });
    }
    w.raw("}");
  });
  w.raw(",\"planner_calls\":").list(trace.calls.size(), [&](std::size_t i) {
    const TraceCall& c = trace.calls[i];
    w.raw("[").number(mm(c.time_s)).raw(",").value(scenario.uavs[c.uav].id);
    w.raw(",\"").raw(to_string(c.status)).raw("\"]");
  });
  w.raw(",\"conflicts\":").list(trace.conflicts.size(), [&](std::size_t i) {
    w.raw("[").number(mm(trace.conflicts[i].time_s)).raw(",").integer(trace.conflicts[i].pairs);
    w.raw("]");
  });
  w.raw(",\"closest_approach\":");
  if (const auto ca = closest_sampled_approach(trace)) {
    // Unrounded: the distance and midpoint of two written positions, and the tick's time.
    w.raw("{\"uav_a\":").value(scenario.uavs[ca->uav_a].id);
    w.raw(",\"uav_b\":").value(scenario.uavs[ca->uav_b].id);
    w.raw(",\"time_s\":").number(ca->time_s).raw(",\"distance_m\":").number(ca->distance_m);
    w.raw(",\"position_m\":[").number(ca->midpoint_m.x);
    w.raw(",").number(ca->midpoint_m.y).raw("]}");
  } else {
    w.raw("null");
  }
  w.raw(",\"metrics\":").value(metrics_to_json(metrics)).raw("}\n");
  return out;
}

bool is_trace(std::string_view text) {
  const json doc = json::parse(text, nullptr, /*allow_exceptions=*/false);
  return doc.is_object() && says_trace(doc);
}

FlownRun read_flown_run(std::string_view trace_json, std::string_view source) {
  const std::string where(source);
  const json trace = json::parse(trace_json, nullptr, /*allow_exceptions=*/false);
  if (trace.is_discarded()) throw InputError(where + ": not JSON");
  if (!trace.is_object() || !says_trace(trace)) {
    throw InputError(where + ": not a uavca trace (no \"format\": \"uavca-trace\")");
  }
  FlownRun run;
  try {
    if (trace.contains("field")) run.field_m = trace.at("field").at("size_m").get<double>();
    if (!(run.field_m > 0.0)) throw InputError(where + ": the field size must be positive");
    for (const auto& u : trace.at("uavs")) {
      FlownTrack track;
      track.id = u.at("id").get<std::string>();
      const auto& s = u.at("samples");
      const auto& t = s.at("t");
      const auto& x = s.at("x");
      const auto& y = s.at("y");
      if (t.size() != x.size() || t.size() != y.size()) {
        throw InputError(where + ": UAV " + track.id + ": sample columns differ in length");
      }
      for (std::size_t i = 0; i < t.size(); ++i) {
        track.t_s.push_back(t[i].get<double>());
        track.position_m.push_back({x[i].get<double>(), y[i].get<double>()});
      }
      run.uavs.push_back(std::move(track));
    }
    const auto& metrics = trace.at("metrics");
    if (metrics.contains("crash_events")) {
      for (const auto& c : metrics.at("crash_events")) {
        CrashEvent e;
        e.time_s = c.at("time_s").get<double>();
        e.uav_a = c.at("uav_a").get<std::string>();
        e.uav_b = c.at("uav_b").get<std::string>();
        // at(), not []: a const json's [] does not check the index.
        e.position_m = {c.at("position_m").at(0).get<double>(),
                        c.at("position_m").at(1).get<double>()};
        run.crashes.push_back(std::move(e));
      }
    }
  } catch (const json::exception& e) {
    throw InputError(where + ": malformed trace (" + e.what() + ")");
  }
  return run;
}

}  // namespace uavca
