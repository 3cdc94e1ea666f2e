#include "check/trace_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <tuple>
#include <utility>

#include "core/angle.hpp"
#include "core/error.hpp"
#include "core/vec2.hpp"

namespace uavca {
namespace {

using nlohmann::json;

// ---- Tolerances -------------------------------------------------------------------------------
// The trace rounds positions to the millimetre, headings to 0.001 degree and times to the
// millisecond (io/trace_json.cpp); the simulator's metrics come from the unrounded values. Each
// tolerance below is what that rounding can move a quantity by, and no more, so that a real
// difference of a few millimetres is still caught.

// One rounded point is within 0.5 mm of the true one on each axis: 0.71 mm away at most.
constexpr double kPointSlack_m = 0.00075;
// The vector between two rounded points (two UAVs, or one UAV at two samples), and so any
// distance between them, or between points interpolated along two chords: 2 x 0.71 mm.
constexpr double kPairSlack_m = 0.0015;
// A sample time is within 0.5 ms of its tick.
constexpr double kTimeSlack_s = 0.0006;
// Two headings rounded to 0.001 degree differ from the true turn by at most 0.001 degree.
constexpr double kTurnSlack_deg = 0.0015;
// Distance flown: summed chords of rounded points, sum |d_k + e_k+1 - e_k|. To first order the
// errors telescope along a straight line (only the two ends count, kPairSlack_m); what does not
// cancel is each point's error (0.71 mm) times the change of direction between the chords
// before and after it (radians), plus a second-order term (1.5 mm)^2 / (2 |d_k|) a chord. The
// tolerance is that bound summed over the UAV's own chords: about 3e-5 m a 0.1 s tick turning
// at 22 deg/s, ten times more a 1 s tick of the auburn preset turning at its full rate.
// A metric the trace stores as a double computed from exact values, compared with the same
// formula over exact values of the trace (the straight legs from the recorded waypoints).
constexpr double kExactRelative = 1e-9;
// Disagreements of one kind reported in full before the rest are only counted.
constexpr std::size_t kMaxPerKind = 20;

enum class Phase { kCruise, kAvoiding, kCrashed, kDone };
enum class Rule { kDistance, kCell, kSampled };

struct UavTrack {
  std::string id;
  Vec2 start;
  std::vector<Vec2> waypoints;
  double speed_mps = 0.0;
  double max_turn_rate_dps = 0.0;
  bool cooperative = true;
  std::vector<double> t_s;
  std::vector<Vec2> p_m;
  std::vector<double> heading_deg;
  std::vector<Phase> phase;
  // As the trace's metrics record them: each waypoint counted as reached (time, miss distance),
  // and every time its planner was asked (tick, status).
  std::vector<std::pair<double, double>> passes;
  std::vector<std::pair<long, std::string>> calls;

  [[nodiscard]] std::size_t last() const { return t_s.size() - 1; }
  [[nodiscard]] Phase end() const { return phase.back(); }
};

struct Settings {
  double tick_s = 0.1;
  double step_s = 1.0;
  double field_m = 500.0;
  double cell_m = 5.0;
  Rule rule = Rule::kDistance;
  bool step_kinematics = false;
  bool radius_only_reach = false;
  // AU_UAV_ROS's geometry: its planes' own update (kinematics=testbed) and its haversine
  // (separation=haversine), from the field's north-west corner on the earth; every waypoint
  // within the radius counted in one tick (reach_all).
  bool testbed_kinematics = false;
  bool haversine = false;
  bool reach_all = false;
  double north_west_lat_deg = 32.606573;  // the test bed's own, when the trace names none
  double north_west_lon_deg = -85.490356;
  double crash_distance_m = 4.11;
  double conflict_distance_m = 30.0;
  double lookahead_s = 35.0;
  double alert_range_m = 175.0;
  double hold_s = 35.0;
  double acceptance_radius_m = 10.0;
  // A trace from before the bound was a parameter had none.
  double pass_bound_turn_radii = std::numeric_limits<double>::infinity();
  double max_time_s = 600.0;
};

std::string text(double v) {
  if (!std::isfinite(v)) return v > 0 ? "inf" : (v < 0 ? "-inf" : "nan");
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}
std::string text(const std::optional<double>& v) { return v ? text(*v) : "null"; }

bool terminal(Phase p) { return p == Phase::kCrashed || p == Phase::kDone; }

Phase phase_of(const std::string& s, const std::string& where) {
  if (s == "cruise") return Phase::kCruise;
  if (s == "avoiding") return Phase::kAvoiding;
  if (s == "crashed") return Phase::kCrashed;
  if (s == "done") return Phase::kDone;
  throw InputError(where + ": unknown phase '" + s + "'");
}

// The preset's parameters are recorded as text ("35", "distance", "false").
double param_number(const json& params, const char* key, double fallback,
                    const std::string& where) {
  const auto it = params.find(key);
  if (it == params.end()) return fallback;
  const std::string s = it->is_string() ? it->get<std::string>() : it->dump();
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != s.size() || !std::isfinite(v)) {
    throw InputError(where + ": params." + key + " is not a number ('" + s + "')");
  }
  return v;
}
std::string param_text(const json& params, const char* key, const char* fallback) {
  const auto it = params.find(key);
  if (it == params.end()) return fallback;
  return it->is_string() ? it->get<std::string>() : it->dump();
}

std::optional<double> optional_number(const json& j, const char* key) {
  const auto it = j.find(key);
  if (it == j.end() || it->is_null()) return std::nullopt;
  return it->get<double>();
}

// Least distance between two points moving at constant velocity along the chords a0-a1 and
// b0-b1 over the same interval (written here, not taken from the simulator).
// AU_UAV_ROS's distance between two local points (x east, y north of the field's south-west
// corner, `field_m` a side): each to latitude and longitude as its course generator placed it
// (111,200 m a degree of latitude; longitude along the parallel on the 6,371,000 m sphere), then
// the haversine on that sphere, as its evaluator's distanceBetween.
double testbed_distance(Vec2 a, Vec2 b, const Settings& s) {
  constexpr double kR = 6371000.0;
  const auto geodetic = [&](Vec2 p, double& lat_rad, double& lon_rad) {
    const double lat_deg = s.north_west_lat_deg + (p.y - s.field_m) / 111200.0;
    lat_rad = deg_to_rad(lat_deg);
    lon_rad = deg_to_rad(s.north_west_lon_deg) +
              2.0 * std::asin(std::sin(p.x / (2.0 * kR)) / std::cos(lat_rad));
  };
  double lat1 = 0.0, lon1 = 0.0, lat2 = 0.0, lon2 = 0.0;
  geodetic(a, lat1, lon1);
  geodetic(b, lat2, lon2);
  const double h = std::pow(std::sin((lat2 - lat1) / 2.0), 2) +
                   std::cos(lat1) * std::cos(lat2) * std::pow(std::sin((lon2 - lon1) / 2.0), 2);
  return 2.0 * kR * std::asin(std::sqrt(h));
}

double chord_min_distance(Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1) {
  const Vec2 r0 = b0 - a0;
  const Vec2 closing = (b1 - a1) - r0;  // change of the relative position over the interval
  const double cc = norm2(closing);
  double s = 0.0;
  if (cc > 0.0) s = std::clamp(-dot(r0, closing) / cc, 0.0, 1.0);
  return norm(r0 + closing * s);
}

double wrap_deg(double d) {
  d = std::fmod(d, 360.0);
  if (d <= -180.0) d += 360.0;
  if (d > 180.0) d -= 360.0;
  return d;
}

// Cells a rounded coordinate may lie in: the true value is within kPointSlack_m.
struct CellSpan {
  int x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  [[nodiscard]] bool exact() const { return x0 == x1 && y0 == y1; }
  [[nodiscard]] bool overlaps(const CellSpan& o) const {
    return x0 <= o.x1 && o.x0 <= x1 && y0 <= o.y1 && o.y0 <= y1;
  }
  [[nodiscard]] bool same(const CellSpan& o) const { return exact() && o.exact() && overlaps(o); }
};

class Checker {
 public:
  Checker(const json& trace, std::string_view source) : where_(source) { read(trace); }

