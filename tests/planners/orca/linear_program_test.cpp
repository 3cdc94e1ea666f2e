// ORCA's linear programs on textbook cases (the optimum inside the disc, on a line, on the
// speed circle, at a corner; infeasible constraints handed to the 3-D fallback), then against
// brute force over a fine grid of the disc for random constraint sets over fixed seeds.
#include "planners/orca/linear_program.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/angle.hpp"
#include "core/rng.hpp"
#include "planners/orca/fixed_wing.hpp"
#include "planners/orca/orca_test_support.hpp"

namespace uavca {
namespace {

using orca_test::at_most;
using orca_test::expect_near;
using orca_test::kSpeed;
TEST(HalfPlaneHelper, AtMostMeansWhatItSays) {
  const HalfPlane h = at_most({1.0, 0.0}, 2.0);  // v.x <= 2
  EXPECT_NEAR(h.violation_mps({3.0, 7.0}), 1.0, 1e-12);
  EXPECT_NEAR(h.violation_mps({0.0, -7.0}), -2.0, 1e-12);
}

TEST(VelocityLp, OptimumInsideIsThePreferredVelocity) {
  VelocityLp lp;
  const std::vector<HalfPlane> slack{at_most({1.0, 0.0}, 4.0)};
  const LpSolution s = lp.solve(slack, kSpeed, {2.0, 1.0});
  EXPECT_TRUE(s.feasible);
  expect_near(s.velocity_mps, {2.0, 1.0});
  expect_near(lp.solve({}, kSpeed, {0.0, 0.0}).velocity_mps, {0.0, 0.0});
}

TEST(VelocityLp, OptimumOnALine) {
  VelocityLp lp;
  const std::vector<HalfPlane> planes{at_most({1.0, 0.0}, 2.0)};
  const LpSolution s = lp.solve(planes, kSpeed, {4.0, 1.0});
  EXPECT_TRUE(s.feasible);
  expect_near(s.velocity_mps, {2.0, 1.0});  // the projection onto x = 2
}

TEST(VelocityLp, OptimumOnTheSpeedCircle) {
  VelocityLp lp;
  // Preferred too fast: scaled back onto the circle.
  expect_near(lp.solve({}, kSpeed, {10.0, 0.0}).velocity_mps, {5.0, 0.0});
  // ... and with a line across: where the line meets the circle, nearest the preferred.
  const std::vector<HalfPlane> north{at_most({0.0, -1.0}, -3.0)};  // v.y >= 3
  const LpSolution s = lp.solve(north, kSpeed, {10.0, 0.0});
  EXPECT_TRUE(s.feasible);
  expect_near(s.velocity_mps, {4.0, 3.0});
}

TEST(VelocityLp, OptimumAtACorner) {
  VelocityLp lp;
  const std::vector<HalfPlane> planes{at_most({1.0, 0.0}, 1.0), at_most({0.0, 1.0}, 1.0)};
  expect_near(lp.solve(planes, kSpeed, {3.0, 3.0}).velocity_mps, {1.0, 1.0});
}

TEST(VelocityLp, InfeasibleFallsBackToTheLeastMaximumViolation) {
  VelocityLp lp;
  // v.x >= 3 and v.x <= -3: no velocity satisfies both; the least worst is x = 0, 3 m/s off.
  const std::vector<HalfPlane> planes{at_most({-1.0, 0.0}, -3.0), at_most({1.0, 0.0}, -3.0)};
  const LpSolution s = lp.solve(planes, kSpeed, {4.0, 0.0});
  EXPECT_FALSE(s.feasible);
  EXPECT_NEAR(s.velocity_mps.x, 0.0, 1e-9);
  EXPECT_NEAR(max_violation_mps(planes, s.velocity_mps), 3.0, 1e-9);
  EXPECT_LE(norm(s.velocity_mps), kSpeed + 1e-9);
  // Three lines boxing out the disc: the optimum is the centre of their inscribed triangle's
  // incircle, all three violated equally.
  std::vector<HalfPlane> three;
  for (const double deg : {0.0, 120.0, 240.0}) {
    three.push_back(at_most(-heading_unit(deg_to_rad(deg)), -6.0));  // unit(h) . v >= 6
  }
  const LpSolution t = lp.solve(three, kSpeed, {1.0, 1.0});
  EXPECT_FALSE(t.feasible);
  expect_near(t.velocity_mps, {0.0, 0.0}, 1e-9);
  EXPECT_NEAR(max_violation_mps(three, t.velocity_mps), 6.0, 1e-9);
}

// The least maximum violation over a grid of the disc (every grid point is a candidate, so
// the exact optimum is no worse), and the grid's spacing.
struct Grid {
  double best_violation = std::numeric_limits<double>::infinity();
  double best_feasible_distance = std::numeric_limits<double>::infinity();
};
Grid brute_force(const std::vector<HalfPlane>& planes, Vec2 preferred, double spacing) {
  Grid g;
  for (double x = -kSpeed; x <= kSpeed; x += spacing) {
    for (double y = -kSpeed; y <= kSpeed; y += spacing) {
      const Vec2 v{x, y};
      if (norm(v) > kSpeed) continue;
      const double worst = max_violation_mps(planes, v);
      g.best_violation = std::min(g.best_violation, worst);
      if (worst <= 0.0)
        g.best_feasible_distance = std::min(g.best_feasible_distance, norm(v - preferred));
    }
  }
  return g;
}

std::vector<HalfPlane> random_planes(Rng& rng, int count) {
  std::vector<HalfPlane> planes;
  for (int i = 0; i < count; ++i) {
    const Vec2 n = heading_unit(rng.uniform(0.0, 2.0 * kPi));
    planes.push_back(at_most(n, rng.uniform(-4.0, 4.0)));
  }
  return planes;
}

TEST(VelocityLp, AgreesWithBruteForceOverSeeds) {
  constexpr double kSpacing = 0.02;
  VelocityLp lp;
  int feasible = 0, infeasible = 0;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    Rng rng(seed);
    const std::vector<HalfPlane> planes = random_planes(rng, 2 + int(seed % 9));
    const Vec2 preferred = heading_unit(rng.uniform(0.0, 2.0 * kPi)) * kSpeed;
    const LpSolution s = lp.solve(planes, kSpeed, preferred);
    const Grid g = brute_force(planes, preferred, kSpacing);
    EXPECT_LE(norm(s.velocity_mps), kSpeed + 1e-9) << seed;
    const double worst = max_violation_mps(planes, s.velocity_mps);
    if (s.feasible) {
      ++feasible;
      EXPECT_LE(worst, 1e-9) << seed;
      // No grid point that satisfies everything is nearer the preferred velocity.
      EXPECT_LE(norm(s.velocity_mps - preferred), g.best_feasible_distance + 1e-9) << seed;
    } else {
      ++infeasible;
      EXPECT_GT(g.best_violation, 0.0) << seed;  // brute force finds nothing feasible either
      // The exact optimum: no worse than any grid point, and within the grid's reach of it.
      EXPECT_LE(worst, g.best_violation + 1e-9) << seed;
      EXPECT_GE(worst, g.best_violation - kSpacing * 1.5) << seed;
    }
  }
  // The seeds exercise both programs.
  EXPECT_GT(feasible, 10);
  EXPECT_GT(infeasible, 10);
}

TEST(SolveLp2, MaximisesAlongADirection) {
  const std::vector<HalfPlane> planes{at_most({1.0, 0.0}, 1.0)};
  const Lp2Result r = solve_lp2(planes, kSpeed, {1.0, 0.0}, true);
  EXPECT_EQ(r.failed_at, planes.size());
  EXPECT_NEAR(r.velocity_mps.x, 1.0, 1e-9);
  EXPECT_NEAR(norm(r.velocity_mps), kSpeed, 1e-9);
}

}  // namespace
}  // namespace uavca
