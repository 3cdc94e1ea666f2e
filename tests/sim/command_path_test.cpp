// How the guidance flies a velocity policy's command (command_path), against geometry worked out
// by hand: a heading is a point at every decision step along it, a turn is the circle the UAV
// flies at that rate, and every path ends at the goal; and the kinematics, pursuing the path of
// a turn, fly that circle.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/angle.hpp"
#include "sim/autopilot.hpp"
#include "sim/guidance.hpp"
#include "world/mission.hpp"

namespace uavca {
namespace {

constexpr double kSpeed = 5.0;
constexpr double kStep = 1.0;
const Vec2 kGoal{400.0, 400.0};

void expect_near(Vec2 a, Vec2 b, double tol, const char* what) {
  EXPECT_NEAR(a.x, b.x, tol) << what;
  EXPECT_NEAR(a.y, b.y, tol) << what;
}

TEST(CommandPath, ToTheGoalIsTheGoalAlone) {
  const Pose own{{100.0, 100.0}, 0.0};
  EXPECT_EQ(command_path(VelocityCommand::to_goal(), own, kSpeed, kStep, kGoal),
            std::vector<Vec2>{kGoal});
}

TEST(CommandPath, AHeadingIsAPointEveryStepAlongIt) {
  // East for three 1 s steps at 5 m/s, from a UAV heading north: 5, 10 and 15 m east.
  const Pose own{{100.0, 100.0}, 0.0};
  const auto path =
      command_path(VelocityCommand::heading(deg_to_rad(90.0), 3.0), own, kSpeed, kStep, kGoal);
  ASSERT_EQ(path.size(), 4u);
  expect_near(path[0], {105.0, 100.0}, 1e-12, "5 m");
  expect_near(path[1], {110.0, 100.0}, 1e-12, "10 m");
  expect_near(path[2], {115.0, 100.0}, 1e-12, "15 m");
  EXPECT_EQ(path[3], kGoal);
  // Two steps of 0.5 s: 2.5 and 5 m.
  const auto half =
      command_path(VelocityCommand::heading(deg_to_rad(90.0), 1.0), own, kSpeed, 0.5, kGoal);
  ASSERT_EQ(half.size(), 3u);
  expect_near(half[1], {105.0, 100.0}, 1e-12, "two half steps");
}

TEST(CommandPath, ATurnIsTheCircleFlownAtItsRate) {
  // A quarter turn to the right in 1 s (90 deg/s) from heading north at 5 m/s: a circle of
  // radius R = 5 / (pi / 2) about (100 + R, 100); half way round (45 deg) the UAV is at
  // (100 + R - R cos 45, 100 + R sin 45), at the end at (100 + R, 100 + R), heading east.
  const Pose own{{100.0, 100.0}, 0.0};
  const double r = kSpeed / (0.5 * kPi);
  const auto path = command_path(VelocityCommand::turn(0.5 * kPi, 1.0), own, kSpeed, kStep, kGoal);
  ASSERT_EQ(path.size(), 3u);  // two chords a step, then the goal
  expect_near(path[0], {100.0 + r - r * std::cos(kPi / 4), 100.0 + r * std::sin(kPi / 4)}, 1e-9,
              "half way");
  expect_near(path[1], {100.0 + r, 100.0 + r}, 1e-9, "a quarter round");
  EXPECT_EQ(path[2], kGoal);
  // To the left, mirrored about the UAV's track.
  const auto left = command_path(VelocityCommand::turn(-0.5 * kPi, 1.0), own, kSpeed, kStep, kGoal);
  expect_near(left[1], {100.0 - r, 100.0 + r}, 1e-9, "a quarter round to the left");
  // Straight on (rate 0) for three steps: one chord, 15 m ahead.
  const auto straight = command_path(VelocityCommand::turn(0.0, 3.0), own, kSpeed, kStep, kGoal);
  ASSERT_EQ(straight.size(), 2u);
  expect_near(straight[0], {100.0, 115.0}, 1e-12, "straight on");
  // A turn of 1.2 s: three chords of 0.4 s (2.4 at two a step, rounded up).
  EXPECT_EQ(command_path(VelocityCommand::turn(0.3, 1.2), own, kSpeed, kStep, kGoal).size(), 4u);
}

TEST(CommandPath, TheKinematicsFlyATurnsPathAlongItsCircle) {
  // 22 deg/s to the right for 3 s, the UAV's own rate: pursued from the start, the flown
  // positions stay within a metre of the circle of radius 5 / (22 deg/s) = 13.0 m.
  UavMission m;
  m.id = "a";
  m.start = {250.0, 250.0};
  m.waypoints = {{250.0, 450.0}};
  m.spec.speed_mps = kSpeed;
  m.spec.max_turn_rate_rad_s = deg_to_rad(22.0);
  const SimParams sim;
  const Field field{500.0, 5.0};
  Autopilot a;
  a.pose = {m.start, 0.0};
  a.leg_from = m.start;
  std::vector<Vec2> path{m.start};
  for (const Vec2 p : command_path(VelocityCommand::turn(m.spec.max_turn_rate_rad_s, 3.0), a.pose,
                                   kSpeed, kStep, m.waypoints[0])) {
    path.push_back(p);
  }
  a.pursuit = PathPursuit(path);
  const double radius = m.spec.turn_radius_m();
  const Vec2 centre = m.start + Vec2{radius, 0.0};
  for (int k = 0; k < 20; ++k) {  // 2 s of 0.1 s ticks
    a.pose = a.fly(field, m, sim).pose;
    EXPECT_NEAR(distance(a.pose.position, centre), radius, 1.0) << "tick " << k;
  }
}

}  // namespace
}  // namespace uavca