  TraceCheck run() {
    out_.uavs = uavs_.size();
    if (!samples_well_formed()) return std::move(out_);
    fly_ticks();
    closest_approach();
    decision_steps();
    compare_crashes();
    waypoints();
    planner_calls();
    compare_uavs_and_totals();
    for (const auto& [kind, n] : dropped_) {
      if (n > 0) add(kind + " (more)", "", std::to_string(n) + " more not listed", "");
    }
    return std::move(out_);
  }

 private:
  struct Event {
    double time_s = 0.0;
    std::size_t a = 0, b = 0;  // a < b
    double distance_m = 0.0;
    bool sure = false;  // clear of the rounding band
  };

  void add(const std::string& metric, std::string recorded, std::string recomputed,
           std::string tolerance, const std::string& kind = "") {
    const std::string k = kind.empty() ? metric : kind;
    if (++per_kind_[k] > kMaxPerKind) {
      ++dropped_[k];
      return;
    }
    out_.disagreements.push_back(
        {metric, std::move(recorded), std::move(recomputed), std::move(tolerance)});
  }

  // ---- Reading --------------------------------------------------------------------------------
  void read(const json& trace) {
    if (!trace.is_object() || !trace.contains("format") || trace.at("format") != "uavca-trace") {
      throw InputError(where_ + ": not a uavca trace (no \"format\": \"uavca-trace\")");
    }
    try {
      const json& params = trace.contains("params") ? trace.at("params") : json::object();
      s_.tick_s = trace.at("tick_s").get<double>();
      if (!(s_.tick_s > 0.0)) throw InputError(where_ + ": tick_s must be positive");
      s_.field_m = trace.at("field").at("size_m").get<double>();
      s_.cell_m = trace.at("field").at("cell_m").get<double>();
      if (!(s_.field_m > 0.0) || !(s_.cell_m > 0.0)) {
        throw InputError(where_ + ": the field's size and cell must be positive");
      }
      s_.step_s = param_number(params, "step_s", s_.step_s, where_);
      s_.crash_distance_m = param_number(params, "crash_distance_m", s_.crash_distance_m, where_);
      s_.conflict_distance_m =
          param_number(params, "conflict_distance_m", s_.conflict_distance_m, where_);
      s_.lookahead_s = param_number(params, "lookahead_s", s_.lookahead_s, where_);
      s_.alert_range_m = param_number(params, "alert_range_m", s_.alert_range_m, where_);
      s_.hold_s = param_number(params, "hold_s", s_.hold_s, where_);
      s_.acceptance_radius_m =
          param_number(params, "acceptance_radius_m", s_.acceptance_radius_m, where_);
      s_.max_time_s = param_number(params, "max_time_s", s_.max_time_s, where_);
      s_.pass_bound_turn_radii =
          param_number(params, "pass_bound_turn_radii", s_.pass_bound_turn_radii, where_);
      if (!(s_.step_s > 0.0)) throw InputError(where_ + ": params.step_s must be positive");
      s_.step_kinematics = param_text(params, "kinematics", "arc") == "step";
      s_.testbed_kinematics = param_text(params, "kinematics", "arc") == "testbed";
      s_.haversine = param_text(params, "separation", "planar") == "haversine";
      s_.reach_all = param_text(params, "reach_all", "false") == "true";
      s_.radius_only_reach = param_text(params, "radius_only_reach", "false") == "true";
      if (trace.contains("north_west")) {
        s_.north_west_lat_deg = trace.at("north_west").at(0).get<double>();
        s_.north_west_lon_deg = trace.at("north_west").at(1).get<double>();
      }
      metrics_ = trace.at("metrics");
      const std::string rule = metrics_.at("crash_rule").get<std::string>();
      if (rule == "distance") {
        s_.rule = Rule::kDistance;
      } else if (rule == "cell") {
        s_.rule = Rule::kCell;
      } else if (rule == "sampled") {
        s_.rule = Rule::kSampled;
      } else {
        throw InputError(where_ + ": unknown crash_rule '" + rule + "'");
      }
      if (param_text(params, "crash_rule", rule.c_str()) != rule) {
        add("crash_rule", rule, param_text(params, "crash_rule", ""), "the same (params)");
      }

      std::map<std::string, bool> cooperative;
      if (metrics_.contains("uavs")) {
        for (const auto& u : metrics_.at("uavs")) {
          cooperative[u.at("id").get<std::string>()] = u.value("cooperative", true);
        }
      }
      for (const auto& u : trace.at("uavs")) {
        UavTrack track;
        track.id = u.at("id").get<std::string>();
        const std::string who = where_ + ": UAV " + track.id;
        track.start = {u.at("start").at(0).get<double>(), u.at("start").at(1).get<double>()};
        for (const auto& w : u.at("waypoints")) {
          track.waypoints.push_back({w.at(0).get<double>(), w.at(1).get<double>()});
        }
        if (track.waypoints.empty()) throw InputError(who + ": no waypoints");
        track.speed_mps = u.at("speed_mps").get<double>();
        track.max_turn_rate_dps = u.at("max_turn_rate_dps").get<double>();
        const auto c = cooperative.find(track.id);
        track.cooperative = c == cooperative.end() || c->second;
        const json& s = u.at("samples");
        const json& t = s.at("t");
        const json& x = s.at("x");
        const json& y = s.at("y");
        const json& h = s.at("heading_deg");
        const json& ph = s.at("phase");
        if (t.empty()) throw InputError(who + ": no samples");
        if (x.size() != t.size() || y.size() != t.size() || h.size() != t.size() ||
            ph.size() != t.size()) {
          throw InputError(who + ": sample columns differ in length");
        }
        for (std::size_t i = 0; i < t.size(); ++i) {
          track.t_s.push_back(t[i].get<double>());
          track.p_m.push_back({x[i].get<double>(), y[i].get<double>()});
          track.heading_deg.push_back(h[i].get<double>());
          track.phase.push_back(phase_of(ph[i].get<std::string>(), who));
        }
        index_of_[track.id] = uavs_.size();
        uavs_.push_back(std::move(track));
      }
      if (index_of_.size() != uavs_.size()) throw InputError(where_ + ": duplicate UAV ids");
      if (metrics_.contains("uavs") && metrics_.at("uavs").size() == uavs_.size()) {
        for (std::size_t i = 0; i < uavs_.size(); ++i) {
          const json& r = metrics_.at("uavs").at(i);
          if (!r.contains("waypoint_passes")) continue;
          passes_recorded_ = true;
          for (const auto& w : r.at("waypoint_passes")) {
            uavs_[i].passes.emplace_back(w.at("time_s").get<double>(),
                                         w.at("miss_m").get<double>());
          }
        }
      }
      if (trace.contains("planner_calls")) {
        calls_recorded_ = true;
        for (const auto& c : trace.at("planner_calls")) {
          const std::string id = c.at(1).get<std::string>();
          if (!index_of_.contains(id))
            throw InputError(where_ + ": a planner call names an unknown UAV");
          uavs_[index_of_.at(id)].calls.emplace_back(tick_of(c.at(0).get<double>()),
                                                     c.at(2).get<std::string>());
        }
      }
      if (trace.contains("plans")) {
        for (const auto& p : trace.at("plans")) {
          const std::string id = p.at("uav").get<std::string>();
          if (!index_of_.contains(id)) throw InputError(where_ + ": a plan names an unknown UAV");
          plans_.push_back({tick_of(p.at("t").get<double>()), index_of_.at(id),
                            p.at("status").get<std::string>()});
        }
      }
      if (trace.contains("conflicts")) {
        for (const auto& c : trace.at("conflicts")) {
          recorded_conflicts_[tick_of(c.at(0).get<double>())] += c.at(1).get<std::int64_t>();
        }
      }
      if (trace.contains("closest_approach")) read_closest_approach(trace.at("closest_approach"));
      for (const auto& c : metrics_.at("crash_events")) {
        const std::string a = c.at("uav_a").get<std::string>();
        const std::string b = c.at("uav_b").get<std::string>();
        if (!index_of_.contains(a) || !index_of_.contains(b)) {
          throw InputError(where_ + ": a crash event names an unknown UAV");
        }
        std::size_t ia = index_of_.at(a), ib = index_of_.at(b);
        if (ia > ib) std::swap(ia, ib);
        recorded_crashes_.push_back(
            {c.at("time_s").get<double>(), ia, ib, c.value("distance_m", 0.0), true});
      }
    } catch (const json::exception& e) {
      throw InputError(where_ + ": malformed trace (" + e.what() + ")");
    }
    out_.uavs = uavs_.size();
  }

