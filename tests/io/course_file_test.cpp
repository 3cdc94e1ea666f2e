// The test bed's course files: geodetic lines to the local metres of a scenario, checked against
// GeographicLib's own forward and reverse, and malformed courses named by their line.
#include "io/course_file.hpp"

#include <gtest/gtest.h>

#include <GeographicLib/LocalCartesian.hpp>
#include <string>

#include "core/error.hpp"

namespace uavca {
namespace {

constexpr double kCornerLat = 32.606573;
constexpr double kCornerLon = -85.490356;

// Where a point `east_m` east and `south_m` south of the corner is, by GeographicLib's reverse.
std::string line_at(int plane, double east_m, double south_m, double altitude_m = 100.0) {
  const GeographicLib::LocalCartesian frame(kCornerLat, kCornerLon, 0.0);
  double lat = 0.0, lon = 0.0, h = 0.0;
  frame.Reverse(east_m, -south_m, 0.0, lat, lon, h);
  char buf[128];
  std::snprintf(buf, sizeof buf, "%d %.9f %.9f %.1f\n", plane, lat, lon, altitude_m);
  return buf;
}

std::string header(double size_m = 500.0) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "#\tNorth-west corner: (%.6f, %.6f)\n", kCornerLat, kCornerLon);
  return "# A course written for this test\n#\tField size: " + std::to_string(int(size_m)) +
         " m\n" + buf + "\n";
}

TEST(CourseFile, ReadsStartsAndWaypointsInLocalMetres) {
  const std::string text = header() + line_at(0, 100, 250) + line_at(1, 400, 250) +
                           "\n   \n# plane 0's waypoints\n" + line_at(0, 400, 250) +
                           line_at(0, 400, 100) + line_at(1, 100, 250) + line_at(2, 250, 450) +
                           line_at(2, 250, 50) + "\n";
  const Course c = parse_course(text, WorldDefaults{}, "t.course");
  EXPECT_DOUBLE_EQ(c.north_west_lat_deg, kCornerLat);
  EXPECT_DOUBLE_EQ(c.north_west_lon_deg, kCornerLon);
  EXPECT_DOUBLE_EQ(c.scenario.field.size_m, 500.0);
  ASSERT_EQ(c.scenario.uavs.size(), 3u);
  // The lines carry 1e-9 degrees, about 0.1 mm.
  const auto near = [](Vec2 a, Vec2 b) { return distance(a, b) < 1e-3; };
  const auto& u0 = c.scenario.uavs[0];
  EXPECT_EQ(u0.id, "0");
  EXPECT_TRUE(near(u0.start, {100, 250}));  // 250 m south of the north edge: y = 250
  ASSERT_EQ(u0.waypoints.size(), 2u);
  EXPECT_TRUE(near(u0.waypoints[0], {400, 250}));
  EXPECT_TRUE(near(u0.waypoints[1], {400, 400}));
  EXPECT_TRUE(near(c.scenario.uavs[1].start, {400, 250}));
  EXPECT_TRUE(near(c.scenario.uavs[1].waypoints[0], {100, 250}));
  EXPECT_TRUE(near(c.scenario.uavs[2].start, {250, 50}));
  EXPECT_TRUE(near(c.scenario.uavs[2].waypoints[0], {250, 450}));
  EXPECT_DOUBLE_EQ(u0.spec.speed_mps, WorldDefaults{}.speed_mps);
}

