// When a waypoint counts as reached (SPEC 1): within the acceptance radius, or once passed.
#include "world/mission.hpp"

#include <gtest/gtest.h>

#include "core/angle.hpp"
#include "world/uav.hpp"

namespace uavca {
namespace {

TEST(WaypointReached, Table) {
  const Vec2 from{0.0, 0.0};
  const Vec2 wp{100.0, 0.0};
  struct Case {
    Vec2 position;
    bool reached;
    const char* why;
  };
  const Case cases[] = {
      {{95.0, 0.0}, true, "within the radius"},
      {{90.0, 0.0}, true, "exactly on the radius"},
      {{100.0, 9.99}, true, "within the radius, beside the waypoint"},
      {{89.99, 0.0}, false, "just outside the radius, before the line"},
      {{91.0, 5.0}, false, "outside the radius (10.3 m), before the line"},
      {{50.0, 0.0}, false, "half way"},
      {{99.0, 40.0}, false, "abeam but before the perpendicular line"},
      {{100.0, 40.0}, true, "on the perpendicular line"},
      {{100.5, 30.0}, true, "passed the perpendicular line, far to the side"},
      {{130.0, -60.0}, true, "well past"},
      {{-50.0, 0.0}, false, "behind the leg's start"},
  };
  for (const auto& c : cases) {
    EXPECT_EQ(waypoint_reached(c.position, from, wp, 10.0), c.reached) << c.why;
  }
}

TEST(WaypointReached, DiagonalLegAndDegenerateLeg) {
  // Leg toward the north-east: the perpendicular line through (100, 100) is x + y = 200.
  EXPECT_FALSE(waypoint_reached({130.0, 69.0}, {0.0, 0.0}, {100.0, 100.0}, 10.0));
  EXPECT_TRUE(waypoint_reached({130.0, 71.0}, {0.0, 0.0}, {100.0, 100.0}, 10.0));
  // A waypoint on top of the previous one is reached at once.
  EXPECT_TRUE(waypoint_reached({300.0, 300.0}, {50.0, 50.0}, {50.0, 50.0}, 10.0));
}

TEST(UavMission, InitialHeadingPointsAtTheFirstWaypointWhenLeftOut) {
  UavMission m;
  m.start = {100.0, 250.0};
  m.waypoints = {{400.0, 250.0}, {400.0, 400.0}};
  EXPECT_NEAR(m.initial_heading_rad(), 0.5 * kPi, 1e-12);
  m.start = {100.0, 100.0};
  m.waypoints = {{200.0, 200.0}};
  EXPECT_NEAR(m.initial_heading_rad(), 0.25 * kPi, 1e-12);
  m.heading_rad = 1.0;
  EXPECT_EQ(m.initial_heading_rad(), 1.0);
}

TEST(UavMission, StraightLengthSumsTheLegs) {
  UavMission m;
  m.start = {100.0, 250.0};
  m.waypoints = {{400.0, 250.0}, {400.0, 400.0}, {0.0, 100.0}};
  EXPECT_NEAR(m.straight_length_m(), 300.0 + 150.0 + 500.0, 1e-9);
}

}  // namespace
}  // namespace uavca