  // The trace's closest approach (version 2; null when no two UAVs share a tick).
  void read_closest_approach(const json& ca) {
    ca_recorded_ = true;
    if (ca.is_null()) return;
    const std::string a = ca.at("uav_a").get<std::string>();
    const std::string b = ca.at("uav_b").get<std::string>();
    if (!index_of_.contains(a) || !index_of_.contains(b)) {
      throw InputError(where_ + ": the closest approach names an unknown UAV");
    }
    ca_ = RecordedApproach{
        index_of_.at(a),
        index_of_.at(b),
        ca.at("time_s").get<double>(),
        ca.at("distance_m").get<double>(),
        {ca.at("position_m").at(0).get<double>(), ca.at("position_m").at(1).get<double>()}};
  }

  [[nodiscard]] long tick_of(double t_s) const { return std::lround(t_s / s_.tick_s); }
  [[nodiscard]] double time_of(long k) const { return double(k) * s_.tick_s; }

  // One sample at time 0, then one every tick (docs/trace-format.md): sample i is tick i.
  bool samples_well_formed() {
    bool ok = true;
    for (const UavTrack& u : uavs_) {
      out_.samples += u.t_s.size();
      for (std::size_t i = 0; i < u.t_s.size(); ++i) {
        if (std::abs(u.t_s[i] - time_of(long(i))) > kTimeSlack_s) {
          add("uavs[" + u.id + "].samples.t[" + std::to_string(i) + "]", text(u.t_s[i]),
              text(time_of(long(i))) + " (one sample a tick from 0)", "0.5 ms (times in ms)");
          ok = false;
          break;
        }
        if (i + 1 < u.t_s.size() && terminal(u.phase[i])) {
          add("uavs[" + u.id + "].samples.phase[" + std::to_string(i) + "]",
              u.phase[i] == Phase::kDone ? "done" : "crashed", "a sample after it",
              "none (the last sample marks how it left)");
          ok = false;
          break;
        }
      }
    }
    return ok;
  }

  // Whether UAV u flew the tick from k to k + 1. A UAV crashed by the cell rule at a decision
  // step did not: its crashed sample repeats the position it crashed at.
  [[nodiscard]] bool flies(const UavTrack& u, std::size_t k) const {
    if (k + 1 > u.last()) return false;
    return !(s_.rule == Rule::kCell && k + 1 == u.last() && u.end() == Phase::kCrashed);
  }
  // Whether UAV u was in the air at the decision step of tick k, before crashes at it.
  [[nodiscard]] static bool airborne(const UavTrack& u, std::size_t k) {
    return k <= u.last() && !terminal(u.phase[k]);
  }
  // Under the cell rule, whether the samples say u crashed at the decision step of tick k.
  [[nodiscard]] bool cell_crashed_at(const UavTrack& u, std::size_t k) const {
    if (s_.rule != Rule::kCell) return false;
    if (u.end() == Phase::kCrashed) return k + 1 == u.last();
    // Every UAV removed at one decision step: the run stops there, with no crashed samples.
    return k == u.last() && !terminal(u.end()) && k < limit_ticks();
  }
  [[nodiscard]] std::size_t limit_ticks() const {
    return std::size_t(std::ceil(s_.max_time_s / s_.tick_s - 1e-9));
  }
  // The distance between two points as the run measured it (separation).
  [[nodiscard]] double sep(Vec2 a, Vec2 b) const {
    return s_.haversine ? testbed_distance(a, b, s_) : distance(a, b);
  }
  [[nodiscard]] bool on_edge(Vec2 p) const {
    return p.x <= kPointSlack_m || p.y <= kPointSlack_m || p.x >= s_.field_m - kPointSlack_m ||
           p.y >= s_.field_m - kPointSlack_m;
  }

  // ---- Ticks: kinematics, separation, crashes and (sampled rule) conflicts ---------------------
  void fly_ticks() {
    std::size_t end = 0;
    for (const UavTrack& u : uavs_) end = std::max(end, u.last());
    end_tick_ = end;
    distance_m_.assign(uavs_.size(), 0.0);
    distance_slack_m_.assign(uavs_.size(), kPairSlack_m);
    std::vector<Vec2> last_chord(uavs_.size());
    std::vector<double> worst_turn(uavs_.size(), 0.0);
    std::vector<std::size_t> worst_turn_at(uavs_.size(), 0);
    std::vector<std::size_t> flying;
    for (std::size_t k = 0; k < end; ++k) {
      flying.clear();
      for (std::size_t i = 0; i < uavs_.size(); ++i) {
        if (flies(uavs_[i], k)) flying.push_back(i);
      }
      for (const std::size_t i : flying) {
        const double turn = kinematics(uavs_[i], k);
        if (std::abs(turn) > worst_turn[i]) {
          worst_turn[i] = std::abs(turn);
          worst_turn_at[i] = k;
        }
        const Vec2 chord = uavs_[i].p_m[k + 1] - uavs_[i].p_m[k];
        const double length = sep(uavs_[i].p_m[k], uavs_[i].p_m[k + 1]);
        distance_m_[i] += length;
        if (length > 0.0) {
          distance_slack_m_[i] += kPairSlack_m * kPairSlack_m / (2.0 * length);
          if (norm2(last_chord[i]) > 0.0) {
            const double turn =
                std::atan2(std::abs(cross(last_chord[i], chord)), dot(last_chord[i], chord));
            distance_slack_m_[i] += kPointSlack_m * turn;
          }
          last_chord[i] = chord;
        }
      }
      out_.ticks += flying.size();
      std::int64_t sure = 0, possible = 0;
      for (std::size_t x = 0; x < flying.size(); ++x) {
        for (std::size_t y = x + 1; y < flying.size(); ++y) {
          const UavTrack& a = uavs_[flying[x]];
          const UavTrack& b = uavs_[flying[y]];
          const double d_end = sep(a.p_m[k + 1], b.p_m[k + 1]);
          const double d_chord = chord_min_distance(a.p_m[k], a.p_m[k + 1], b.p_m[k], b.p_m[k + 1]);
          min_continuous_m_ = std::min(min_continuous_m_, d_chord);
          // The sampled rule (AU_UAV_ROS's evaluator) measures at the end of each tick.
          const double d = s_.rule == Rule::kSampled ? d_end : d_chord;
          min_separation_m_ = std::min(min_separation_m_, d);
          if (s_.rule != Rule::kCell && d < s_.crash_distance_m + kPairSlack_m) {
            events_.push_back({time_of(long(k + 1)), flying[x], flying[y], d,
                               d < s_.crash_distance_m - kPairSlack_m});
          }
          if (s_.rule == Rule::kSampled) {
            sure += d_end < s_.conflict_distance_m - kPairSlack_m;
            possible += d_end < s_.conflict_distance_m + kPairSlack_m;
          }
        }
      }
      if (s_.rule == Rule::kSampled) compare_step_conflicts(long(k + 1), sure, possible);
    }
    for (std::size_t i = 0; i < uavs_.size(); ++i) {
      const UavTrack& u = uavs_[i];
      // The test bed snaps onto a bearing whose gap, truncated to whole degrees, is under the
      // limit: up to a degree more (testbed_int_abs).
      const double limit = u.max_turn_rate_dps * s_.tick_s + (s_.testbed_kinematics ? 1.0 : 0.0);
      if (worst_turn[i] > limit + kTurnSlack_deg) {
        add("uavs[" + u.id + "].turn_deg_per_tick (t=" + text(time_of(long(worst_turn_at[i]))) +
                " s)",
            text(limit) + " at most (max_turn_rate_dps x tick_s)", text(worst_turn[i]),
            text(kTurnSlack_deg) + " deg (headings rounded to 0.001 deg)", "turn");
      }
    }
  }

