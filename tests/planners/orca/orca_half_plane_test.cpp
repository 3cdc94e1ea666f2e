// ORCA half-planes on the textbook cases of van den Berg et al. 2011
// (doi:10.1007/978-3-642-19457-3_1): a head-on pair sent to the right leg of its velocity obstacle,
// each taking half; a pair already overlapping pushed out within one decision step; a far pair left
// unbound.
#include "planners/orca/orca_half_plane.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/angle.hpp"
#include "planners/orca/orca_test_support.hpp"

namespace uavca {
namespace {

using orca_test::expect_near;

constexpr double kTau_s = 20.0;
constexpr double kStep_s = 1.0;
constexpr double kR_m = 20.0;  // combined radius

TEST(OrcaHalfPlane, HeadOnPairGoesToTheRightLegEachTakingHalf) {
  // Own eastbound at 5 m/s, the intruder 100 m east, westbound: the relative velocity (10, 0)
  // lies on the cone's axis, inside it. The nearest boundary is a leg, |v| sin(alpha) away
  // with sin(alpha) = R / |x| = 0.2; the pair passes on the right (own goes south).
  const OrcaPair pair{{100.0, 0.0}, {5.0, 0.0}, {-5.0, 0.0}, kR_m};
  const HalfPlane h = orca_half_plane(pair, kTau_s, kStep_s, 0.5);
  const double sin_a = 0.2, cos_a = std::sqrt(1.0 - sin_a * sin_a);
  EXPECT_NEAR(norm(h.direction), 1.0, 1e-12);
  expect_near(h.inward(), {-sin_a, -cos_a});
  // u = 2 m/s along the normal; own takes half of it.
  expect_near(h.point_mps, Vec2{5.0, 0.0} + h.inward() * 1.0);
  EXPECT_NEAR(h.violation_mps({5.0, 0.0}), 1.0, 1e-9);
  EXPECT_LT(h.violation_mps(heading_unit(deg_to_rad(120.0)) * 5.0), 0.0);  // south of east: ok

  // The intruder's own half-plane is the mirror image: its normal is the opposite one, so
  // the two halves add up to the whole change u of the relative velocity.
  const OrcaPair mirrored{{-100.0, 0.0}, {-5.0, 0.0}, {5.0, 0.0}, kR_m};
  const HalfPlane g = orca_half_plane(mirrored, kTau_s, kStep_s, 0.5);
  expect_near(g.inward(), -h.inward());
  const Vec2 relative_after = h.point_mps - g.point_mps;  // both on their lines
  // ... on the leg of the velocity obstacle: at the half-angle from the axis.
  EXPECT_NEAR(std::abs(cross(pair.relative_position_m, relative_after)) /
                  (norm(pair.relative_position_m) * norm(relative_after)),
              sin_a, 1e-9);
}

TEST(OrcaHalfPlane, NonCooperativeIntruderLeavesTheWholeChangeToOwn) {
  const OrcaPair pair{{100.0, 0.0}, {5.0, 0.0}, {-5.0, 0.0}, kR_m};
  const HalfPlane half = orca_half_plane(pair, kTau_s, kStep_s, 0.5);
  const HalfPlane whole = orca_half_plane(pair, kTau_s, kStep_s, 1.0);
  expect_near(whole.direction, half.direction);
  EXPECT_NEAR(whole.violation_mps(pair.own_velocity_mps), 2.0, 1e-9);
  EXPECT_NEAR(half.violation_mps(pair.own_velocity_mps), 1.0, 1e-9);
}

TEST(OrcaHalfPlane, OverlappingPairLeavesTheCutOffCircleOfOneStep) {
  // 10 m apart, closer than the combined radius; own at 5 m/s toward a still intruder.
  const OrcaPair pair{{10.0, 0.0}, {5.0, 0.0}, {0.0, 0.0}, kR_m};
  const HalfPlane h = orca_half_plane(pair, kTau_s, kStep_s, 0.5);
  expect_near(h.inward(), {-1.0, 0.0});  // straight away from the intruder
  // u takes the relative velocity (5, 0) onto the circle of centre x / step, radius R / step:
  // to (-10, 0); own takes half, so its line is at v.x = 5 - 7.5.
  expect_near(h.point_mps, {-2.5, 0.0});
  const Vec2 relative_after = pair.own_velocity_mps + (h.point_mps - pair.own_velocity_mps) * 2.0;
  EXPECT_NEAR(norm(relative_after - pair.relative_position_m / kStep_s), kR_m / kStep_s, 1e-9);
  // The relative velocity on the cut-off circle's centre (the pair meets in exactly a step):
  // still a way out, straight away.
  const OrcaPair centred{{10.0, 0.0}, {10.0, 0.0}, {0.0, 0.0}, kR_m};
  const HalfPlane c = orca_half_plane(centred, kTau_s, kStep_s, 0.5);
  expect_near(c.inward(), {-1.0, 0.0});
  EXPECT_TRUE(std::isfinite(c.point_mps.x) && std::isfinite(c.point_mps.y));
}

TEST(OrcaHalfPlane, FarPairGivesANonBindingPlane) {
  // Head-on but 1000 m apart: a collision lies 100 s away, far beyond tau. The relative
  // velocity is nearest the cut-off circle, which is far from it, and every velocity the UAV
  // can fly satisfies the plane.
  const OrcaPair pair{{1000.0, 0.0}, {5.0, 0.0}, {-5.0, 0.0}, kR_m};
  const HalfPlane h = orca_half_plane(pair, kTau_s, kStep_s, 0.5);
  expect_near(h.inward(), {-1.0, 0.0});
  // |w| = |v - x / tau| = 40, the circle's radius R / tau = 1: u = 39 m/s, own takes 19.5.
  EXPECT_NEAR(h.violation_mps(pair.own_velocity_mps), -19.5, 1e-9);
  for (int deg = 0; deg < 360; deg += 5) {
    EXPECT_LT(h.violation_mps(heading_unit(deg_to_rad(deg)) * 5.0), 0.0) << deg;
  }
  // Flying alongside 150 m apart: no relative motion, nothing to avoid either.
  const OrcaPair alongside{{0.0, 150.0}, {5.0, 0.0}, {5.0, 0.0}, kR_m};
  const HalfPlane a = orca_half_plane(alongside, kTau_s, kStep_s, 0.5);
  EXPECT_LT(a.violation_mps(alongside.own_velocity_mps), 0.0);
}

TEST(OrcaHalfPlane, CrossingPairIsSentToTheNearerLeg) {
  // The intruder ahead and to the left, southbound, crossing own's path 2 s before own gets
  // there (closest approach 7 m): the relative velocity points left of the intruder's centre,
  // so the nearer way out is the left leg, and own is asked to turn left, behind the intruder,
  // not right across its path.
  const OrcaPair pair{{50.0, 40.0}, {5.0, 0.0}, {0.0, -5.0}, kR_m};
  const HalfPlane h = orca_half_plane(pair, kTau_s, kStep_s, 0.5);
  EXPECT_GT(h.violation_mps(pair.own_velocity_mps), 0.0);  // on a collision course
  EXPECT_GT(h.inward().y, 0.0);                            // a change to the north
  EXPECT_LT(h.violation_mps(heading_unit(deg_to_rad(45.0)) * 5.0), 0.0);
}

}  // namespace
}  // namespace uavca
