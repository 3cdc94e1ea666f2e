#include "io/replay_pack.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/error.hpp"
#include "io/trace_json.hpp"

namespace uavca {
namespace {

using nlohmann::json;

// Zigzag LEB128: small deltas of either sign take one byte. The viewer reads them with
// arithmetic, not 32-bit bit operations, so values up to 2^53 survive.
class Stream {
 public:
  void put(std::int64_t v) {
    auto z = (std::uint64_t(v) << 1) ^ std::uint64_t(v >> 63);
    while (z >= 0x80) {
      bytes_ += char((z & 0x7f) | 0x80);
      z >>= 7;
    }
    bytes_ += char(z);
  }
  [[nodiscard]] const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

// Streams in the order they follow the header; the header names them in this order.
enum StreamId { kTime, kX, kY, kHeading, kPhase, kPlans, kPath, kDanger, kStreamCount };
constexpr std::array<const char*, kStreamCount> kStreamNames = {"t",     "x",     "y",    "heading",
                                                                "phase", "plans", "path", "danger"};

constexpr double kLimit = 1e9;  // metres, seconds, degrees: beyond this nothing is a trace

// One plan, as the packing needs it: millimetres and cells, nothing of its JSON.
struct StoredPlan {
  std::int64_t t_ms = 0;
  std::uint32_t uav = 0;
  std::uint32_t status = 0;
  std::vector<std::int64_t> path;  // x0, y0, x1, y1, ... in millimetres
  bool has_danger = false;
  std::vector<std::int32_t> cells;       // ix, iy, ... of every step
  std::vector<std::uint32_t> step_ends;  // in entries of `cells`
};

}  // namespace

// A UAV's sample times and positions, kept to code each plan's first point against where the
// UAV was when it planned (the same point, so it costs nothing).
struct Samples {
  std::vector<std::int64_t> t_ms, x_mm, y_mm;
};

struct ReplayPacker::State {
  std::string source;
  json header = json::object();
  std::array<Stream, kStreamCount> sample_streams;  // kTime..kPhase are filled once
  std::map<std::string, std::size_t> ids;
  std::map<std::string, std::size_t> statuses;
  std::vector<std::string> status_names;
  std::vector<StoredPlan> plans;
  std::vector<Samples> samples;  // per UAV
  std::size_t uav_count = 0;
  bool uavs_done = false;

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw InputError(source + ": malformed trace: " + where + " " + what);
  }

  // A number of the trace in thousandths (millimetres, milliseconds, millidegrees): the trace
  // rounds to these, so the packing loses nothing.
  std::int64_t milli(const json& v, const std::string& where) const {
    if (!v.is_number()) fail(where, "is not a number");
    const double d = v.get<double>();
    if (!std::isfinite(d) || std::abs(d) > kLimit) fail(where, "is out of range");
    return std::llround(d * 1000.0);
  }

  const json& array(const json& parent, const char* key, const std::string& where) const {
    if (!parent.is_object() || !parent.contains(key) || !parent[key].is_array()) {
      fail(where + "." + key, "is missing or not a list");
    }
    return parent[key];
  }

  int phase_code(const json& v, const std::string& where) const {
    if (v.is_string()) {
      const auto& s = v.get_ref<const std::string&>();
      if (s == "cruise") return 0;
      if (s == "avoiding") return 1;
      if (s == "crashed") return 2;
      if (s == "done") return 3;
    }
    fail(where, "is " + v.dump() + " (expected cruise, avoiding, crashed or done)");
  }