  // The turn of UAV u over tick k (degrees, signed), after checking that the tick's chord has
  // the length and direction that its speed and headings give.
  double kinematics(const UavTrack& u, std::size_t k) {
    const double turn_deg = wrap_deg(u.heading_deg[k + 1] - u.heading_deg[k]);
    const Vec2 chord = u.p_m[k + 1] - u.p_m[k];
    const double flown = norm(chord);
    double expected = u.speed_mps * s_.tick_s;
    double bearing_deg = u.heading_deg[k + 1];  // step kinematics: turn, then straight
    if (!s_.step_kinematics && !s_.testbed_kinematics) {
      // A constant-rate arc: a chord of v dt sin(x)/x along the mean heading, x = half the turn.
      const double half = 0.5 * deg_to_rad(turn_deg);
      if (half != 0.0) expected *= std::sin(half) / half;
      bearing_deg = u.heading_deg[k] + 0.5 * turn_deg;
    }
    const std::string at = " (t=" + text(u.t_s[k + 1]) + " s)";
    if (s_.testbed_kinematics) {
      // AU_UAV_ROS's plane: a step whose haversine length is its speed times the tick, not kept
      // in the field, and not quite along its heading (its latitude step is 111,200 m a degree,
      // and the rest of the step goes east or west).
      const double along = sep(u.p_m[k], u.p_m[k + 1]);
      if (std::abs(along - expected) > kPairSlack_m) {
        add("uavs[" + u.id + "].distance_per_tick_m" + at,
            text(expected) + " (speed_mps x tick_s, haversine)", text(along),
            text(kPairSlack_m) + " m (positions rounded to 1 mm)", "speed");
      }
      return turn_deg;
    }
    if (on_edge(u.p_m[k + 1])) {
      // Held at the field's edge (boundary_clamps): shortened, never lengthened.
      if (flown > expected + kPairSlack_m) {
        add("uavs[" + u.id + "].distance_per_tick_m" + at, text(expected) + " at most", text(flown),
            text(kPairSlack_m) + " m (positions rounded to 1 mm)", "speed");
      }
      return turn_deg;
    }
    if (std::abs(flown - expected) > kPairSlack_m) {
      add("uavs[" + u.id + "].distance_per_tick_m" + at,
          text(expected) + " (speed_mps x tick_s along the arc)", text(flown),
          text(kPairSlack_m) + " m (positions rounded to 1 mm)", "speed");
    } else {
      const Vec2 along = heading_unit(deg_to_rad(bearing_deg));
      const double sideways = std::abs(cross(along, chord));
      if (sideways > kPairSlack_m || dot(along, chord) < 0.0) {
        add("uavs[" + u.id + "].sideways_per_tick_m" + at, "0 (flown along its heading)",
            text(sideways), text(kPairSlack_m) + " m (positions rounded to 1 mm)", "heading");
      }
    }
    return turn_deg;
  }

  void compare_step_conflicts(long tick, std::int64_t sure, std::int64_t possible) {
    const auto it = recorded_conflicts_.find(tick);
    const std::int64_t recorded = it == recorded_conflicts_.end() ? 0 : it->second;
    conflicts_sure_ += sure;
    conflicts_possible_ += possible;
    if (recorded < sure || recorded > possible) {
      add("conflicts at t=" + text(time_of(tick)) + " s", std::to_string(recorded),
          sure == possible ? std::to_string(sure)
                           : std::to_string(sure) + ".." + std::to_string(possible),
          "pairs within " + text(kPairSlack_m) + " m of the conflict distance may go either way",
          "conflicts at a step");
    }
  }

  // ---- The closest approach at the samples ------------------------------------------------------
  // Every pair of UAVs at every sample both have (sample i is tick i), as the planar distance
  // between the recorded positions: the least of them is what the trace's closest_approach must
  // say, and its pair must be that close at its tick, with the midpoint between them. Both sides
  // measure the same recorded millimetres, so they agree to the last bits.
  void closest_approach() {
    if (!ca_recorded_) return;  // a version 1 trace has none
    std::optional<std::tuple<double, std::size_t, std::size_t, std::size_t>> least;
    for (std::size_t a = 0; a < uavs_.size(); ++a) {
      for (std::size_t b = a + 1; b < uavs_.size(); ++b) {
        const std::size_t shared = std::min(uavs_[a].t_s.size(), uavs_[b].t_s.size());
        for (std::size_t k = 0; k < shared; ++k) {
          const auto here = std::tuple{distance(uavs_[a].p_m[k], uavs_[b].p_m[k]), a, b, k};
          if (!least || here < *least) least = here;
        }
      }
    }
    const auto describe = [&](std::size_t a, std::size_t b, double d, double t) {
      return text(d) + " m, " + uavs_[a].id + "-" + uavs_[b].id + " at t=" + text(t) + " s";
    };
    if (!ca_ || !least) {
      if (ca_ || least) {
        add("closest_approach",
            ca_ ? describe(ca_->a, ca_->b, ca_->distance_m, ca_->time_s) : "null",
            least ? describe(std::get<1>(*least), std::get<2>(*least), std::get<0>(*least),
                             time_of(long(std::get<3>(*least))))
                  : "null (no two UAVs share a tick)",
            "exact");
      }
      return;
    }
    const auto [d, a, b, k] = *least;
    const double tol = kExactRelative * std::max(1.0, d);
    if (std::abs(ca_->distance_m - d) > tol) {
      add("closest_approach.distance_m", describe(ca_->a, ca_->b, ca_->distance_m, ca_->time_s),
          describe(a, b, d, time_of(long(k))), "1e-9 relative");
    }
    // The recorded pair at the recorded tick: both there, that far apart, the midpoint between.
    const long at = tick_of(ca_->time_s);
    const UavTrack& ua = uavs_[ca_->a];
    const UavTrack& ub = uavs_[ca_->b];
    if (ca_->a == ca_->b || at < 0 || std::abs(ca_->time_s - time_of(at)) > kTimeSlack_s ||
        std::size_t(at) >= std::min(ua.t_s.size(), ub.t_s.size())) {
      add("closest_approach (pair and tick)",
          describe(ca_->a, ca_->b, ca_->distance_m, ca_->time_s),
          "no sample of both UAVs at that tick", "two UAVs sampled at one tick");
      return;
    }
    const Vec2 pa = ua.p_m[std::size_t(at)], pb = ub.p_m[std::size_t(at)];
    const double apart = distance(pa, pb);
    if (std::abs(apart - ca_->distance_m) > tol) {
      add("closest_approach (pair and tick)",
          describe(ca_->a, ca_->b, ca_->distance_m, ca_->time_s),
          text(apart) + " m between them there", "1e-9 relative");
    }
    const Vec2 mid = (pa + pb) * 0.5;
    if (distance(mid, ca_->position_m) > tol) {
      add("closest_approach.position_m",
          "(" + text(ca_->position_m.x) + ", " + text(ca_->position_m.y) + ")",
          "(" + text(mid.x) + ", " + text(mid.y) + "), halfway between them", "1e-9 relative");
    }
  }

