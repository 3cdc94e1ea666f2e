// MovingObstacle, the disc SIPP keeps out of: its unsafe times at a point are the analytic chord
// of the disc's passage, a claim's corner is one passage, a claim ends where it ends, clear_of
// agrees with dense sampling of the relative motion on random cases, and claim_clear.
#include "planners/sipp/moving_obstacle.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/rng.hpp"

namespace uavca {
namespace {

std::vector<TimeInterval> unsafe_at(const MovingObstacle& o, Vec2 p) {
  std::vector<TimeInterval> out;
  o.unsafe_times(p, out);
  return out;
}

// A disc moving east at `speed` along y = 0 from x = x0 passes the point (0, d) while
// |x0 + v t|^2 + d^2 < R^2: t in ((-x0 - c) / v, (-x0 + c) / v), c = sqrt(R^2 - d^2).
struct ChordCase {
  double x0_m;
  double speed_mps;
  double offset_m;  // d
  double radius_m;
};

// Without this, gtest prints the value's bytes, padding and string buffers included, which
// reads uninitialised memory (valgrind's memcheck reports it).
void PrintTo(const ChordCase& c, std::ostream* os) {
  *os << "x0 " << c.x0_m << " m, " << c.speed_mps << " m/s, offset " << c.offset_m << " m, radius "
      << c.radius_m << " m";
}

class PassageChord : public testing::TestWithParam<ChordCase> {};

TEST_P(PassageChord, UnsafeTimesAreTheAnalyticChord) {
  const ChordCase c = GetParam();
  const MovingObstacle o = MovingObstacle::predicted({{c.x0_m, 0.0}, {c.speed_mps, 0.0}},
                                                     c.radius_m, /*horizon_s=*/100.0);
  const auto unsafe = unsafe_at(o, {0.0, c.offset_m});
  if (c.offset_m >= c.radius_m) {
    EXPECT_TRUE(unsafe.empty());
    return;
  }
  const double half_chord = std::sqrt(c.radius_m * c.radius_m - c.offset_m * c.offset_m);
  ASSERT_EQ(unsafe.size(), 1u);
  EXPECT_NEAR(unsafe[0].begin_s, std::max(0.0, (-c.x0_m - half_chord) / c.speed_mps), 1e-9);
  EXPECT_NEAR(unsafe[0].end_s, (-c.x0_m + half_chord) / c.speed_mps, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Table, PassageChord,
                         testing::Values(ChordCase{-100.0, 5.0, 0.0, 15.0},   // through the centre
                                         ChordCase{-100.0, 5.0, 9.0, 15.0},   // off centre
                                         ChordCase{-50.0, 10.0, 14.9, 15.0},  // a graze
                                         ChordCase{-30.0, 2.5, 12.0, 12.0},   // tangent: none
                                         ChordCase{-30.0, 5.0, 20.0, 12.0},   // a miss
                                         ChordCase{-5.0, 5.0, 3.0, 15.0}));   // inside at t = 0

TEST(MovingObstacle, PredictionEndsAtTheHorizon) {
  // The passage would last until t = 23 s; the prediction is trusted only to 21 s.
  const MovingObstacle o = MovingObstacle::predicted({{-100.0, 0.0}, {5.0, 0.0}}, 15.0, 21.0);
  const auto unsafe = unsafe_at(o, {0.0, 0.0});
  ASSERT_EQ(unsafe.size(), 1u);
  EXPECT_NEAR(unsafe[0].begin_s, 17.0, 1e-9);
  EXPECT_NEAR(unsafe[0].end_s, 21.0, 1e-9);
  Vec2 c;
  EXPECT_TRUE(o.position_at(21.0, c));
  EXPECT_FALSE(o.position_at(21.5, c));
  EXPECT_TRUE(o.clear_of({0.0, 0.0}, 21.5, {0.0, 1.0}, 30.0));
}

TEST(MovingObstacle, ClaimedCornerIsOnePassage) {
  // East along y = 0 to (100, 0), then north: the point (95, 5) is inside the 12 m disc on both
  // legs, so the passage runs across the vertex at t = 20 s as one interval.
  Intent claim;
  claim.path_m = {{0.0, 0.0}, {100.0, 0.0}, {100.0, 100.0}};
  claim.speed_mps = 5.0;
  const MovingObstacle o = MovingObstacle::claimed(claim, 12.0, 60.0);
  const auto unsafe = unsafe_at(o, {95.0, 5.0});
  ASSERT_EQ(unsafe.size(), 1u);
  const double c = std::sqrt(144.0 - 25.0);
  EXPECT_NEAR(unsafe[0].begin_s, (95.0 - c) / 5.0, 1e-9);
  EXPECT_NEAR(unsafe[0].end_s, 20.0 + (5.0 + c) / 5.0, 1e-9);
  Vec2 p;
  ASSERT_TRUE(o.position_at(20.0, p));
  EXPECT_NEAR(p.x, 100.0, 1e-9);
  EXPECT_NEAR(p.y, 0.0, 1e-9);
  ASSERT_TRUE(o.position_at(30.0, p));
  EXPECT_NEAR(p.x, 100.0, 1e-9);
  EXPECT_NEAR(p.y, 50.0, 1e-9);
}

TEST(MovingObstacle, ClaimFollowsIntentPositionAt) {
  Intent claim;
  claim.path_m = {{10.0, 10.0}, {40.0, 50.0}, {40.0, 50.0}, {90.0, 50.0}, {90.0, 20.0}};
  claim.speed_mps = 4.0;
  const MovingObstacle o = MovingObstacle::claimed(claim, 12.0, 100.0);
  const double end_s = (50.0 + 50.0 + 30.0) / 4.0;
  for (double t = 0.0; t <= end_s; t += 0.25) {
    Vec2 p;
    ASSERT_TRUE(o.position_at(t, p)) << t;
    const Vec2 q = claim.position_at(t);
    EXPECT_NEAR(p.x, q.x, 1e-9) << t;
    EXPECT_NEAR(p.y, q.y, 1e-9) << t;
  }
  Vec2 p;
  EXPECT_FALSE(o.position_at(end_s + 0.1, p));
}

TEST(MovingObstacle, ClaimEndsWhereItEnds) {
  // A claim to (50, 0) at 5 m/s ends at t = 10 s: at its end point the passage is cut off there
  // and nothing is unsafe after it (the UAV has left the airspace).
  Intent claim;
  claim.path_m = {{0.0, 0.0}, {50.0, 0.0}};
  claim.speed_mps = 5.0;
  const MovingObstacle o = MovingObstacle::claimed(claim, 12.0, 35.0);
  const auto unsafe = unsafe_at(o, {50.0, 0.0});
  ASSERT_EQ(unsafe.size(), 1u);
  EXPECT_NEAR(unsafe[0].begin_s, 38.0 / 5.0, 1e-9);
  EXPECT_NEAR(unsafe[0].end_s, 10.0, 1e-9);
  EXPECT_TRUE(o.clear_of({50.0, 0.0}, 10.0, {50.0, 5.0}, 11.0));
  EXPECT_TRUE(o.clear_of({50.0, 0.0}, 10.5, {50.0, 0.0}, 30.0));
  EXPECT_FALSE(o.clear_of({50.0, 0.0}, 9.0, {50.0, 0.0}, 30.0));
}

TEST(MovingObstacle, ClaimIsCutAtTheHorizon) {
  Intent claim;
  claim.path_m = {{0.0, 0.0}, {100.0, 0.0}, {100.0, 100.0}};
  claim.speed_mps = 5.0;
  const MovingObstacle o = MovingObstacle::claimed(claim, 12.0, 25.0);
  Vec2 p;
  ASSERT_TRUE(o.position_at(25.0, p));
  EXPECT_NEAR(p.x, 100.0, 1e-9);
  EXPECT_NEAR(p.y, 25.0, 1e-9);
  EXPECT_FALSE(o.position_at(25.01, p));
  EXPECT_TRUE(unsafe_at(o, {100.0, 60.0}).empty());
}

TEST(MovingObstacle, NothingToClaim) {
  Intent one_point;
  one_point.path_m = {{5.0, 5.0}};
  one_point.speed_mps = 5.0;
  EXPECT_TRUE(MovingObstacle::claimed(one_point, 12.0, 35.0).empty());
  Intent non_cooperative;
  non_cooperative.is_cooperative = false;
  non_cooperative.path_m = {{0.0, 0.0}, {50.0, 0.0}};
  non_cooperative.speed_mps = 5.0;
  EXPECT_TRUE(MovingObstacle::claimed(non_cooperative, 12.0, 35.0).empty());
  Intent standing;
  standing.path_m = {{0.0, 0.0}, {50.0, 0.0}};
  EXPECT_TRUE(MovingObstacle::claimed(standing, 12.0, 35.0).empty());
  const MovingObstacle gone = MovingObstacle::claimed(one_point, 12.0, 35.0);
  EXPECT_TRUE(unsafe_at(gone, {5.0, 5.0}).empty());
  EXPECT_TRUE(gone.clear_of({5.0, 5.0}, 0.0, {5.0, 6.0}, 1.0));
}

// ---- clear_of against dense sampling ----------------------------------------------------------

struct RandomCase {
  MovingObstacle obstacle;
  Intent claim;  // the obstacle's path, for an independent position
  double end_s;  // the obstacle's last time
  Vec2 a, b;
  double t0_s, t1_s;
};

RandomCase random_case(Rng& rng) {
  RandomCase c;
  const int vertices = 2 + int(rng.uniform(0.0, 3.0));
  c.claim.speed_mps = rng.uniform(2.0, 12.0);
  c.claim.path_m.push_back({rng.uniform(0.0, 100.0), rng.uniform(0.0, 100.0)});
  for (int i = 1; i < vertices; ++i) {
    c.claim.path_m.push_back(c.claim.path_m.back() +
                             Vec2{rng.uniform(-60.0, 60.0), rng.uniform(-60.0, 60.0)});
  }
  const double horizon_s = rng.uniform(5.0, 40.0);
  c.obstacle = MovingObstacle::claimed(c.claim, rng.uniform(3.0, 20.0), horizon_s);
  double length_m = 0.0;
  for (std::size_t i = 1; i < c.claim.path_m.size(); ++i) {
    length_m += distance(c.claim.path_m[i - 1], c.claim.path_m[i]);
  }
  c.end_s = std::min(horizon_s, length_m / c.claim.speed_mps);
  // An own move near the obstacle's path, over a random stretch of time.
  const Vec2 near = c.claim.position_at(rng.uniform(0.0, c.end_s));
  c.a = near + Vec2{rng.uniform(-30.0, 30.0), rng.uniform(-30.0, 30.0)};
  c.b = c.a + Vec2{rng.uniform(-40.0, 40.0), rng.uniform(-40.0, 40.0)};
  c.t0_s = rng.uniform(0.0, c.end_s + 2.0);
  c.t1_s = c.t0_s + rng.uniform(0.5, 10.0);
  return c;
}

// Least distance of the own move from the obstacle's centre over the times both exist, from
// dense samples; +inf when they never overlap in time.
double sampled_min_distance(const RandomCase& c) {
  const double from = std::max(c.t0_s, 0.0);
  const double to = std::min(c.t1_s, c.end_s);
  double least = std::numeric_limits<double>::infinity();
  if (to < from) return least;
  constexpr int kSamples = 20000;
  for (int k = 0; k <= kSamples; ++k) {
    const double t = from + (to - from) * k / kSamples;
    const Vec2 own = c.a + (c.b - c.a) * ((t - c.t0_s) / (c.t1_s - c.t0_s));
    least = std::min(least, distance(own, c.claim.position_at(t)));
  }
  return least;
}

TEST(MovingObstacle, ClearOfAgreesWithDenseSampling) {
  int clear = 0, blocked = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    Rng rng(seed);
    const RandomCase c = random_case(rng);
    const double least = sampled_min_distance(c);
    const double r = c.obstacle.radius_m();
    // Sampling every 1/20000 of the move finds the least distance to well under a millimetre;
    // cases within a millimetre of grazing are decided either way.
    if (std::abs(least - r) < 1e-3) continue;
    const bool expected = least > r;
    EXPECT_EQ(c.obstacle.clear_of(c.a, c.t0_s, c.b, c.t1_s), expected)
        << "seed " << seed << " least " << least << " radius " << r;
    (expected ? clear : blocked)++;
  }
  // Both answers are exercised.
  EXPECT_GE(clear, 30);
  EXPECT_GE(blocked, 30);
}

TEST(MovingObstacle, UnsafeTimesAgreeWithDenseSampling) {
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    Rng rng(1000 + seed);
    const RandomCase c = random_case(rng);
    const Vec2 p = c.a;
    const auto unsafe = unsafe_at(c.obstacle, p);
    for (std::size_t i = 1; i < unsafe.size(); ++i) {
      EXPECT_GT(unsafe[i].begin_s, unsafe[i - 1].end_s) << "seed " << seed;
    }
    const double r = c.obstacle.radius_m();
    for (double t = 0.0; t < c.end_s; t += 0.05) {
      const double d = distance(p, c.claim.position_at(t));
      if (std::abs(d - r) < 1e-3) continue;
      const bool inside = std::any_of(unsafe.begin(), unsafe.end(), [&](const TimeInterval& u) {
        return u.begin_s < t && t < u.end_s;
      });
      // At t = 0 a point inside the disc is inside an interval that begins at 0.
      const bool inside_at_start = t == 0.0 && !unsafe.empty() && unsafe[0].begin_s == 0.0;
      EXPECT_EQ(inside || inside_at_start, d < r) << "seed " << seed << " t " << t;
    }
  }
}

// ---- claim_clear -------------------------------------------------------------------------------

TEST(ClaimClear, ClaimsThatMissInSpaceOrTime) {
  // An obstacle crossing x = 100 southward, there at t = 10 s.
  const std::vector<MovingObstacle> obstacles{
      MovingObstacle::predicted({{100.0, 100.0}, {0.0, -5.0}}, 15.0, 35.0)};
  Intent claim;
  claim.speed_mps = 5.0;
  claim.path_m = {{50.0, 50.0}, {100.0, 50.0}, {150.0, 50.0}};  // at x = 100 at t = 10 s
  EXPECT_FALSE(claim_clear(claim, obstacles, 35.0));
  claim.path_m = {{0.0, 50.0}, {100.0, 50.0}, {150.0, 50.0}};  // there at t = 20 s: long gone
  EXPECT_TRUE(claim_clear(claim, obstacles, 35.0));
  claim.path_m = {{50.0, 20.0}, {150.0, 20.0}};  // 30 m further south: there at 16 s, it at 10 s
  EXPECT_TRUE(claim_clear(claim, obstacles, 35.0));
  // Past the horizon nothing is known: a meeting at t = 40 s is not checked.
  const std::vector<MovingObstacle> slow{
      MovingObstacle::predicted({{100.0, 90.0}, {0.0, -1.0}}, 15.0, 35.0)};
  claim.path_m = {{0.0, 50.0}, {100.0, 50.0}};  // at x = 100 at t = 20 s, it at y = 70: clear
  EXPECT_TRUE(claim_clear(claim, slow, 35.0));
  claim.path_m = {{-90.0, 50.0}, {100.0, 50.0}};  // there at 38 s, the obstacle at 52 at 38 s
  EXPECT_TRUE(claim_clear(claim, slow, 35.0));
}

TEST(ClaimClear, NoClaimIsNeverClear) {
  const std::vector<MovingObstacle> none;
  Intent empty;
  EXPECT_FALSE(claim_clear(empty, none, 35.0));
  Intent one_point;
  one_point.path_m = {{5.0, 5.0}};
  one_point.speed_mps = 5.0;
  EXPECT_FALSE(claim_clear(one_point, none, 35.0));
  Intent straight;
  straight.path_m = {{5.0, 5.0}, {50.0, 5.0}};
  straight.speed_mps = 5.0;
  EXPECT_TRUE(claim_clear(straight, none, 35.0));
}

TEST(ClaimClear, AgreesWithPairwiseSampling) {
  // Two claims against each other: claim_clear says clear exactly when sampling the two
  // position_at() over the shorter of them stays outside the radius.
  int checked = 0;
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    Rng rng(5000 + seed);
    const RandomCase a = random_case(rng);
    const RandomCase b = random_case(rng);
    const double horizon_s = 35.0;
    const std::vector<MovingObstacle> obstacles{
        MovingObstacle::claimed(b.claim, b.obstacle.radius_m(), horizon_s)};
    double length_a = 0.0, length_b = 0.0;
    for (std::size_t i = 1; i < a.claim.path_m.size(); ++i) {
      length_a += distance(a.claim.path_m[i - 1], a.claim.path_m[i]);
    }
    for (std::size_t i = 1; i < b.claim.path_m.size(); ++i) {
      length_b += distance(b.claim.path_m[i - 1], b.claim.path_m[i]);
    }
    const double until =
        std::min({horizon_s, length_a / a.claim.speed_mps, length_b / b.claim.speed_mps});
    double least = std::numeric_limits<double>::infinity();
    for (int k = 0; k <= 20000; ++k) {
      const double t = until * k / 20000;
      least = std::min(least, distance(a.claim.position_at(t), b.claim.position_at(t)));
    }
    const double r = b.obstacle.radius_m();
    if (std::abs(least - r) < 1e-3) continue;
    EXPECT_EQ(claim_clear(a.claim, obstacles, horizon_s), least > r) << "seed " << seed;
    ++checked;
  }
  EXPECT_GT(checked, 90);
}

}  // namespace
}  // namespace uavca
