// The test bed's course files: lines written here by the test bed's own generator's rules
// (holtjma/AU-UAV-ROS, ExtraTools/generator.cpp: whole metres from the north-west corner,
// latitude at 111,200 m a degree, longitude by the law of haversines on a 6,371,000 m sphere,
// printed with %lf), read back to the metres they were drawn at; edge and corner points as the
// generator draws them; a course written through WGS84 (GeographicLib) read within the
// tolerance; malformed courses named by their line.
#include "io/course_file.hpp"

#include <gtest/gtest.h>

#include <GeographicLib/LocalCartesian.hpp>
#include <cmath>
#include <numbers>
#include <string>

#include "core/error.hpp"

namespace uavca {
namespace {

constexpr double kCornerLat = 32.606573;
constexpr double kCornerLon = -85.490356;

// A data line as the test bed's generator writes it, for the point `east_m` east and `south_m`
// south of the corner: its arithmetic, its format.
std::string generator_line(int plane, double east_m, double south_m) {
  constexpr double kPi = std::numbers::pi;
  const double lat = kCornerLat - (1.0 / 111200.0) * south_m;
  double temp = std::pow(std::sin((east_m / 6371000.0) / 2.0), 2);
  temp = temp / (std::sin(kPi / 2.0 - lat * kPi / 180.0) * std::sin(kPi / 2.0 - lat * kPi / 180.0));
  const double lon = kCornerLon + 2.0 * (180.0 / kPi) * std::asin(std::sqrt(temp));
  char buf[128];
  std::snprintf(buf, sizeof buf, "%d\t\t%lf\t%lf\t%lf\n", plane, lat, lon, 400.0);
  return buf;
}

// The same point placed by another geodesy: GeographicLib's WGS84 tangent plane at the corner.
std::string wgs84_line(int plane, double east_m, double south_m) {
  const GeographicLib::LocalCartesian frame(kCornerLat, kCornerLon, 0.0);
  double lat = 0.0, lon = 0.0, h = 0.0;
  frame.Reverse(east_m, -south_m, 0.0, lat, lon, h);
  char buf[128];
  std::snprintf(buf, sizeof buf, "%d %.9f %.9f 400\n", plane, lat, lon);
  return buf;
}

// The generator's header, as the test bed's files carry it.
std::string header(int size_m = 500) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "#Auburn University ATTRACT Project - AU_UAV_ROS Sub-project\n"
                "#Randomly generated course file\n#Settings:\n#\tNumber of planes: 4\n"
                "#\tField size: %d meters by %d meters\n#\tWaypoints per plane: 50\n"
                "#\tNorth-west corner: (%lf, %lf)\n#\tAltitude range: 400 - 400\n\n",
                size_m, size_m, kCornerLat, kCornerLon);
  return buf;
}

// The files round to a millionth of a degree: 0.056 m of latitude, 0.047 m of longitude.
constexpr double kRounding_m = 0.08;

