// AU_UAV_ROS's geometry (sim/testbed_geometry.hpp) against the test bed itself and against
// numbers worked out by hand from its formulas. The track below is the test bed's own
// telemetry: plane 0 of its course final_4_500m_2 flown with no avoidance, as its KMLCreator
// logged it (holtjma/AU-UAV-ROS, AU_UAV_stack/AU_UAV_ROS/flightData/NoAvoidance/
// final_4_500m_2_test.kml @ d5db040), positions printed to a millionth of a degree.
#include "sim/testbed_geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/angle.hpp"

namespace uavca {
namespace {

const TestbedGeometry kAuburn(kTestbedNorthWest, 500.0);

Pose at(LatLon p, double heading_deg) { return {kAuburn.to_local(p), deg_to_rad(heading_deg)}; }

// One update, by hand. The plane at (32.605899, -85.490239) heading north (0), its destination
// (32.603470, -85.490025): the great-circle bearing is 175.76 degrees, the gap 175.76 one way and
// 184.24 the other, so the heading turns right by 22.5. Latitude: + 11.176 cos(22.5) / 111200 =
// 32.605991853216. Longitude: 2 asin(sqrt((7.69303281e-13 - sin^2(dlat / 2)) / (cos(lat1)
// cos(lat2)))) east = -85.490193329056. Its haversine length: 11.176 m.
TEST(TestbedGeometry, OneUpdateAsWorkedByHandFromItsFormulas) {
  const Pose from = at({32.605899, -85.490239}, 0.0);
  const Vec2 destination = kAuburn.to_local({32.603470, -85.490025});
  const Pose next = kAuburn.step(from, destination, 11.176, 22.5, {});
  EXPECT_NEAR(rad_to_deg(next.heading_rad), 22.5, 1e-9);
  const LatLon p = kAuburn.to_geodetic(next.position);
  EXPECT_NEAR(p.lat_deg, 32.605991853216, 1e-10);
  EXPECT_NEAR(p.lon_deg, -85.490193329056, 1e-10);
  EXPECT_NEAR(kAuburn.distance_m(from.position, next.position), 11.176, 1e-6);
}

// The haversine on the 6,371,000 m sphere, by hand: between the two points above, 270.835331 m.
TEST(TestbedGeometry, DistanceIsTheHaversineOnItsSphere) {
  const Vec2 a = kAuburn.to_local({32.605899, -85.490239});
  const Vec2 b = kAuburn.to_local({32.603470, -85.490025});
  EXPECT_NEAR(kAuburn.distance_m(a, b), 270.835330884, 1e-6);
  EXPECT_NEAR(kAuburn.distance_m(b, a), 270.835330884, 1e-6);
}

// The test bed's own track: from its start, heading north, toward its first waypoint, ten
// updates as the test bed logged them.
TEST(TestbedGeometry, FliesTheTestBedsOwnTrack) {
  const LatLon logged[] = {
      {32.605992, -85.490193}, {32.606063, -85.490109}, {32.606101, -85.489999},
      {32.606101, -85.489879}, {32.606063, -85.489769}, {32.605992, -85.489685},
      {32.605899, -85.489639}, {32.605798, -85.489638}, {32.605699, -85.489655},
      {32.605599, -85.489671},
  };
  Pose pose = at({32.605899, -85.490239}, 0.0);
  const Vec2 waypoint = kAuburn.to_local({32.603470, -85.490025});
  for (const LatLon& want : logged) {
    pose = kAuburn.step(pose, waypoint, 11.176, 22.5, {});
    const LatLon got = kAuburn.to_geodetic(pose.position);
    // The log rounds to 5e-7 degrees.
    EXPECT_NEAR(got.lat_deg, want.lat_deg, 6e-7);
    EXPECT_NEAR(got.lon_deg, want.lon_deg, 6e-7);
  }
}

// The test bed compared the heading gap after C's int abs(int): a gap of 22.9 degrees is 22,
// under the 22.5 limit, so the heading snaps onto the bearing; with a true fabs it turns 22.5.
TEST(TestbedGeometry, AGapUnder23DegreesSnapsUnderTheIntAbs) {
  const Pose from = at({32.604, -85.488}, 0.0);
  // A destination 1 km away along 22.9 degrees in the local metres, whose great-circle bearing
  // differs from that by hundredths of a degree.
  const double b = deg_to_rad(22.9);
  const Vec2 destination = from.position + Vec2{std::sin(b), std::cos(b)} * 1000.0;
  const double bearing = rad_to_deg(kAuburn.step(from, destination, 11.176, 22.5, {}).heading_rad);
  EXPECT_NEAR(bearing, 22.9, 0.05);
  EXPECT_GT(bearing, 22.6);
  const Pose turned = kAuburn.step(from, destination, 11.176, 22.5, {.int_abs = false});
  EXPECT_NEAR(rad_to_deg(turned.heading_rad), 22.5, 1e-9);
}

// Heading exactly north the plane drifts west: its latitude step (111,200 m a degree) is shorter
// than the sphere's 11.176 m, and the rest goes to the longitude, on the side of a heading that
// is not above 0. sqrt(11.176^2 - (11.176 x 111194.93 / 111200)^2) = 0.1068 m.
TEST(TestbedGeometry, DueNorthDriftsWestAsTheTestBedDid) {
  const Pose from = at({32.604, -85.488}, 0.0);
  const Vec2 far_north = kAuburn.to_local({32.7, -85.488});
  const Pose next = kAuburn.step(from, far_north, 11.176, 22.5, {});
  const double west_m = kAuburn.distance_m(
      next.position, kAuburn.to_local({kAuburn.to_geodetic(next.position).lat_deg, -85.488}));
  EXPECT_NEAR(west_m, 0.1068, 1e-3);
  EXPECT_LT(kAuburn.to_geodetic(next.position).lon_deg, -85.488);
}

}  // namespace
}  // namespace uavca