  // ---- Decision steps: cell crashes, conflicts, predictions and avoidance ----------------------
  void decision_steps() {
    const std::size_t per_step = std::size_t(std::max(1L, std::lround(s_.step_s / s_.tick_s)));
    std::vector<double> avoid_since(uavs_.size(), 0.0);
    std::vector<std::size_t> up;
    for (std::size_t k = 0; k <= end_tick_ && k < limit_ticks(); k += per_step) {
      up.clear();
      for (std::size_t i = 0; i < uavs_.size(); ++i) {
        if (airborne(uavs_[i], k)) up.push_back(i);
      }
      if (up.empty()) break;
      ++out_.decision_steps;
      if (s_.rule == Rule::kCell) cell_crashes(k, per_step, up);
      std::erase_if(up, [&](std::size_t i) { return cell_crashed_at(uavs_[i], k); });

      if (s_.rule != Rule::kSampled) {
        std::int64_t sure = 0, possible = 0;
        for (std::size_t x = 0; x < up.size(); ++x) {
          for (std::size_t y = x + 1; y < up.size(); ++y) {
            const double d = distance(uavs_[up[x]].p_m[k], uavs_[up[y]].p_m[k]);
            sure += d < s_.conflict_distance_m - kPairSlack_m;
            possible += d < s_.conflict_distance_m + kPairSlack_m;
          }
        }
        compare_step_conflicts(long(k), sure, possible);
      }
      avoidance(k, per_step, up, avoid_since);
    }
  }

  [[nodiscard]] CellSpan cell_span(Vec2 p) const {
    const int n = std::max(1, int(std::ceil(s_.field_m / s_.cell_m - 1e-9)));
    const auto cell = [&](double v) {
      return std::clamp(int(std::floor(v / s_.cell_m)), 0, n - 1);
    };
    return {cell(p.x - kPointSlack_m), cell(p.x + kPointSlack_m), cell(p.y - kPointSlack_m),
            cell(p.y + kPointSlack_m)};
  }

  // The thesis's grid rule (SPEC 5): the same cell at the decision step, or the two swapped
  // cells since the previous one.
  void cell_crashes(std::size_t k, std::size_t per_step, const std::vector<std::size_t>& up) {
    const std::size_t before = k >= per_step ? k - per_step : 0;
    for (std::size_t x = 0; x < up.size(); ++x) {
      for (std::size_t y = x + 1; y < up.size(); ++y) {
        const UavTrack& a = uavs_[up[x]];
        const UavTrack& b = uavs_[up[y]];
        const CellSpan ca = cell_span(a.p_m[k]), cb = cell_span(b.p_m[k]);
        const CellSpan pa = cell_span(a.p_m[before]), pb = cell_span(b.p_m[before]);
        const bool same_sure = ca.same(cb);
        const bool same_possible = ca.overlaps(cb);
        const bool swap_sure = ca.same(pb) && cb.same(pa) && !ca.overlaps(cb);
        const bool swap_possible = ca.overlaps(pb) && cb.overlaps(pa) && !ca.same(cb);
        if (same_possible || swap_possible) {
          events_.push_back({time_of(long(k)), up[x], up[y], distance(a.p_m[k], b.p_m[k]),
                             same_sure || swap_sure});
        }
      }
    }
  }

  // SPEC 3: each UAV predicts every other with constant velocity (from its last movement, at
  // time 0 from its heading) and a conflict is predicted when the pair is within the conflict
  // distance, or 0 <= tau <= lookahead and the miss distance is below it; an intruder inside
  // the alert range with such a conflict starts avoidance, which then holds for at least hold_s
  // and while anyone is inside the alert range. The predictions are made here from the samples.
  void avoidance(std::size_t k, std::size_t per_step, const std::vector<std::size_t>& up,
                 std::vector<double>& avoid_since) {
    // Rounding: a position is off by 0.71 mm, a velocity (a difference of two over a decision
    // step) by 1.42 mm / step_s, or at time 0 (speed times the heading, rounded to 0.001 deg)
    // by speed x 1e-5 rad; a pair's relative position and velocity by twice those.
    double fastest_mps = 0.0;
    for (const std::size_t i : up) fastest_mps = std::max(fastest_mps, uavs_[i].speed_mps);
    const double er = kPairSlack_m;
    const double ec =
        k == 0 ? 2.0 * fastest_mps * deg_to_rad(0.001) + 1e-9 : 2.0 * kPairSlack_m / s_.step_s;
    std::vector<Vec2> velocity(up.size());
    for (std::size_t x = 0; x < up.size(); ++x) {
      const UavTrack& u = uavs_[up[x]];
      velocity[x] = k == 0 ? heading_unit(deg_to_rad(u.heading_deg[0])) * u.speed_mps
                           : (u.p_m[k] - u.p_m[k - per_step]) / s_.step_s;
    }
    std::vector<char> threat_sure(up.size(), 0), threat_possible(up.size(), 0);
    std::vector<char> alert_sure(up.size(), 0);
    for (std::size_t x = 0; x < up.size(); ++x) {
      for (std::size_t y = x + 1; y < up.size(); ++y) {
        const Vec2 r = uavs_[up[y]].p_m[k] - uavs_[up[x]].p_m[k];
        const Vec2 c = velocity[y] - velocity[x];
        const double range = norm(r);
        const double cc = norm2(c);
        const double tau = cc > 0.0 ? -dot(r, c) / cc : 0.0;
        const double miss = norm(r + c * tau);
        // min over the look-ahead of the predicted distance, for the "possible" bound.
        const double t_in = std::clamp(tau, 0.0, s_.lookahead_s);
        const double miss_window = norm(r + c * t_in);
        // tau lies in [0, L] iff d|r + c t|^2/dt is <= 0 at 0 and >= 0 at L.
        const double g0 = dot(r, c);
        const double g_l = dot(r + c * s_.lookahead_s, c);
        const double cn = std::sqrt(cc);
        const double e0 = er * cn + ec * range + er * ec;
        const double e_l =
            (er + ec * s_.lookahead_s) * (cn + ec) + ec * norm(r + c * s_.lookahead_s);
        const bool in_sure = cc > 0.0 && g0 <= -e0 && g_l >= e_l;
        const bool in_possible = g0 <= e0 && g_l >= -e_l;
        const double e_miss = er + ec * s_.lookahead_s;
        const bool conflict_sure = range < s_.conflict_distance_m - er ||
                                   (in_sure && miss < s_.conflict_distance_m - e_miss);
        const bool conflict_possible =
            range < s_.conflict_distance_m + er ||
            (in_possible && miss_window < s_.conflict_distance_m + e_miss);
        const bool in_alert_sure = range <= s_.alert_range_m - er;
        const bool in_alert_possible = range <= s_.alert_range_m + er;
        if (conflict_sure && in_alert_sure) {
          threat_sure[x] = threat_sure[y] = 1;
          ++out_.predicted_pairs;
        }
        if (conflict_possible && in_alert_possible) threat_possible[x] = threat_possible[y] = 1;
        if (in_alert_sure) alert_sure[x] = alert_sure[y] = 1;
      }
    }
    for (std::size_t x = 0; x < up.size(); ++x) {
      const UavTrack& u = uavs_[up[x]];
      if (k + 1 > u.last() || terminal(u.phase[k + 1])) continue;
      const bool was = u.phase[k] == Phase::kAvoiding;
      const bool is = u.phase[k + 1] == Phase::kAvoiding;
      const std::string metric = "uavs[" + u.id + "].phase at t=" + text(time_of(long(k))) + " s";
      const char* kind = "avoidance";
      if (!u.cooperative) {
        if (is) add(metric, "avoiding", "cruise (not cooperative: never avoids)", "none", kind);
        continue;
      }
      if (!was && !is && threat_sure[x]) {
        add(metric, "cruise", "avoiding (a conflict is predicted within the alert range)",
            "predictions within the rounding band may go either way", kind);
      } else if (!was && is && !threat_possible[x]) {
        add(metric, "avoiding", "cruise (no conflict predicted)",
            "predictions within the rounding band may go either way", kind);
      } else if (was && !is) {
        if (time_of(long(k)) + 1e-9 < avoid_since[up[x]] + s_.hold_s) {
          add(metric, "cruise", "avoiding (the hold has not elapsed)", "none", kind);
        } else if (alert_sure[x] || threat_sure[x]) {
          add(metric, "cruise", "avoiding (an intruder is inside the alert range)",
              "ranges within the rounding band may go either way", kind);
        }
      }
      if (!was && is) avoid_since[up[x]] = time_of(long(k));
    }
  }