TEST(CourseFile, ReadsStartsAndWaypointsInLocalMetres) {
  const std::string text = header() + "#Starting waypoints\n" + generator_line(0, 100, 250) +
                           generator_line(1, 400, 250) + "\n   \n#Plane ID: 0\n" +
                           generator_line(0, 400, 250) + generator_line(0, 400, 100) +
                           generator_line(1, 100, 250) + generator_line(2, 250, 450) +
                           generator_line(2, 250, 50) + "\n";
  const Course c = parse_course(text, WorldDefaults{}, "t.course");
  EXPECT_DOUBLE_EQ(c.north_west_lat_deg, kCornerLat);
  EXPECT_DOUBLE_EQ(c.north_west_lon_deg, kCornerLon);
  EXPECT_DOUBLE_EQ(c.scenario.field.size_m, 500.0);
  ASSERT_EQ(c.scenario.uavs.size(), 3u);
  const auto near = [](Vec2 a, Vec2 b) { return distance(a, b) < kRounding_m; };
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

// The generator draws each offset in whole metres from 0 to the field's size inclusive: its
// points lie on every edge and in every corner.
TEST(CourseFile, EdgesAndCornersAsTheGeneratorDrawsThemAreInside) {
  for (const int size : {500, 1000}) {
    const double n = size;
    const Vec2 drawn[] = {{0, 0},     {n, 0},     {0, n},     {n, n},
                          {n / 2, 0}, {n / 2, n}, {0, n / 2}, {n, n / 2}};
    std::string text = header(size);
    for (const Vec2 e : drawn) text += generator_line(0, e.x, e.y);  // east, south
    const Course c = parse_course(text, WorldDefaults{}, "edges.course");
    const UavMission& m = c.scenario.uavs.at(0);
    ASSERT_EQ(m.waypoints.size(), 7u);
    for (std::size_t k = 0; k < 8; ++k) {
      const Vec2 got = k == 0 ? m.start : m.waypoints[k - 1];
      const Vec2 want{drawn[k].x, n - drawn[k].y};
      EXPECT_LT(distance(got, want), kRounding_m) << size << " m, point " << k;
      EXPECT_TRUE(got.x >= 0.0 && got.x <= n && got.y >= 0.0 && got.y <= n)
          << size << " m, point " << k;
    }
  }
}

// Through WGS84 the generator's far edges move: 2.09 m beyond the east edge of a 1000 m field.
// Such a course is read within kCourseEdgeTolerance_m (its points moved onto the edge); farther
// out, refused by line.
TEST(CourseFile, ACourseWrittenThroughAnotherGeodesyIsReadWithinTheTolerance) {
  const std::string text = header(1000) + wgs84_line(0, 1002.1, 997.3) + wgs84_line(0, 0, 0);
  const Course c = parse_course(text, WorldDefaults{}, "wgs84.course");
  const Vec2 start = c.scenario.uavs.at(0).start;
  EXPECT_DOUBLE_EQ(start.x, 1000.0);  // 2.1 m beyond in WGS84, and the other geodesy's 0.2 %
  EXPECT_NEAR(start.y, 1000.0 - 997.3 * 111200.0 / 110897.0, 0.5);
  try {
    (void)parse_course(header(1000) + wgs84_line(0, 10, 10) + wgs84_line(0, 1008, 10),
                       WorldDefaults{}, "far.course");
    ADD_FAILURE() << "a point 4 m beyond the east edge was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("far.course:11: point"), std::string::npos) << e.what();
  }
}

// The generator's start-spacing loop writes a rejected start under a lower plane id, so a
// plane's start may be listed again, after other planes' (final_8_500m_2: 0, 1, 2, 3, 4, 4, 5,
// 4, 5, 6, 7). The test bed starts the plane at its first line and flies to the others, in file
// order, as waypoints before its own.
TEST(CourseFile, AStartListedAgainIsAWaypointInFileOrder) {
  const std::string text =
      header() + "#Starting waypoints\n" + generator_line(0, 10, 10) + generator_line(1, 100, 100) +
      generator_line(1, 200, 200) + generator_line(2, 300, 300) + generator_line(1, 150, 150) +
      "\n#Plane ID: 0\n" + generator_line(0, 20, 20) + "\n#Plane ID: 1\n" +
      generator_line(1, 400, 400) + "\n#Plane ID: 2\n" + generator_line(2, 50, 50);
  const Course c = parse_course(text, WorldDefaults{}, "dup.course");
  const UavMission& m = c.scenario.uavs.at(1);
  EXPECT_LT(distance(m.start, {100, 400}), kRounding_m);
  ASSERT_EQ(m.waypoints.size(), 3u);
  EXPECT_LT(distance(m.waypoints[0], {200, 300}), kRounding_m);
  EXPECT_LT(distance(m.waypoints[1], {150, 350}), kRounding_m);
  EXPECT_LT(distance(m.waypoints[2], {400, 100}), kRounding_m);
}

TEST(CourseFile, WithoutAHeaderTheFieldIsTheBoundingBox) {
  const std::string text = generator_line(0, 50, 100) + generator_line(0, 350, 100) +
                           generator_line(1, 200, 20) + generator_line(1, 200, 320);
  const Course c = parse_course(text, WorldDefaults{}, "t.course");
  // West edge at the westernmost point (east 50), north edge at the northernmost (south 20):
  // 300 m each way, so the square's side is 300 m.
  EXPECT_NEAR(c.scenario.field.size_m, 300.0, kRounding_m);
  EXPECT_NEAR(c.north_west_lat_deg, kCornerLat - 20.0 / 111200.0, 1e-6);
  EXPECT_NEAR(c.scenario.uavs[0].start.x, 0.0, kRounding_m);
  EXPECT_NEAR(c.scenario.uavs[1].start.y, 300.0, kRounding_m);
  EXPECT_NEAR(c.scenario.uavs[0].waypoints[0].x, 300.0, kRounding_m);
}

TEST(CourseFile, MalformedLinesAreNamedByNumber) {
  const std::string h =
      "# A course written for this test\n#\tField size: 500 m\n"
      "#\tNorth-west corner: (32.606573, -85.490356)\n\n";  // 4 lines
  struct Case {
    std::string text;
    std::string expect;
  };
  const Case cases[] = {
      {h + "0 32.6 -85.49\n", "t.course:5: expected 4 fields"},
      {h + "0 200 -85.49 100\n0 32.6 -85.49 100\n", "t.course:5: latitude 200 is outside"},
      {h + "0 32.6 -185.49 100\n", "t.course:5: longitude -185.49 is outside"},
      {h + generator_line(0, 10, 10) + generator_line(2, 20, 20),
       "t.course:6: plane 2 appears before plane 1"},
      {h + "x 32.6 -85.49 100\n", "t.course:5: plane id 'x'"},
      {h + "0 32.6 abc 100\n", "t.course:5: longitude 'abc' is not a number"},
      {h + generator_line(0, 10, 10), "t.course:5: plane 0 has a start but no waypoint"},
      {h, "no plane"},
      {h + generator_line(0, 10, 10) + generator_line(0, 600, 10), "t.course:6: point"},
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