  void uav(const json& u) {
    const std::size_t index = uav_count++;
    std::string where = "uavs[" + std::to_string(index) + "]";
    if (!u.is_object()) fail(where, "is not an object");
    if (!u.contains("id") || !u["id"].is_string() || u["id"].get<std::string>().empty()) {
      fail(where + ".id", "is missing");
    }
    const std::string id = u["id"].get<std::string>();
    where += " (id \"" + id + "\")";
    if (!ids.emplace(id, index).second) fail(where, "repeats an id");
    if (!u.contains("samples") || !u["samples"].is_object()) fail(where + ".samples", "is missing");
    const json& s = u["samples"];
    const std::string ws = where + ".samples";
    const char* names[] = {"t", "x", "y", "heading_deg", "phase"};
    const json* columns[5];
    for (int c = 0; c < 5; ++c) columns[c] = &array(s, names[c], ws);
    const std::size_t n = columns[0]->size();
    if (n == 0) fail(ws + ".t", "is empty");
    for (int c = 1; c < 5; ++c) {
      if (columns[c]->size() != n) {
        fail(ws + "." + names[c], "has " + std::to_string(columns[c]->size()) +
                                      " entries but samples.t has " + std::to_string(n));
      }
    }
    // Positions and headings are coded as the change of their step from the step before: in
    // straight flight and steady turns that is zero or a rounding millimetre, which deflate
    // shrinks to almost nothing (a turning A* run packs to half the size of plain steps).
    std::int64_t last_t = 0, last_x = 0, last_y = 0, last_h = 0;
    std::int64_t step_x = 0, step_y = 0, step_h = 0;
    Samples& kept = samples.emplace_back();
    kept.t_ms.reserve(n), kept.x_mm.reserve(n), kept.y_mm.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
      const auto at = [&](int c) { return ws + "." + names[c] + "[" + std::to_string(i) + "]"; };
      const std::int64_t ti = milli((*columns[0])[i], at(0));
      if (i > 0 && ti < last_t)
        fail(ws + ".t", "is not in time order at entry " + std::to_string(i));
      sample_streams[kTime].put(ti - last_t);
      const std::int64_t xi = milli((*columns[1])[i], at(1));
      sample_streams[kX].put(xi - last_x - step_x);
      step_x = i == 0 ? 0 : xi - last_x;  // the first sample is a place, not a step
      const std::int64_t yi = milli((*columns[2])[i], at(2));
      sample_streams[kY].put(yi - last_y - step_y);
      step_y = i == 0 ? 0 : yi - last_y;
      kept.t_ms.push_back(ti), kept.x_mm.push_back(xi), kept.y_mm.push_back(yi);
      // Headings wrap: the step from 359.9 to 0.1 degrees is +0.2.
      constexpr std::int64_t kTurn = 360000;
      const std::int64_t hi = ((milli((*columns[3])[i], at(3)) % kTurn) + kTurn) % kTurn;
      std::int64_t dh = (hi - last_h) % kTurn;
      if (dh > kTurn / 2) dh -= kTurn;
      if (dh <= -kTurn / 2) dh += kTurn;
      // The change of a wrapped step is wrapped too.
      std::int64_t ddh = dh - step_h;
      if (ddh > kTurn / 2) ddh -= kTurn;
      if (ddh <= -kTurn / 2) ddh += kTurn;
      sample_streams[kHeading].put(ddh);
      step_h = i == 0 ? 0 : dh;
      last_t = ti, last_x = xi, last_y = yi, last_h = hi;
    }
    // Phases change a few times a flight: runs of (phase, length).
    std::vector<std::pair<int, std::int64_t>> runs;
    for (std::size_t i = 0; i < n; ++i) {
      const int code = phase_code((*columns[4])[i], ws + ".phase[" + std::to_string(i) + "]");
      if (runs.empty() || runs.back().first != code)
        runs.emplace_back(code, 1);
      else
        ++runs.back().second;
    }
    sample_streams[kPhase].put(std::int64_t(runs.size()));
    for (const auto& [code, length] : runs) {
      sample_streams[kPhase].put(code);
      sample_streams[kPhase].put(length);
    }
    json meta = json::object();
    for (const auto& [key, value] : u.items()) {
      if (key != "samples") meta[key] = value;
    }
    meta["n"] = n;
    header["uavs"].push_back(std::move(meta));
  }

