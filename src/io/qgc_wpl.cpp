#include "io/qgc_wpl.hpp"

#include <GeographicLib/LocalCartesian.hpp>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/error.hpp"

namespace uavca {
namespace {

constexpr const char* kHeader = "QGC WPL 110";
constexpr int kNavWaypoint = 16;   // MAV_CMD_NAV_WAYPOINT
constexpr int kFrameGlobal = 0;    // MAV_FRAME_GLOBAL: home, absolute altitude
constexpr int kFrameRelative = 3;  // MAV_FRAME_GLOBAL_RELATIVE_ALT

std::string item(int index, bool current, int frame, LatLon p, double altitude_m) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%d\t%d\t%d\t%d\t0\t0\t0\t0\t%.8f\t%.8f\t%.6f\t1\n", index,
                current ? 1 : 0, frame, kNavWaypoint, p.lat_deg, p.lon_deg, altitude_m);
  return buf;
}

std::vector<std::string_view> tab_fields(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t from = 0;
  while (true) {
    const std::size_t tab = line.find('\t', from);
    out.push_back(line.substr(from, tab == std::string_view::npos ? line.npos : tab - from));
    if (tab == std::string_view::npos) break;
    from = tab + 1;
  }
  return out;
}

}  // namespace

std::string mission_to_qgc_wpl(const UavMission& mission, GeoOrigin origin, double altitude_m) {
  const GeoFrame frame(origin);
  std::string out = std::string(kHeader) + "\n";
  out += item(0, true, kFrameGlobal, frame.to_geodetic(mission.start), 0.0);
  int index = 1;
  for (const Vec2 w : mission.waypoints) {
    out += item(index++, false, kFrameRelative, frame.to_geodetic(w), altitude_m);
  }
  return out;
}

std::string mission_to_qgc_plan(const UavMission& mission, GeoOrigin origin, double altitude_m,
                                double cruise_speed_mps) {
  using nlohmann::json;
  constexpr int kFirmwareArduPilot = 3;  // MAV_AUTOPILOT_ARDUPILOTMEGA
  constexpr int kFixedWing = 1;          // MAV_TYPE_FIXED_WING
  constexpr int kAltitudeRelative = 1;   // QGroundControl's AltitudeMode: relative to home
  const GeoFrame frame(origin);
  json items = json::array();
  int jump = 1;
  for (const Vec2 w : mission.waypoints) {
    const LatLon p = frame.to_geodetic(w);
    items.push_back({{"AMSLAltAboveTerrain", nullptr},
                     {"Altitude", altitude_m},
                     {"AltitudeMode", kAltitudeRelative},
                     {"autoContinue", true},
                     {"command", kNavWaypoint},
                     {"doJumpId", jump++},
                     {"frame", kFrameRelative},
                     {"params", {0, 0, 0, nullptr, p.lat_deg, p.lon_deg, altitude_m}},
                     {"type", "SimpleItem"}});
  }
  const LatLon home = frame.to_geodetic(mission.start);
  json plan = {
      {"fileType", "Plan"},
      {"geoFence", {{"circles", json::array()}, {"polygons", json::array()}, {"version", 2}}},
      {"groundStation", "uavca"},
      {"mission",
       {{"cruiseSpeed", cruise_speed_mps},
        {"firmwareType", kFirmwareArduPilot},
        {"globalPlanAltitudeMode", kAltitudeRelative},
        {"hoverSpeed", 5},
        {"items", items},
        {"plannedHomePosition", {home.lat_deg, home.lon_deg, 0.0}},
        {"vehicleType", kFixedWing},
        {"version", 2}}},
      {"rallyPoints", {{"points", json::array()}, {"version", 2}}},
      {"version", 1}};
  return plan.dump(4) + "\n";
}

UavMission parse_qgc_wpl(std::string_view text, GeoOrigin origin, std::string_view source) {
  const auto fail = [&](int line, const std::string& what) {
    throw InputError(std::string(source) + ":" + std::to_string(line) + ": " + what);
  };
  const GeoFrame frame(origin);
  UavMission m;
  bool home = false;
  int line_no = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t eol = std::min(text.find('\n', pos), text.size());
    std::string_view line = text.substr(pos, eol - pos);
    pos = eol + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line_no == 1) {
      if (line != kHeader)
        fail(1, "not a QGC WPL 110 mission (the first line must be 'QGC WPL 110')");
      continue;
    }
    if (line.find_first_not_of(" \t") == std::string_view::npos) continue;
    const auto f = tab_fields(line);
    if (f.size() != 12) {
      fail(line_no, "expected 12 tab-separated fields, got " + std::to_string(f.size()));
    }
    double v[12];
    for (std::size_t i = 0; i < 12; ++i) {
      const auto [end, ec] = std::from_chars(f[i].data(), f[i].data() + f[i].size(), v[i]);
      if (ec != std::errc() || end != f[i].data() + f[i].size() || !std::isfinite(v[i])) {
        fail(line_no,
             "field " + std::to_string(i + 1) + " '" + std::string(f[i]) + "' is not a number");
      }
    }
    // Truncated as a double: a command beyond int's range would make int() undefined.
    if (std::trunc(v[3]) != kNavWaypoint) continue;
    if (std::abs(v[8]) > 90.0 || std::abs(v[9]) > 180.0) {
      fail(line_no, "latitude or longitude out of range");
    }
    const Vec2 p = frame.to_local({v[8], v[9]});
    if (!home) {
      m.start = p;
      home = true;
    } else {
      m.waypoints.push_back(p);
    }
  }
  if (line_no == 0) fail(1, "empty: not a QGC WPL 110 mission");
  if (!home) fail(line_no, "no home position (item 0)");
  if (m.waypoints.empty()) fail(line_no, "no NAV_WAYPOINT after home: a mission needs a waypoint");
  return m;
}

}  // namespace uavca