TEST(CourseFile, WithoutAHeaderTheFieldIsTheBoundingBox) {
  const std::string text =
      line_at(0, 50, 100) + line_at(0, 350, 100) + line_at(1, 200, 20) + line_at(1, 200, 320);
  const Course c = parse_course(text, WorldDefaults{}, "t.course");
  // West edge at the westernmost point (east 50), north edge at the northernmost (south 20):
  // 300 m each way, so the square's side is 300 m.
  EXPECT_NEAR(c.scenario.field.size_m, 300.0, 1e-3);
  const GeographicLib::LocalCartesian frame(kCornerLat, kCornerLon, 0.0);
  double lat = 0.0, lon = 0.0, h = 0.0;
  frame.Reverse(50.0, -20.0, 0.0, lat, lon, h);
  // The tangent plane's lines of constant north are not parallels: millimetres over 150 m.
  EXPECT_NEAR(c.north_west_lat_deg, lat, 1e-7);
  EXPECT_NEAR(c.north_west_lon_deg, lon, 1e-7);
  EXPECT_NEAR(c.scenario.uavs[0].start.x, 0.0, 1e-2);
  EXPECT_NEAR(c.scenario.uavs[1].start.y, 300.0, 1e-2);
  EXPECT_NEAR(c.scenario.uavs[0].waypoints[0].x, 300.0, 1e-2);
}

TEST(CourseFile, MalformedLinesAreNamedByNumber) {
  const std::string h = header();  // 4 lines
  struct Case {
    std::string text;
    std::string expect;
  };
  const Case cases[] = {
      {h + "0 32.6 -85.49\n", "t.course:5: expected 4 fields"},
      {h + "0 200 -85.49 100\n0 32.6 -85.49 100\n", "t.course:5: latitude 200 is outside"},
      {h + "0 32.6 -185.49 100\n", "t.course:5: longitude -185.49 is outside"},
      {h + line_at(0, 10, 10) + line_at(2, 20, 20), "t.course:6: plane 2 appears before plane 1"},
      {h + "x 32.6 -85.49 100\n", "t.course:5: plane id 'x'"},
      {h + "0 32.6 abc 100\n", "t.course:5: longitude 'abc' is not a number"},
      {h + line_at(0, 10, 10), "t.course:5: plane 0 has a start but no waypoint"},
      {h, "no plane"},
      {h + line_at(0, 10, 10) + line_at(0, 600, 10), "t.course:6: point"},
      {"#\tNorth-west corner: (32.6)\n", "t.course:1: the north-west corner needs"},
  };
  for (const auto& c : cases) {
    try {
      (void)parse_course(c.text, WorldDefaults{}, "t.course");
      ADD_FAILURE() << "accepted: " << c.expect;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(c.expect), std::string::npos)
          << e.what() << "\nexpected: " << c.expect;
    }
  }
}

TEST(CourseFile, AWrittenCourseReadsBackToTheMillimetre) {
  Scenario s{{800.0, 5.0}, {}};
  const Vec2 points[][3] = {{{10, 20}, {400, 790}, {799, 1}}, {{0, 0}, {800, 800}, {123.4, 567.8}}};
  for (const auto& p : points) {
    UavMission m;
    m.id = "uav-" + std::to_string(s.uavs.size());
    m.start = p[0];
    m.waypoints = {p[1], p[2]};
    s.uavs.push_back(m);
  }
  const GeoOrigin south_west{-33.9, 151.2};  // far from the test bed: nothing is assumed
  const std::string text = course_to_text(s, south_west, 50.0);
  const Course back = parse_course(text, WorldDefaults{}, "w.course");
  EXPECT_DOUBLE_EQ(back.scenario.field.size_m, 800.0);
  ASSERT_EQ(back.scenario.uavs.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const UavMission& m = back.scenario.uavs[i];
    EXPECT_EQ(m.id, std::to_string(i));  // the format numbers its planes
    EXPECT_NEAR(distance(m.start, s.uavs[i].start), 0.0, 1e-3);
    ASSERT_EQ(m.waypoints.size(), 2u);
    for (std::size_t k = 0; k < 2; ++k) {
      EXPECT_NEAR(distance(m.waypoints[k], s.uavs[i].waypoints[k]), 0.0, 1e-3);
    }
  }
  // The corner in the header is the field's (0, size) on the earth.
  const LatLon corner = GeoFrame(south_west).to_geodetic({0.0, 800.0});
  EXPECT_NEAR(back.north_west_lat_deg, corner.lat_deg, 1e-9);
  EXPECT_NEAR(back.north_west_lon_deg, corner.lon_deg, 1e-9);
}

}  // namespace
}  // namespace uavca