  // ---- Crashes ----------------------------------------------------------------------------------
  void compare_crashes() {
    const auto pair_name = [&](const Event& e) { return uavs_[e.a].id + "-" + uavs_[e.b].id; };
    const auto same = [](const Event& x, const Event& y) {
      return x.a == y.a && x.b == y.b && std::abs(x.time_s - y.time_s) <= kTimeSlack_s;
    };
    const std::string band = "pairs within " + text(kPairSlack_m) +
                             " m of the crash distance (or of a cell edge) may "
                             "go either way";
    std::vector<Event> accepted;
    for (const Event& e : events_) {
      const bool recorded = std::any_of(recorded_crashes_.begin(), recorded_crashes_.end(),
                                        [&](const Event& r) { return same(r, e); });
      if (recorded || e.sure) accepted.push_back(e);
      if (e.sure && !recorded) {
        add("crash " + pair_name(e) + " at t=" + text(e.time_s) + " s", "none",
            "crash (" + text(e.distance_m) + " m)", band, "crash");
      }
    }
    for (const Event& r : recorded_crashes_) {
      const bool found =
          std::any_of(events_.begin(), events_.end(), [&](const Event& e) { return same(r, e); });
      if (!found) {
        add("crash " + pair_name(r) + " at t=" + text(r.time_s) + " s",
            "crash (" + text(r.distance_m) + " m)", "none", band, "crash");
      }
    }
    out_.crash_events = accepted.size();
    crash_time_.assign(uavs_.size(), std::nullopt);
    for (const Event& e : accepted) {
      for (const std::size_t i : {e.a, e.b}) {
        if (!crash_time_[i] || e.time_s < *crash_time_[i]) crash_time_[i] = e.time_s;
      }
    }
    const int crashes = metrics_.at("crashes").get<int>();
    if (crashes != int(accepted.size())) {
      add("crashes", std::to_string(crashes), std::to_string(accepted.size()), "exact");
    }
  }

  // ---- Waypoints --------------------------------------------------------------------------------
  // SPEC 1 as the trace's params set it: waypoint n counts at sample j within the acceptance
  // radius, or (unless radius_only_reach) once past the line through it across its leg within
  // pass_bound_turn_radii turn radii of it. "Sure" and "possible" bracket what the samples'
  // rounding allows.
  [[nodiscard]] bool reach_test(const UavTrack& u, std::size_t n, std::size_t j,
                                double slack) const {
    const Vec2 w = u.waypoints[n];
    const double d = sep(u.p_m[j], w);
    if (d <= s_.acceptance_radius_m + slack) return true;
    if (s_.radius_only_reach) return false;
    const double turn_radius_m = u.speed_mps / deg_to_rad(u.max_turn_rate_dps);
    if (d > s_.pass_bound_turn_radii * turn_radius_m + slack) return false;
    const Vec2 leg = w - (n == 0 ? u.start : u.waypoints[n - 1]);
    return norm2(leg) == 0.0 || dot(u.p_m[j] - w, leg) >= -slack * norm(leg);
  }
  [[nodiscard]] bool reach_sure(const UavTrack& u, std::size_t n, std::size_t j) const {
    return reach_test(u, n, j, -kPointSlack_m);
  }
  [[nodiscard]] bool reach_possible(const UavTrack& u, std::size_t n, std::size_t j) const {
    return reach_test(u, n, j, kPointSlack_m);
  }

  // Replays the waypoint rule over each UAV's samples: every recorded pass is one the rule
  // allows at that sample, at the miss distance recorded and at most one a tick (unless
  // reach_all: then each next waypoint in turn, at the same sample), and no sample at which the
  // rule surely counts the next waypoint goes by without it.
  void waypoints() {
    if (!passes_recorded_) return;
    for (std::size_t i = 0; i < uavs_.size(); ++i) {
      const UavTrack& u = uavs_[i];
      const std::string p = "uavs[" + u.id + "].waypoint_passes";
      std::size_t n = 0;  // the next waypoint
      std::size_t recorded = 0;
      for (std::size_t j = 1; j <= u.last(); ++j) {
        if (!flies(u, j - 1)) break;
        // Under the crash rules that judge a tick before its waypoints, a UAV that crashes on
        // it reaches none there.
        const bool crashed_here = u.phase[j] == Phase::kCrashed && s_.rule != Rule::kSampled;
        const bool listed =
            recorded < u.passes.size() && tick_of(u.passes[recorded].first) == long(j);
        if (n >= u.waypoints.size()) {
          if (listed)
            add(p, "a pass at t=" + text(u.passes[recorded].first) + " s",
                "none (every waypoint already reached)", "exact", "waypoint");
          break;
        }
        if (listed) {
          const double miss = sep(u.p_m[j], u.waypoints[n]);
          if (crashed_here || !reach_possible(u, n, j)) {
            add(p + "[" + std::to_string(n) + "] at t=" + text(u.t_s[j]) + " s", "reached",
                "not reached there (" + text(miss) + " m from it)",
                text(kPointSlack_m) + " m (positions rounded to 1 mm)", "waypoint");
          }
          if (std::abs(miss - u.passes[recorded].second) > kPointSlack_m) {
            add(p + "[" + std::to_string(n) + "].miss_m", text(u.passes[recorded].second),
                text(miss), text(kPointSlack_m) + " m (positions rounded to 1 mm)", "waypoint");
          }
          ++recorded;
          ++n;
          if (s_.reach_all) --j;  // the same sample again, for the waypoint after
        } else if (!crashed_here && reach_sure(u, n, j)) {
          add(p + "[" + std::to_string(n) + "] at t=" + text(u.t_s[j]) + " s", "not reached",
              "reached (" + text(sep(u.p_m[j], u.waypoints[n])) + " m from it)",
              text(kPointSlack_m) + " m (positions rounded to 1 mm)", "waypoint");
          break;  // the rest would all be out of step
        }
      }
      if (recorded != u.passes.size()) {
        add(p, std::to_string(u.passes.size()) + " passes",
            std::to_string(recorded) + " at the samples' ticks, in order", "exact", "waypoint");
      }
      const int reached = metrics_.at("uavs").at(i).at("waypoints_reached").get<int>();
      if (reached != int(u.passes.size())) {
        add("uavs[" + u.id + "].waypoints_reached", std::to_string(reached),
            std::to_string(u.passes.size()) + " (waypoint_passes)", "exact", "waypoint");
      }
    }
  }

