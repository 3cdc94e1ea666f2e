// When a waypoint counts as reached (SPEC 1): within the acceptance radius, or once passed
// within the pass bound.
#include "world/mission.hpp"

#include <gtest/gtest.h>

#include "core/angle.hpp"
#include "world/uav.hpp"

namespace uavca {
namespace {

// The thesis's UAV: acceptance radius 10 m, one turn radius (13 m) of pass bound.
constexpr double kRadius = 10.0;
constexpr double kBound = 13.0;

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
      {{99.0, 12.0}, false, "abeam within the bound but before the perpendicular line"},
      {{100.0, 12.0}, true, "on the perpendicular line, within the bound"},
      {{100.0, 13.0}, true, "on the perpendicular line, exactly on the bound"},
      {{100.0, 13.01}, false, "on the perpendicular line, just beyond the bound"},
      {{100.5, 30.0}, false, "passed the perpendicular line, far to the side"},
      {{100.5, -12.5}, true, "passed, within the bound on the other side"},
      {{130.0, -60.0}, false, "well past, far away"},
      {{-50.0, 0.0}, false, "behind the leg's start"},
  };
  for (const auto& c : cases) {
    EXPECT_EQ(waypoint_reached(c.position, from, wp, kRadius, kBound), c.reached) << c.why;
  }
}

TEST(WaypointReached, DiagonalLegAndDegenerateLeg) {
  // Leg toward the north-east: the perpendicular line through (100, 100) is x + y = 200.
  EXPECT_FALSE(waypoint_reached({108.0, 91.0}, {0.0, 0.0}, {100.0, 100.0}, kRadius, kBound));
  EXPECT_TRUE(waypoint_reached({109.0, 92.0}, {0.0, 0.0}, {100.0, 100.0}, kRadius, kBound));
  // Past the line by the same margin, but 42 m away.
  EXPECT_FALSE(waypoint_reached({130.0, 71.0}, {0.0, 0.0}, {100.0, 100.0}, kRadius, kBound));
  // A waypoint on top of the previous one counts within the bound, as the previous one did.
  EXPECT_TRUE(waypoint_reached({62.0, 50.0}, {50.0, 50.0}, {50.0, 50.0}, kRadius, kBound));
  EXPECT_FALSE(waypoint_reached({300.0, 300.0}, {50.0, 50.0}, {50.0, 50.0}, kRadius, kBound));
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
