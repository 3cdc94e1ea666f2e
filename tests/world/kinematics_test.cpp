// Kinematics properties over a fixed list of seeds: constant speed (the flown arc is exactly
// speed * dt), the turn per tick never above max_turn_rate * dt, turning toward the command.
#include "world/kinematics.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/angle.hpp"
#include "core/rng.hpp"

namespace uavca {
namespace {

// The chord of an arc of length L flown at constant turn rate omega over dt:
// 2 (v / |omega|) sin(|omega| dt / 2), L = v dt for omega = 0.
double arc_chord(double speed, double omega, double dt) {
  if (std::abs(omega) < 1e-12) return speed * dt;
  return 2.0 * (speed / std::abs(omega)) * std::sin(std::abs(omega) * dt / 2.0);
}

TEST(FlyTick, SpeedConstantAndTurnRateBoundedOverSeeds) {
  int turning_ticks = 0, saturated_ticks = 0;
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    Rng rng(seed);
    // The thesis UAV for the first seeds, then random specs and ticks.
    UavSpec spec;
    double dt = 0.1;
    if (seed > 10) {
      spec.speed_mps = rng.uniform(1.0, 50.0);
      spec.max_turn_rate_rad_s = deg_to_rad(rng.uniform(5.0, 90.0));
      dt = rng.uniform(0.01, 1.0);
    }
    Pose pose{{250.0, 250.0}, rng.uniform(0.0, 2.0 * kPi)};
    const double max_turn = spec.max_turn_rate_rad_s * dt;
    for (int i = 0; i < 200; ++i) {
      // Mostly random headings; sometimes a command within one tick's reach.
      const double command = (i % 5 == 0) ? pose.heading_rad + rng.uniform(-max_turn, max_turn)
                                          : rng.uniform(-10.0, 10.0);
      const FlownTick t = fly_tick(pose, spec, command, dt);
      const Vec2 delta = t.pose.position - pose.position;
      const double chord = norm(delta);
      const double turn = wrap_pi(t.pose.heading_rad - pose.heading_rad);
      const double error = wrap_pi(command - pose.heading_rad);
      SCOPED_TRACE(testing::Message() << "seed " << seed << " tick " << i);

      // Turn: never above the limit, toward the command, and the whole way if within reach.
      ASSERT_LE(std::abs(turn), max_turn + 1e-9);
      ASSERT_LE(std::abs(t.turn_rate_rad_s), spec.max_turn_rate_rad_s + 1e-12);
      ASSERT_NEAR(t.turn_rate_rad_s * dt, turn, 1e-9);
      if (std::abs(error) <= max_turn) {
        ASSERT_NEAR(wrap_pi(t.pose.heading_rad - command), 0.0, 1e-9);
      } else {
        ASSERT_NEAR(std::abs(turn), max_turn, 1e-9);
        ASSERT_GT(turn * error, 0.0);  // the short way round
        ++saturated_ticks;
      }
      if (std::abs(turn) > 1e-6) ++turning_ticks;

      // Distance: the exact arc of length speed * dt, so the chord is that of the arc.
      ASSERT_NEAR(chord, arc_chord(spec.speed_mps, t.turn_rate_rad_s, dt),
                  1e-9 * spec.speed_mps * dt);
      ASSERT_LE(chord, spec.speed_mps * dt * (1.0 + 1e-12));
      ASSERT_GE(chord, spec.speed_mps * dt * std::cos(max_turn / 2.0) * (1.0 - 1e-12));
      // The chord of a circular arc points along the mean heading.
      ASSERT_NEAR(wrap_pi(heading_of(delta) - (pose.heading_rad + turn / 2.0)), 0.0, 1e-7);

      ASSERT_GE(t.pose.heading_rad, 0.0);
      ASSERT_LT(t.pose.heading_rad, 2.0 * kPi);
      // Keep the UAV near the middle so that positions stay well conditioned.
      pose = t.pose;
      if (norm(pose.position - Vec2{250.0, 250.0}) > 200.0) pose.position = {250.0, 250.0};
    }
  }
  // The property was exercised, not vacuous.
  EXPECT_GT(turning_ticks, 5000);
  EXPECT_GT(saturated_ticks, 3000);
}

TEST(FlyTick, StraightAheadWhenCommandEqualsHeading) {
  const UavSpec spec;
  const FlownTick t = fly_tick({{100.0, 100.0}, 0.5 * kPi}, spec, 0.5 * kPi, 0.1);
  EXPECT_NEAR(t.pose.position.x, 100.5, 1e-12);
  EXPECT_NEAR(t.pose.position.y, 100.0, 1e-12);
  EXPECT_NEAR(t.pose.heading_rad, 0.5 * kPi, 1e-12);
  EXPECT_EQ(t.turn_rate_rad_s, 0.0);
}

TEST(FlyTick, FullTurnRateTowardsARightTurnCommand) {
  // Heading north, command east: a right (clockwise) turn at the full 22 deg/s.
  const UavSpec spec;
  const FlownTick t = fly_tick({{0.0, 0.0}, 0.0}, spec, 0.5 * kPi, 0.1);
  EXPECT_NEAR(t.turn_rate_rad_s, deg_to_rad(22.0), 1e-12);
  EXPECT_NEAR(t.pose.heading_rad, deg_to_rad(2.2), 1e-12);
  EXPECT_GT(t.pose.position.x, 0.0);  // drifts east, to the right
  // Heading north, command west: a left turn, heading wraps below 2 pi.
  const FlownTick l = fly_tick({{0.0, 0.0}, 0.0}, spec, 1.5 * kPi, 0.1);
  EXPECT_NEAR(l.turn_rate_rad_s, -deg_to_rad(22.0), 1e-12);
  EXPECT_NEAR(l.pose.heading_rad, 2.0 * kPi - deg_to_rad(2.2), 1e-12);
  EXPECT_LT(l.pose.position.x, 0.0);
}

TEST(FlyTick, CirclesAtTheTurnRadius) {
  // Always commanding a hard right: the UAV flies a circle of radius v / omega.
  const UavSpec spec;
  Pose pose{{0.0, 0.0}, 0.0};
  const Vec2 centre{spec.turn_radius_m(), 0.0};  // to the right of a north-bound UAV
  for (int i = 0; i < 300; ++i) {
    pose = fly_tick(pose, spec, pose.heading_rad + 1.0, 0.1).pose;
    ASSERT_NEAR(distance(pose.position, centre), spec.turn_radius_m(), 1e-9) << i;
  }
}

TEST(FlyTick, NearlyStraightTicksKeepTheSpeed) {
  // Guidance that has converged asks for turns of a few ulps to micro-radians every tick; the
  // arc flown must still be speed * dt long (no cancellation in the arc formula).
  const UavSpec spec;
  for (const double h0 : {0.3, 1.0, 2.0, 4.0}) {
    for (const double error : {1e-13, 1e-12, 3e-12, 1e-11, 1e-10, 1e-9, 1e-8, 1e-7, 1e-6, 1e-4}) {
      for (const double sign : {1.0, -1.0}) {
        const Pose from{{250.0, 250.0}, h0};
        const FlownTick t = fly_tick(from, spec, h0 + sign * error, 0.1);
        const double chord = norm(t.pose.position - from.position);
        EXPECT_NEAR(chord, spec.speed_mps * 0.1, 1e-9 * spec.speed_mps * 0.1)
            << "h0 " << h0 << " error " << sign * error;
      }
    }
  }
}

}  // namespace
}  // namespace uavca
