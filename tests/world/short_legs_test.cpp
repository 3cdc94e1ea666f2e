// Legs shorter than the acceptance radius are found, counted from the start, and said once.
#include "world/short_legs.hpp"

#include <gtest/gtest.h>

namespace uavca {
namespace {

UavMission mission(const std::string& id, Vec2 start, std::vector<Vec2> waypoints) {
  UavMission m;
  m.id = id;
  m.start = start;
  m.waypoints = std::move(waypoints);
  return m;
}

TEST(ShortLegs, AWaypointOnItsStartOrNextToTheLastIsFound) {
  Scenario s{{500.0, 5.0}, {}};
  s.uavs.push_back(mission("long", {100, 100}, {{100, 300}, {300, 300}}));
  s.uavs.push_back(mission("home", {50, 50}, {{50, 50}, {250, 50}, {254, 53}}));  // 0 m, then 5 m
  const auto legs = short_legs(s, 10.0);
  ASSERT_EQ(legs.size(), 2u);
  EXPECT_EQ(legs[0].uav, "home");
  EXPECT_EQ(legs[0].waypoint, 1);
  EXPECT_EQ(legs[0].length_m, 0.0);
  EXPECT_EQ(legs[1].waypoint, 3);
  EXPECT_DOUBLE_EQ(legs[1].length_m, 5.0);
  EXPECT_TRUE(short_legs(s, 4.9).size() == 1);  // 5 m is outside a 4.9 m radius
  const std::string said = describe_short_legs(legs, 10.0);
  EXPECT_EQ(
      said.rfind("home's waypoint 1 is 0 m from the point before it, within the 10 m acceptance "
                 "radius",
                 0),
      0u)
      << said;
  EXPECT_NE(describe_short_legs(legs, 10.0).find("; 1 more such waypoint"), std::string::npos);
  EXPECT_EQ(describe_short_legs(std::vector<ShortLeg>{}, 10.0), "");
}

}  // namespace
}  // namespace uavca
