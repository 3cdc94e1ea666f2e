// The rules of the air as duties (planners/astar/right_of_way.hpp), each case drawn by hand:
// headings clockwise from north, x east, y north.
#include "planners/astar/right_of_way.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/angle.hpp"

namespace uavca {
namespace {

Track flying(Vec2 at, double heading_deg, double speed_mps) {
  return {at, heading_unit(deg_to_rad(heading_deg)) * speed_mps};
}

// The own UAV at the origin, east-bound at 5 m/s.
Duty toward(const Track& intruder) {
  return duty_toward({{0.0, 0.0}, deg_to_rad(90.0)}, {5.0, 0.0}, intruder, deg_to_rad(10.0));
}

TEST(RightOfWay, HeadOnBothGiveWay) {
  EXPECT_EQ(toward(flying({200.0, 0.0}, 270.0, 5.0)), Duty::kGiveWay);
  EXPECT_EQ(toward(flying({200.0, 20.0}, 260.0, 5.0)), Duty::kGiveWay);  // within 20 degrees
}

TEST(RightOfWay, ConvergingTheOneWithTheOtherOnItsRightGivesWay) {
  // From the right (south-east), north-bound: give way. From the left, south-bound: stand on.
  EXPECT_EQ(toward(flying({100.0, -100.0}, 0.0, 5.0)), Duty::kGiveWay);
  EXPECT_EQ(toward(flying({100.0, 100.0}, 180.0, 5.0)), Duty::kStandOn);
}

TEST(RightOfWay, TheOvertakerGivesWayAndTheOvertakenStandsOn) {
  // A slower UAV 100 m ahead on the same track: this one overtakes it.
  EXPECT_EQ(toward(flying({100.0, 0.0}, 90.0, 3.0)), Duty::kGiveWay);
  // A faster one 100 m behind, 30 degrees off the tail: it overtakes this one.
  EXPECT_EQ(toward(flying({-86.6, -50.0}, 60.0, 9.0)), Duty::kStandOn);
}

TEST(RightOfWay, APairThatIsNotClosingOwesNothing) {
  EXPECT_EQ(toward(flying({-100.0, 0.0}, 270.0, 5.0)), Duty::kNone);  // behind, flying away
  EXPECT_EQ(toward(flying({0.0, 100.0}, 90.0, 5.0)), Duty::kNone);    // abreast, same velocity
}

TEST(RightOfWay, NearASectorBoundaryGiveWay) {
  // Dead ahead but 5 degrees to the left, crossing: the margin makes it give way, never stand on.
  const Vec2 at{100.0 * std::cos(deg_to_rad(5.0)), 100.0 * std::sin(deg_to_rad(5.0))};
  EXPECT_EQ(toward(flying(at, 200.0, 5.0)), Duty::kGiveWay);
}

// The wrong way round: an intruder fixed at the origin, this UAV 100 m south of it.
TEST(RightOfWay, WrongWayRoundIsTheClockwiseArcAboutTheIntruder) {
  const Vec2 intruder{0.0, 0.0};
  // Flying east, south of it: the intruder is on the left, anticlockwise: nothing.
  EXPECT_DOUBLE_EQ(wrong_way_round_m({0.0, -100.0}, {5.0, -100.0}, intruder, intruder, 1000.0),
                   0.0);
  // Flying west, south of it: clockwise, atan(5/100) rad at a mean of ~100.06 m.
  const double arc = std::atan2(5.0, 100.0) * 0.5 * (100.0 + std::hypot(5.0, 100.0));
  EXPECT_NEAR(wrong_way_round_m({0.0, -100.0}, {-5.0, -100.0}, intruder, intruder, 1000.0), arc,
              1e-12);
  // Out of range: nothing.
  EXPECT_DOUBLE_EQ(wrong_way_round_m({0.0, -100.0}, {-5.0, -100.0}, intruder, intruder, 50.0), 0.0);
  // The intruder moving: what counts is the motion relative to it. Both flying west at 5 m/s:
  // no relative motion, nothing swept.
  EXPECT_DOUBLE_EQ(wrong_way_round_m({0.0, -100.0}, {-5.0, -100.0}, intruder, {-5.0, 0.0}, 1000.0),
                   0.0);
}

}  // namespace
}  // namespace uavca