  void plan(const json& p) {
    const std::string where = "plans[" + std::to_string(plans.size()) + "]";
    if (!p.is_object()) fail(where, "is not an object");
    if (!p.contains("uav") || !p["uav"].is_string()) fail(where + ".uav", "is missing");
    const auto u = ids.find(p["uav"].get<std::string>());
    if (u == ids.end()) fail(where + ".uav", "names no UAV of the trace (" + p["uav"].dump() + ")");
    if (!p.contains("t")) fail(where + ".t", "is missing");
    StoredPlan stored;
    stored.t_ms = milli(p["t"], where + ".t");
    stored.uav = std::uint32_t(u->second);
    std::string status = "planned";
    if (p.contains("status")) {
      if (!p["status"].is_string()) fail(where + ".status", "is not text");
      status = p["status"].get<std::string>();
    }
    const auto [code, added] = statuses.emplace(status, statuses.size());
    if (added) status_names.push_back(status);
    stored.status = std::uint32_t(code->second);
    const json& path = array(p, "path", where);
    stored.path.reserve(2 * path.size());
    for (std::size_t k = 0; k < path.size(); ++k) {
      const std::string wk = where + ".path[" + std::to_string(k) + "]";
      const json& q = path[k];
      if (!q.is_array() || q.size() < 2) fail(wk, "is not a point [x, y]");
      stored.path.push_back(milli(q[0], wk));
      stored.path.push_back(milli(q[1], wk));
    }
    if (p.contains("danger")) {
      if (!p["danger"].is_array()) fail(where + ".danger", "is not a list");
      stored.has_danger = true;
      const json& danger = p["danger"];
      for (std::size_t k = 0; k < danger.size(); ++k) {
        const json& cells = danger[k];
        const std::string wk = where + ".danger[" + std::to_string(k) + "]";
        if (!cells.is_array()) fail(wk, "is not a list of cells");
        for (std::size_t c = 0; c < cells.size(); ++c) {
          const json& cell = cells[c];
          const std::string wc = wk + "[" + std::to_string(c) + "]";
          if (!cell.is_array() || cell.size() != 2 || !cell[0].is_number_integer() ||
              !cell[1].is_number_integer()) {
            fail(wc, "is not a cell [ix, iy]");
          }
          const std::int64_t ix = cell[0].get<std::int64_t>(), iy = cell[1].get<std::int64_t>();
          if (std::abs(ix) > std::int64_t(kLimit) || std::abs(iy) > std::int64_t(kLimit)) {
            fail(wc, "is out of range");
          }
          stored.cells.push_back(std::int32_t(ix));
          stored.cells.push_back(std::int32_t(iy));
        }
        stored.step_ends.push_back(std::uint32_t(stored.cells.size()));
      }
    }
    plans.push_back(std::move(stored));
  }

  // The plans' streams under `limits`.
  void encode_plans(const PackLimits& limits, Stream& out_plans, Stream& out_path,
                    Stream& out_danger) const {
    std::int64_t last_t = 0;
    std::vector<std::int32_t> previous, current;
    for (const StoredPlan& p : plans) {
      // A path starts where its UAV was at its latest sample at or before the plan.
      const Samples& own = samples[p.uav];
      const auto after = std::upper_bound(own.t_ms.begin(), own.t_ms.end(), p.t_ms);
      std::int64_t last_x = 0, last_y = 0;
      if (after != own.t_ms.begin()) {
        const auto i = std::size_t(after - own.t_ms.begin()) - 1;
        last_x = own.x_mm[i], last_y = own.y_mm[i];
      }
      const std::size_t points = std::min(p.path.size() / 2, limits.path_points.value_or(SIZE_MAX));
      const std::size_t steps =
          std::min(p.step_ends.size(), limits.danger_steps.value_or(SIZE_MAX));
      out_plans.put(p.t_ms - last_t);
      last_t = p.t_ms;
      out_plans.put(p.uav);
      out_plans.put(p.status);
      out_plans.put(std::int64_t(points));
      out_plans.put(p.has_danger ? std::int64_t(steps) + 1 : 0);
      for (std::size_t k = 0; k < points; ++k) {
        out_path.put(p.path[2 * k] - last_x);
        out_path.put(p.path[2 * k + 1] - last_y);
        last_x = p.path[2 * k], last_y = p.path[2 * k + 1];
      }
      // Each intruder's cell moves a cell or so per step, and a step lists the intruders in
      // the order of the step before: a cell is coded against the same entry of that step.
      previous.clear();
      for (std::size_t k = 0; k < steps; ++k) {
        const std::size_t begin = k == 0 ? 0 : p.step_ends[k - 1], end = p.step_ends[k];
        out_danger.put(std::int64_t((end - begin) / 2));
        current.assign(p.cells.begin() + std::ptrdiff_t(begin),
                       p.cells.begin() + std::ptrdiff_t(end));
        std::int64_t bx = 0, by = 0;
        for (std::size_t c = 0; 2 * c < current.size(); ++c) {
          if (2 * c + 1 < previous.size()) bx = previous[2 * c], by = previous[2 * c + 1];
          out_danger.put(current[2 * c] - bx);
          out_danger.put(current[2 * c + 1] - by);
          bx = current[2 * c], by = current[2 * c + 1];
        }
        std::swap(previous, current);
      }
    }
  }
};