  // Every planner call is at a decision step of a cooperative UAV whose hold is on, the calls
  // and their fallbacks number what the metrics say, and every plan is one of them.
  void planner_calls() {
    if (!calls_recorded_) return;
    const long per_step = std::max(1L, std::lround(s_.step_s / s_.tick_s));
    std::int64_t calls = 0, fallbacks = 0;
    std::map<std::tuple<long, std::size_t, std::string>, int> with_path;
    for (const TracePlanRef& pl : plans_) ++with_path[{pl.tick, pl.uav, pl.status}];
    for (std::size_t i = 0; i < uavs_.size(); ++i) {
      const UavTrack& u = uavs_[i];
      const std::string p = "uavs[" + u.id + "].";
      std::int64_t own_fallbacks = 0;
      for (const auto& [tick, status] : u.calls) {
        const bool fallback = status == "no_path" || status == "budget_exhausted";
        own_fallbacks += fallback;
        const std::string at = "planner call at t=" + text(time_of(tick)) + " s";
        if (tick % per_step != 0 || tick < 0 || std::size_t(tick) > u.last()) {
          add(p + at, "a call", "none (not a decision step of its flight)", "exact", "calls");
        } else if (!u.cooperative) {
          add(p + at, "a call", "none (not cooperative)", "exact", "calls");
        } else if (std::size_t(tick) + 1 <= u.last() && !terminal(u.phase[tick + 1]) &&
                   u.phase[tick + 1] != Phase::kAvoiding) {
          add(p + at, "a call", "none (not avoiding after that step)", "exact", "calls");
        }
        if (status == "planned" && with_path[{tick, i, status}]-- <= 0) {
          add(p + at, "planned", "no path in plans", "exact", "calls");
        }
      }
      const json& r = metrics_.at("uavs").at(i);
      if (r.at("planner_calls").get<std::int64_t>() != std::int64_t(u.calls.size())) {
        add(p + "planner_calls", r.at("planner_calls").dump(),
            std::to_string(u.calls.size()) + " (planner_calls listed)", "exact");
      }
      if (r.at("fallbacks").get<std::int64_t>() != own_fallbacks) {
        add(p + "fallbacks", r.at("fallbacks").dump(),
            std::to_string(own_fallbacks) + " (no_path and budget_exhausted calls)", "exact");
      }
      calls += std::int64_t(u.calls.size());
      fallbacks += own_fallbacks;
    }
    for (const TracePlanRef& pl : plans_) {
      const auto& own = uavs_[pl.uav].calls;
      const bool called = std::any_of(own.begin(), own.end(), [&](const auto& c) {
        return c.first == pl.tick && c.second == pl.status;
      });
      if (!called) {
        add("plans (" + uavs_[pl.uav].id + " at t=" + text(time_of(pl.tick)) + " s)", pl.status,
            "no such planner call", "exact", "calls");
      }
    }
    if (metrics_.at("planner_calls").get<std::int64_t>() != calls) {
      add("planner_calls", metrics_.at("planner_calls").dump(), std::to_string(calls), "exact");
    }
    if (metrics_.at("fallbacks").get<std::int64_t>() != fallbacks) {
      add("fallbacks", metrics_.at("fallbacks").dump(), std::to_string(fallbacks), "exact");
    }
  }

