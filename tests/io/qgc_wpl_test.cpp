// ArduPilot's QGC WPL 110 mission files: the format line by line, a round trip to 1e-7 degrees,
// and malformed files named by their line.
#include "io/qgc_wpl.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "support/auburn_origin.hpp"

namespace uavca {
namespace {

using testing_support::kAuburn;

UavMission mission() {
  UavMission m;
  m.id = "a";
  m.start = {100.0, 250.0};
  m.waypoints = {{400.0, 250.0}, {400.0, 400.0}, {123.456, 78.9}};
  return m;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

std::vector<std::string> tabs(const std::string& line) {
  std::vector<std::string> out;
  std::size_t from = 0;
  for (std::size_t t; (t = line.find('\t', from)) != std::string::npos; from = t + 1) {
    out.push_back(line.substr(from, t - from));
  }
  out.push_back(line.substr(from));
  return out;
}

TEST(QgcWpl, HomeThenRelativeAltitudeWaypointsLineByLine) {
  const auto l = lines(mission_to_qgc_wpl(mission(), kAuburn, 100.0));
  ASSERT_EQ(l.size(), 5u);
  EXPECT_EQ(l[0], "QGC WPL 110");
  for (std::size_t i = 1; i < l.size(); ++i) {
    const auto f = tabs(l[i]);
    ASSERT_EQ(f.size(), 12u) << l[i];
    EXPECT_EQ(f[0], std::to_string(i - 1));  // index
    EXPECT_EQ(f[1], i == 1 ? "1" : "0");     // current: home
    EXPECT_EQ(f[2], i == 1 ? "0" : "3");     // frame: global home, relative-altitude waypoints
    EXPECT_EQ(f[3], "16");                   // MAV_CMD_NAV_WAYPOINT
    for (int p = 4; p < 8; ++p) EXPECT_EQ(f[std::size_t(p)], "0");
    EXPECT_EQ(std::stod(f[10]), i == 1 ? 0.0 : 100.0);
    EXPECT_EQ(f[11], "1");  // autocontinue
  }
  // The start 250 m north and 100 m east of the origin.
  const auto home = tabs(l[1]);
  EXPECT_NEAR(std::stod(home[8]), 32.6 + 250.0 / 110857.0, 1e-4);
  EXPECT_NEAR(std::stod(home[9]), -85.49 + 100.0 / 93860.0, 1e-4);
}

TEST(QgcWpl, ExportThenImportGivesTheSameWaypointsTo1e7Degrees) {
  const std::string first = mission_to_qgc_wpl(mission(), kAuburn, 100.0);
  const UavMission back = parse_qgc_wpl(first, kAuburn, "a.waypoints");
  ASSERT_EQ(back.waypoints.size(), mission().waypoints.size());
  EXPECT_LT(distance(back.start, mission().start), 2e-3);  // 1e-8 degrees is about 1 mm
  const auto a = lines(first), b = lines(mission_to_qgc_wpl(back, kAuburn, 100.0));
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 1; i < a.size(); ++i) {
    for (const std::size_t f : {std::size_t(8), std::size_t(9)}) {
      EXPECT_NEAR(std::stod(tabs(a[i])[f]), std::stod(tabs(b[i])[f]), 1e-7) << i;
    }
  }
}

TEST(QgcWpl, OtherCommandsAreSkippedAndMalformedLinesNamed) {
  std::string text = mission_to_qgc_wpl(mission(), kAuburn, 100.0);
  // A takeoff (22) between home and the first waypoint has no place in a 2-D mission.
  text.insert(text.find("\n1\t") + 1, "9\t0\t3\t22\t0\t0\t0\t0\t0\t0\t30\t1\n");
  EXPECT_EQ(parse_qgc_wpl(text, kAuburn, "a.waypoints").waypoints.size(), 3u);

  struct Case {
    std::string text, expect;
  };
  const Case cases[] = {
      {"QGC WPL 100\n", "a.waypoints:1: not a QGC WPL 110 mission"},
      {"", "a.waypoints:1: empty"},
      {"QGC WPL 110\n0\t1\t0\t16\t0\t0\t0\n", "a.waypoints:2: expected 12 tab-separated fields"},
      {"QGC WPL 110\n0\t1\t0\t16\t0\t0\t0\t0\tx\t-85\t0\t1\n", "a.waypoints:2: field 9 'x'"},
      {"QGC WPL 110\n0\t1\t0\t16\t0\t0\t0\t0\t95\t-85\t0\t1\n", "a.waypoints:2: latitude"},
      {"QGC WPL 110\n0\t1\t0\t16\t0\t0\t0\t0\t32.6\t-85.49\t0\t1\n", "no NAV_WAYPOINT after home"},
  };
  for (const auto& c : cases) {
    try {
      (void)parse_qgc_wpl(c.text, kAuburn, "a.waypoints");
      ADD_FAILURE() << "accepted: " << c.expect;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(c.expect), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace uavca

namespace uavca {
namespace {

TEST(QgcPlan, APlanOfSimpleNavWaypointsFromHome) {
  const auto plan = nlohmann::json::parse(mission_to_qgc_plan(mission(), kAuburn, 100.0, 5.0));
  EXPECT_EQ(plan["fileType"], "Plan");
  EXPECT_EQ(plan["version"], 1);
  const auto& m = plan["mission"];
  EXPECT_EQ(m["version"], 2);
  EXPECT_EQ(m["firmwareType"], 3);
  EXPECT_EQ(m["vehicleType"], 1);
  const LatLon home = to_geodetic(kAuburn, mission().start);
  EXPECT_DOUBLE_EQ(m["plannedHomePosition"][0].get<double>(), home.lat_deg);
  EXPECT_DOUBLE_EQ(m["plannedHomePosition"][1].get<double>(), home.lon_deg);
  ASSERT_EQ(m["items"].size(), mission().waypoints.size());
  for (std::size_t i = 0; i < m["items"].size(); ++i) {
    const auto& item = m["items"][i];
    EXPECT_EQ(item["type"], "SimpleItem");
    EXPECT_EQ(item["command"], 16);
    EXPECT_EQ(item["frame"], 3);
    EXPECT_EQ(item["doJumpId"], int(i) + 1);
    const LatLon p = to_geodetic(kAuburn, mission().waypoints[i]);
    EXPECT_DOUBLE_EQ(item["params"][4].get<double>(), p.lat_deg);
    EXPECT_DOUBLE_EQ(item["params"][5].get<double>(), p.lon_deg);
    EXPECT_EQ(item["params"][6].get<double>(), 100.0);
    // And back to the local metres it came from (GeographicLib's round trip is good to
    // micrometres).
    EXPECT_LT(distance(to_local(kAuburn, p), mission().waypoints[i]), 1e-4);
  }
}

}  // namespace
}  // namespace uavca
