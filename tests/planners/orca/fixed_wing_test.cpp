// The fixed-wing projection: the heading is always one the UAV can reach in a step (its speed
// is its own by construction); a flyable LP velocity is kept; one outside the reachable arc
// gives the arc's nearer end; when that end breaks a half-plane the feasible heading nearest
// the LP velocity is taken; with no feasible heading, the least maximum violation. Checked on
// hand-made cases and against dense sampling of the arc over fixed seeds.
#include "planners/orca/fixed_wing.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "core/angle.hpp"
#include "core/rng.hpp"
#include "planners/orca/orca_test_support.hpp"

namespace uavca {
namespace {

using orca_test::at_most;
using orca_test::kSpeed;

const double kMaxTurn = deg_to_rad(22.0);  // the thesis's 22 deg/s over a 1 s step

double turn_of(double heading, const FlyableArc& arc) { return wrap_pi(heading - arc.heading_rad); }

TEST(FixedWingProjection, FlyableLpVelocityIsKept) {
  FixedWingProjection p;
  const FlyableArc arc{kSpeed, deg_to_rad(90.0), kMaxTurn};
  const Vec2 lp = heading_unit(deg_to_rad(100.0)) * kSpeed;
  const std::vector<HalfPlane> slack{at_most({-1.0, 0.0}, 4.9)};  // west speed up to 4.9
  EXPECT_NEAR(p.heading(slack, arc, lp), deg_to_rad(100.0), 1e-12);
  EXPECT_NEAR(p.heading({}, arc, lp), deg_to_rad(100.0), 1e-12);
  // A slower LP velocity in a reachable direction keeps its direction at the UAV's speed.
  EXPECT_NEAR(p.heading({}, arc, lp * 0.3), deg_to_rad(100.0), 1e-12);
}

TEST(FixedWingProjection, OutsideTheArcTakesItsNearerEnd) {
  FixedWingProjection p;
  const FlyableArc arc{kSpeed, 0.0, kMaxTurn};                                    // north
  EXPECT_NEAR(turn_of(p.heading({}, arc, {5.0, 0.0}), arc), kMaxTurn, 1e-12);     // east
  EXPECT_NEAR(turn_of(p.heading({}, arc, {-5.0, -1.0}), arc), -kMaxTurn, 1e-12);  // back left
  // No heading in the LP velocity: the current heading.
  EXPECT_NEAR(turn_of(p.heading({}, arc, {0.0, 0.0}), arc), 0.0, 1e-12);
}

TEST(FixedWingProjection, NearestFeasibleHeadingWhenTheNearestReachableBreaksAPlane) {
  FixedWingProjection p;
  const FlyableArc arc{kSpeed, 0.0, kMaxTurn};
  // East speed at most 5 sin(10 deg): headings up to 10 deg east of north. The LP asks for
  // east; 22 deg breaks the plane; the feasible heading nearest east is 10 deg.
  const std::vector<HalfPlane> planes{at_most({1.0, 0.0}, kSpeed * std::sin(deg_to_rad(10.0)))};
  EXPECT_NEAR(p.heading(planes, arc, {5.0, 0.0}), deg_to_rad(10.0), 1e-9);
  // An LP velocity inside the disc (slower) on a line that its heading at full speed breaks:
  // east speed at most 1 m/s allows headings up to asin(1 / 5) = 11.5 deg.
  const std::vector<HalfPlane> slow{at_most({1.0, 0.0}, 1.0)};
  EXPECT_NEAR(p.heading(slow, arc, {1.0, 0.5}), std::asin(0.2), 1e-9);
}

TEST(FixedWingProjection, NoFeasibleHeadingMinimisesTheMaximumViolation) {
  FixedWingProjection p;
  const FlyableArc arc{kSpeed, 0.0, kMaxTurn};
  // North speed at most 1 m/s: the arc only reaches 5 cos(22 deg) = 4.64 at best.
  const std::vector<HalfPlane> planes{at_most({0.0, 1.0}, 1.0)};
  EXPECT_NEAR(std::abs(turn_of(p.heading(planes, arc, {0.0, 5.0}), arc)), kMaxTurn, 1e-9);
  // Two planes pulling apart: north-east speed and north-west speed both at most 1: the least
  // worst is straight north, both violated alike.
  const std::vector<HalfPlane> both{at_most(heading_unit(deg_to_rad(30.0)), 1.0),
                                    at_most(heading_unit(deg_to_rad(-30.0)), 1.0)};
  EXPECT_NEAR(turn_of(p.heading(both, arc, {3.0, 4.0}), arc), 0.0, 1e-9);
}

// Dense sampling of the arc: the nearest feasible sample's miss angle, and the least maximum
// violation of any sample.
struct Samples {
  double nearest_feasible_miss = std::numeric_limits<double>::infinity();
  double least_violation = std::numeric_limits<double>::infinity();
};
Samples sample_arc(const std::vector<HalfPlane>& planes, const FlyableArc& arc, double target) {
  Samples s;
  constexpr int kCount = 20000;
  for (int k = 0; k <= kCount; ++k) {
    const double turn = -arc.max_turn_rad + 2.0 * arc.max_turn_rad * k / kCount;
    const double h = arc.heading_rad + turn;
    const double v = max_violation_mps(planes, heading_unit(h) * arc.speed_mps);
    s.least_violation = std::min(s.least_violation, v);
    if (v <= 0.0) {
      s.nearest_feasible_miss = std::min(s.nearest_feasible_miss, std::abs(wrap_pi(h - target)));
    }
  }
  return s;
}

TEST(FixedWingProjection, BestOnTheArcOverSeeds) {
  FixedWingProjection p;
  int rule2 = 0, rule3 = 0;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    Rng rng(seed);
    const FlyableArc arc{kSpeed, rng.uniform(0.0, 2.0 * kPi), rng.uniform(0.05, 1.2)};
    std::vector<HalfPlane> planes;
    const int count = 1 + int(seed % 6);
    for (int i = 0; i < count; ++i) {
      planes.push_back(at_most(heading_unit(rng.uniform(0.0, 2.0 * kPi)), rng.uniform(-5.0, 5.0)));
    }
    const Vec2 lp = heading_unit(rng.uniform(0.0, 2.0 * kPi)) * rng.uniform(0.0, kSpeed);
    const double h = p.heading(planes, arc, lp);
    // Always flyable: within the turn of one step.
    ASSERT_LE(std::abs(turn_of(h, arc)), arc.max_turn_rad + 1e-12) << seed;
    ASSERT_GE(h, 0.0);
    ASSERT_LT(h, 2.0 * kPi);
    const double target = heading_of(lp);
    const Samples s = sample_arc(planes, arc, target);
    const double v = max_violation_mps(planes, heading_unit(h) * kSpeed);
    if (s.nearest_feasible_miss < std::numeric_limits<double>::infinity()) {
      // Feasible, and no feasible sample nearer the LP velocity.
      EXPECT_LE(v, 1e-9) << seed;
      EXPECT_LE(std::abs(wrap_pi(h - target)), s.nearest_feasible_miss + 1e-9) << seed;
      if (v > -1e-9) ++rule2;
    } else {
      // No sample is feasible: no sample is less violated.
      EXPECT_LE(v, s.least_violation + 1e-9) << seed;
      ++rule3;
    }
  }
  EXPECT_GT(rule2, 10);
  EXPECT_GT(rule3, 10);
}

}  // namespace
}  // namespace uavca