  // ---- Per UAV and per run --------------------------------------------------------------------
  void compare_uavs_and_totals() {
    const json& recorded_uavs = metrics_.at("uavs");
    if (recorded_uavs.size() != uavs_.size()) {
      add("uavs", std::to_string(recorded_uavs.size()) + " UAVs",
          std::to_string(uavs_.size()) + " UAVs", "exact");
      return;
    }
    int crashed = 0, completed = 0;
    double time_sum = 0.0, ratio_sum = 0.0, ratio_tol_sum = 0.0, ratio_tol_max = 0.0;
    // The pooled ratio's totals: flown (to the last waypoint), straight, and the tolerance.
    double pooled_flown = 0.0, pooled_straight = 0.0, pooled_tol_m = 0.0;
    int ratios = 0;
    std::optional<double> ratio_max;
    for (std::size_t i = 0; i < uavs_.size(); ++i) {
      const UavTrack& u = uavs_[i];
      const json& r = recorded_uavs.at(i);
      const std::string p = "uavs[" + u.id + "].";
      if (r.at("id").get<std::string>() != u.id) {
        add(p + "id", r.at("id").get<std::string>(), u.id, "the same order");
        continue;
      }
      // Crashed, and when: from the crash events, and the samples must end there.
      const bool is_crashed = crash_time_[i].has_value();
      crashed += is_crashed;
      if (r.at("crashed").get<bool>() != is_crashed) {
        add(p + "crashed", r.at("crashed").dump(), is_crashed ? "true" : "false", "exact");
      }
      const auto crash_time = optional_number(r, "crash_time_s");
      if (crash_time.has_value() != is_crashed ||
          (is_crashed && std::abs(*crash_time - *crash_time_[i]) > kTimeSlack_s)) {
        add(p + "crash_time_s", text(crash_time), text(crash_time_[i]), "0.5 ms");
      }
      const bool ends_crashed =
          u.end() == Phase::kCrashed ||
          (s_.rule == Rule::kCell && !terminal(u.end()) && u.last() < limit_ticks());
      std::optional<double> samples_crash;
      if (ends_crashed) {
        const bool cell_after = s_.rule == Rule::kCell && u.end() == Phase::kCrashed;
        samples_crash = u.t_s[cell_after ? u.last() - 1 : u.last()];
      }
      if (samples_crash.has_value() != is_crashed ||
          (is_crashed && std::abs(*samples_crash - *crash_time_[i]) > kTimeSlack_s)) {
        add(p + "samples end (crash time)", text(samples_crash), text(crash_time_[i]),
            "0.5 ms (the samples stop at the crash)");
      }
      // Completed: the last sample is "done", at the last waypoint.
      const bool done = u.end() == Phase::kDone;
      if (r.at("completed").get<bool>() != done) {
        add(p + "completed", r.at("completed").dump(), done ? "true" : "false", "exact");
      }
      const Vec2 last_wp = u.waypoints.back();
      const Vec2 at_end = u.p_m.back();
      if (done) {
        ++completed;
        time_sum += u.t_s.back();
        const double off = sep(at_end, last_wp);
        if (!reach_possible(u, u.waypoints.size() - 1, u.last())) {
          add(p + "completed (last waypoint reached)", "true",
              text(off) + " m from it: not reached there", text(kPointSlack_m) + " m");
        }
        if (r.at("waypoints_reached").get<int>() != int(u.waypoints.size())) {
          add(p + "waypoints_reached", r.at("waypoints_reached").dump(),
              std::to_string(u.waypoints.size()), "exact (completed)");
        }
      }
      const auto completion = optional_number(r, "completion_time_s");
      if (completion.has_value() != done ||
          (done && std::abs(*completion - u.t_s.back()) > kTimeSlack_s)) {
        add(p + "completion_time_s", text(completion),
            done ? text(u.t_s.back()) : std::string("null"), "0.5 ms");
      }
      // Distance flown and the deviation ratio.
      const double dist_tol = distance_slack_m_[i];
      const double dist = r.at("distance_flown_m").get<double>();
      if (std::abs(dist - distance_m_[i]) > dist_tol) {
        add(p + "distance_flown_m", text(dist), text(distance_m_[i]),
            text(dist_tol) +
                " m (rounded positions: 1.5 mm, 0.71 mm x each change of direction in rad, "
                "(1.5 mm)^2 / 2 chord a tick)");
      }
      double straight = 0.0;
      Vec2 from = u.start;
      for (const Vec2 w : u.waypoints) {
        straight += distance(from, w);
        from = w;
      }
      const double straight_rec = r.at("straight_length_m").get<double>();
      if (std::abs(straight_rec - straight) > kExactRelative * std::max(1.0, straight)) {
        add(p + "straight_length_m", text(straight_rec), text(straight), "1e-9 relative");
      }
      std::optional<double> ratio;
      double ratio_tol = 0.0;
      if (done && straight > 0.0) {
        ratio = (distance_m_[i] + sep(at_end, last_wp)) / straight;
        ratio_tol = (dist_tol + kPointSlack_m) / straight;
        ratio_sum += *ratio;
        ratio_tol_sum += ratio_tol;
        pooled_flown += distance_m_[i] + sep(at_end, last_wp);
        pooled_straight += straight;
        pooled_tol_m += dist_tol + kPointSlack_m;
        ++ratios;
        if (!ratio_max || *ratio > *ratio_max) {
          ratio_max = ratio;
          ratio_tol_max = ratio_tol;
        }
      }
      const auto ratio_rec = optional_number(r, "deviation_ratio");
      if (ratio_rec.has_value() != ratio.has_value() ||
          (ratio && std::abs(*ratio_rec - *ratio) > ratio_tol)) {
        add(p + "deviation_ratio", text(ratio_rec), text(ratio),
            text(ratio_tol) + " (the distance's tolerance over the straight length)");
      }
    }

    const auto integer = [&](const char* key, std::int64_t recomputed) {
      const std::int64_t recorded = metrics_.at(key).get<std::int64_t>();
      if (recorded != recomputed)
        add(key, std::to_string(recorded), std::to_string(recomputed), "exact");
    };
    const auto real = [&](const char* key, std::optional<double> recomputed, double tol,
                          const std::string& why) {
      const auto recorded = optional_number(metrics_, key);
      if (recorded.has_value() != recomputed.has_value() ||
          (recorded && std::abs(*recorded - *recomputed) > tol)) {
        add(key, text(recorded), text(recomputed), why);
      }
    };
    integer("uavs_total", std::int64_t(uavs_.size()));
    integer("crashed_uavs", crashed);
    integer("missions_completed", completed);
    real("survival_rate",
         uavs_.empty() ? 1.0 : double(int(uavs_.size()) - crashed) / double(uavs_.size()), 1e-12,
         "1e-12");
    real("time_to_complete_s_mean",
         completed > 0 ? std::optional<double>(time_sum / completed) : std::nullopt, kTimeSlack_s,
         "0.5 ms");
    real("deviation_ratio_mean",
         ratios > 0 ? std::optional<double>(ratio_sum / ratios) : std::nullopt,
         ratios > 0 ? ratio_tol_sum / ratios : 0.0, "the mean of the UAVs' tolerances");
    real("deviation_ratio_max", ratio_max, ratio_tol_max, "that UAV's tolerance");
    if (metrics_.contains("deviation_ratio_pooled")) {  // not in traces from before it
      real("deviation_ratio_pooled",
           ratios > 0 ? std::optional<double>(pooled_flown / pooled_straight) : std::nullopt,
           ratios > 0 ? pooled_tol_m / pooled_straight : 0.0,
           "the UAVs' distance tolerances over the total straight length");
    }
    real("duration_s", time_of(long(end_tick_)), kTimeSlack_s, "0.5 ms");
    real("min_separation_m",
         std::isfinite(min_separation_m_) ? std::optional<double>(min_separation_m_) : std::nullopt,
         kPairSlack_m,
         text(kPairSlack_m) + " m (positions rounded to 1 mm)" +
             (s_.rule == Rule::kSampled ? "; at the ends of ticks (crash_rule=sampled)" : ""));
    out_.min_separation_continuous_m = min_continuous_m_;

    // The conflict metric: the per-step record sums to the total, and the total lies within
    // what the samples allow.
    std::int64_t listed = 0;
    for (const auto& [tick, n] : recorded_conflicts_) listed += n;
    const std::int64_t total = metrics_.at("conflicts").get<std::int64_t>();
    if (total != listed) {
      add("conflicts (trace's per-step list)", std::to_string(total),
          std::to_string(listed) + " (sum of the list)", "exact");
    }
    if (total < conflicts_sure_ || total > conflicts_possible_) {
      add("conflicts", std::to_string(total),
          conflicts_sure_ == conflicts_possible_
              ? std::to_string(conflicts_sure_)
              : std::to_string(conflicts_sure_) + ".." + std::to_string(conflicts_possible_),
          "pairs within " + text(kPairSlack_m) + " m of the conflict distance may go either way");
    }
  }

  std::string where_;
  Settings s_;
  json metrics_;
  std::vector<UavTrack> uavs_;
  std::map<std::string, std::size_t> index_of_;
  std::map<long, std::int64_t> recorded_conflicts_;  // by tick
  struct TracePlanRef {
    long tick = 0;
    std::size_t uav = 0;
    std::string status;
  };
  std::vector<TracePlanRef> plans_;
  struct RecordedApproach {
    std::size_t a = 0, b = 0;
    double time_s = 0.0;
    double distance_m = 0.0;
    Vec2 position_m;
  };
  bool ca_recorded_ = false;
  std::optional<RecordedApproach> ca_;
  bool passes_recorded_ = false;
  bool calls_recorded_ = false;
  std::vector<Event> recorded_crashes_;
  std::vector<Event> events_;  // crashes the samples allow (sure ones must be recorded)
  std::size_t end_tick_ = 0;
  std::vector<double> distance_m_;
  std::vector<double> distance_slack_m_;
  std::vector<std::optional<double>> crash_time_;
  double min_separation_m_ = std::numeric_limits<double>::infinity();
  double min_continuous_m_ = std::numeric_limits<double>::infinity();
  std::int64_t conflicts_sure_ = 0;
  std::int64_t conflicts_possible_ = 0;
  std::map<std::string, std::size_t> per_kind_;
  std::map<std::string, std::size_t> dropped_;
  TraceCheck out_;
};

}  // namespace

std::string to_text(const Disagreement& d) {
  std::string out = d.metric + ": recorded " + d.recorded + ", recomputed " + d.recomputed;
  if (!d.tolerance.empty()) out += " (tolerance: " + d.tolerance + ")";
  return out;
}

TraceCheck check_trace(const json& trace, std::string_view source) {
  try {
    return Checker(trace, source).run();
  } catch (const json::exception& e) {
    throw InputError(std::string(source) + ": malformed trace (" + e.what() + ")");
  }
}

TraceCheck check_trace_text(std::string_view trace_json, std::string_view source) {
  const json trace = json::parse(trace_json, nullptr, /*allow_exceptions=*/false);
  if (trace.is_discarded()) throw InputError(std::string(source) + ": not JSON");
  return check_trace(trace, source);
}

}  // namespace uavca