ReplayPacker::ReplayPacker(std::string_view trace_json, std::string_view source)
    : state_(std::make_unique<State>()) {
  State& s = *state_;
  s.source = std::string(source);
  s.header["uavs"] = json::array();
  // Each element of "uavs" and "plans" is packed when its object closes and then dropped
  // from the tree. Plans that come before the UAVs they name are kept, and packed after.
  std::string top_key;
  std::string open_array;  // the top-level key whose list is being read
  std::vector<json> early_plans;
  const auto on_event = [&](int depth, json::parse_event_t event, json& parsed) {
    using E = json::parse_event_t;
    if (depth == 1 && event == E::key) top_key = parsed.get<std::string>();
    if (depth == 1 && event == E::array_start) open_array = top_key;
    if (depth == 1 && event == E::array_end) {
      if (open_array == "uavs") s.uavs_done = true;
      open_array.clear();
    }
    // The planner calls are the checker's, not the viewer's: left out of the page.
    if (depth == 2 && open_array == "planner_calls") return false;
    if (depth != 2 || (open_array != "uavs" && open_array != "plans")) return true;
    if (event != E::object_end && event != E::array_end && event != E::value) return true;
    if (open_array == "uavs") {
      s.uav(parsed);
    } else if (s.uavs_done) {
      s.plan(parsed);
    } else {
      early_plans.push_back(std::move(parsed));
    }
    return false;
  };
  json doc = json::parse(trace_json.begin(), trace_json.end(), on_event,
                         /*allow_exceptions=*/false);
  if (doc.is_discarded() || !doc.is_object()) throw InputError(s.source + ": not a JSON document");
  if (doc.value("format", "") != "uavca-trace") {
    throw InputError(s.source + ": not a uavca trace (format is not \"uavca-trace\")");
  }
  if (!doc.contains("version") || !doc["version"].is_number_integer() ||
      doc["version"].get<int>() > kTraceFormatVersion) {
    throw InputError(s.source + ": trace version not supported (this uavca reads " +
                     std::to_string(kTraceFormatVersion) + ")");
  }
  for (const char* key : {"uavs", "plans", "metrics", "field", "params"}) {
    if (!doc.contains(key)) throw InputError(s.source + ": trace has no '" + key + "'");
  }
  if (!doc["uavs"].is_array()) s.fail("\"uavs\"", "is not a list");
  if (!doc["plans"].is_array()) s.fail("\"plans\"", "is not a list");
  if (s.uav_count == 0) s.fail("\"uavs\"", "is empty");
  s.uavs_done = true;
  for (const json& p : early_plans) s.plan(p);
  for (const auto& [key, value] : doc.items()) {
    if (key != "uavs" && key != "plans" && key != "planner_calls") s.header[key] = value;
  }
}

ReplayPacker::~ReplayPacker() = default;

std::size_t ReplayPacker::plans() const { return state_->plans.size(); }

std::string ReplayPacker::pack(const PackLimits& limits) const {
  const State& s = *state_;
  Stream plans, path, danger;
  s.encode_plans(limits, plans, path, danger);
  const std::array<const Stream*, kStreamCount> streams = {&s.sample_streams[kTime],
                                                           &s.sample_streams[kX],
                                                           &s.sample_streams[kY],
                                                           &s.sample_streams[kHeading],
                                                           &s.sample_streams[kPhase],
                                                           &plans,
                                                           &path,
                                                           &danger};
  json header = s.header;
  json lengths = json::array();
  for (const Stream* st : streams) lengths.push_back(st->bytes().size());
  header["plans"] = s.plans.size();
  header["packed"] = {
      {"streams", kStreamNames},
      {"lengths", lengths},
      {"statuses", s.status_names},
      {"danger_steps_kept", limits.danger_steps ? json(*limits.danger_steps) : json()},
      {"path_points_kept", limits.path_points ? json(*limits.path_points) : json()}};
  const std::string text = header.dump();
  std::string out(kReplayPackMagic);
  const auto size = std::uint32_t(text.size());
  for (int b = 0; b < 4; ++b) out += char((size >> (8 * b)) & 0xff);
  out += text;
  for (const Stream* st : streams) out += st->bytes();
  return out;
}

}  // namespace uavca
