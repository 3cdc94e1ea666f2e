// The conflict predicate (35 s lookahead, 30 m), predict_pairs against brute force, and the
// 35 s avoidance hold.
#include "detect/conflict_detector.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "core/rng.hpp"

namespace uavca {
namespace {

ClosestApproach cpa_of(double tau_s, double miss_m, double range_m) {
  ClosestApproach c;
  c.tau_s = tau_s;
  c.miss_distance_m = miss_m;
  c.miss_m = {miss_m, 0.0};
  c.range_m = range_m;
  return c;
}

TEST(PredictsConflict, DefaultsAreTheThesis) {
  const DetectParams p;
  EXPECT_EQ(p.lookahead_s, 35.0);
  EXPECT_EQ(p.conflict_distance_m, 30.0);
  EXPECT_EQ(p.alert_range_m, 175.0);
  EXPECT_EQ(p.hold_s, 35.0);
  EXPECT_EQ(p.replan_period_s, 1.0);
}

TEST(PredictsConflict, LookaheadAndDistanceBoundaries) {
  const DetectParams p;
  EXPECT_TRUE(predicts_conflict(cpa_of(0.0, 0.0, 100.0), p));
  EXPECT_TRUE(predicts_conflict(cpa_of(35.0, 0.0, 350.0), p));     // tau at the lookahead
  EXPECT_FALSE(predicts_conflict(cpa_of(35.001, 0.0, 350.0), p));  // just beyond it
  EXPECT_FALSE(predicts_conflict(cpa_of(-0.001, 0.0, 100.0), p));  // already passed
  EXPECT_TRUE(predicts_conflict(cpa_of(10.0, 29.999, 100.0), p));
  EXPECT_FALSE(predicts_conflict(cpa_of(10.0, 30.0, 100.0), p));  // the distance is strict
  // Already inside 30 m: a conflict whatever tau says.
  EXPECT_TRUE(predicts_conflict(cpa_of(-5.0, 0.0, 29.0), p));
  EXPECT_TRUE(predicts_conflict(cpa_of(100.0, 25.0, 29.0), p));
  EXPECT_TRUE(predicts_conflict(cpa_of(0.0, 20.0, 20.0), p));
  EXPECT_FALSE(predicts_conflict(cpa_of(-1.0, 30.0, 30.0), p));
}

TEST(PredictsConflict, FromTracks) {
  const DetectParams p;
  // Head-on closing at 10 m/s: tau = range / 10.
  const auto head_on = [](double range) {
    return closest_approach({{0, 0}, {5, 0}}, {{range, 0}, {-5, 0}});
  };
  EXPECT_TRUE(predicts_conflict(head_on(350.0), p));   // tau = 35
  EXPECT_FALSE(predicts_conflict(head_on(351.0), p));  // tau = 35.1
  // Diverging with a zero miss distance in the past: no conflict (tau < 0).
  const ClosestApproach diverging = closest_approach({{0, 0}, {-5, 0}}, {{40, 0}, {5, 0}});
  EXPECT_LT(diverging.tau_s, 0.0);
  EXPECT_LT(diverging.miss_distance_m, 1e-9);
  EXPECT_FALSE(predicts_conflict(diverging, p));
  // Already inside 30 m and diverging: a conflict.
  EXPECT_TRUE(predicts_conflict(closest_approach({{0, 0}, {-5, 0}}, {{20, 0}, {5, 0}}), p));
  // Parallel, same velocity, 20 m apart: a conflict for as long as it lasts; 40 m: none.
  EXPECT_TRUE(predicts_conflict(closest_approach({{0, 0}, {5, 0}}, {{0, 20}, {5, 0}}), p));
  EXPECT_FALSE(predicts_conflict(closest_approach({{0, 0}, {5, 0}}, {{0, 40}, {5, 0}}), p));
  // A shorter lookahead is honoured.
  DetectParams shorter;
  shorter.lookahead_s = 20.0;
  EXPECT_TRUE(predicts_conflict(head_on(200.0), shorter));
  EXPECT_FALSE(predicts_conflict(head_on(250.0), shorter));
  DetectParams wider;
  wider.conflict_distance_m = 50.0;
  EXPECT_TRUE(predicts_conflict(closest_approach({{0, 0}, {5, 0}}, {{0, 40}, {5, 0}}), wider));
}

// Brute force: sample the distance of the two constant-velocity tracks over time.
struct Sampled {
  double argmin_s = 0.0;
  double min_m = std::numeric_limits<double>::infinity();
};

Sampled sample(const Track& a, const Track& b, double from_s, double to_s, double dt_s) {
  Sampled s;
  for (double t = from_s; t <= to_s; t += dt_s) {
    const double d = distance(a.position_m + a.velocity_mps * t, b.position_m + b.velocity_mps * t);
    if (d < s.min_m) s = {t, d};
  }
  return s;
}

TEST(PredictPairs, AgreesWithBruteForceSamplingOverSeeds) {
  const DetectParams p;
  int conflicts = 0, clear = 0, diverging = 0, skipped = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    Rng rng(seed);
    const int n = 2 + int(rng.uniform01() * 7.0);
    std::vector<Track> tracks;
    for (int i = 0; i < n; ++i) {
      const double speed = rng.uniform(0.5, 10.0);
      const double heading = rng.uniform(0.0, 6.283185307179586);
      tracks.push_back({{rng.uniform(0.0, 300.0), rng.uniform(0.0, 300.0)},
                        {speed * std::sin(heading), speed * std::cos(heading)}});
    }
    const auto pairs = predict_pairs(tracks, p);
    ASSERT_EQ(pairs.size(), std::size_t(n * (n - 1) / 2));
    std::size_t k = 0;
    for (std::size_t i = 0; i < tracks.size(); ++i) {
      for (std::size_t j = i + 1; j < tracks.size(); ++j, ++k) {
        const PairPrediction& pp = pairs[k];
        SCOPED_TRACE(testing::Message() << "seed " << seed << " pair " << i << "-" << j);
        ASSERT_EQ(pp.own, i);  // every unordered pair, in index order
        ASSERT_EQ(pp.intruder, j);
        if (std::abs(pp.cpa.tau_s) > 350.0) {  // beyond the sampled window (near-equal velocities)
          ++skipped;
          continue;
        }
        // Coarse then fine sampling around the coarse minimum.
        const Sampled coarse = sample(tracks[i], tracks[j], -400.0, 400.0, 0.05);
        const Sampled fine =
            sample(tracks[i], tracks[j], coarse.argmin_s - 0.1, coarse.argmin_s + 0.1, 1e-4);
        EXPECT_NEAR(pp.cpa.tau_s, fine.argmin_s, 2e-3);
        EXPECT_NEAR(pp.cpa.miss_distance_m, fine.min_m, 1e-3);
        EXPECT_LE(pp.cpa.miss_distance_m, fine.min_m + 1e-9);
        const double range0 = distance(tracks[i].position_m, tracks[j].position_m);
        EXPECT_NEAR(pp.cpa.range_m, range0, 1e-9);
        EXPECT_EQ(pp.in_alert, range0 <= p.alert_range_m);
        // Near a threshold the sampled answer is ambiguous: skip those rare pairs.
        if (std::abs(fine.argmin_s) < 0.01 || std::abs(fine.argmin_s - p.lookahead_s) < 0.01 ||
            std::abs(fine.min_m - p.conflict_distance_m) < 0.01 ||
            std::abs(range0 - p.conflict_distance_m) < 0.01) {
          ++skipped;
          continue;
        }
        const bool brute = range0 < p.conflict_distance_m ||
                           (fine.argmin_s >= 0.0 && fine.argmin_s <= p.lookahead_s &&
                            fine.min_m < p.conflict_distance_m);
        EXPECT_EQ(pp.conflict, brute);
        if (brute)
          ++conflicts;
        else
          ++clear;
        if (fine.argmin_s < 0.0) ++diverging;
      }
    }
  }
  // Both outcomes and the tau < 0 case were exercised.
  EXPECT_GT(conflicts, 10);
  EXPECT_GT(clear, 50);
  EXPECT_GT(diverging, 20);
  EXPECT_LT(skipped, 10);
}

TEST(PredictPairs, FewerThanTwoTracksGiveNoPairs) {
  const DetectParams p;
  EXPECT_TRUE(predict_pairs({}, p).empty());
  const std::vector<Track> one{{{0, 0}, {5, 0}}};
  EXPECT_TRUE(predict_pairs(one, p).empty());
}

TEST(PredictPairs, AlertRangeIsInclusive) {
  const DetectParams p;
  const std::vector<Track> tracks{{{0, 0}, {0, 5}}, {{175, 0}, {0, 5}}, {{0, 175.001}, {0, 5}}};
  const auto pairs = predict_pairs(tracks, p);
  ASSERT_EQ(pairs.size(), 3u);
  EXPECT_TRUE(pairs[0].in_alert);   // 0-1 at 175 m
  EXPECT_FALSE(pairs[1].in_alert);  // 0-2 at 175.001 m
  EXPECT_FALSE(pairs[0].conflict);
}

TEST(AvoidanceHold, OffUntilAThreat) {
  const DetectParams p;
  AvoidanceHold h;
  EXPECT_FALSE(h.active());
  EXPECT_FALSE(h.update(0.0, false, false, p));
  EXPECT_FALSE(h.update(1.0, false, true, p));  // someone in the alert range is not a threat
  EXPECT_FALSE(h.active());
}

TEST(AvoidanceHold, HoldsThirtyFiveSecondsThenWhileAnyoneInAlertThenOff) {
  const DetectParams p;
  AvoidanceHold h;
  EXPECT_TRUE(h.update(1.0, true, true, p));  // armed at t = 1: held until 36
  for (int t = 2; t <= 35; ++t) {
    EXPECT_TRUE(h.update(double(t), false, false, p)) << "t " << t;
  }
  EXPECT_TRUE(h.update(36.0, false, true, p));  // hold over, but an intruder in the alert range
  EXPECT_TRUE(h.update(37.0, false, true, p));
  EXPECT_FALSE(h.update(38.0, false, false, p));  // nobody left: off
  EXPECT_FALSE(h.active());
  EXPECT_FALSE(h.update(39.0, false, true, p));  // and stays off without a threat
}

TEST(AvoidanceHold, EndsOnTheStepWhenTheHoldRunsOut) {
  const DetectParams p;
  AvoidanceHold h;
  EXPECT_TRUE(h.update(0.0, true, true, p));
  EXPECT_TRUE(h.update(34.0, false, false, p));
  EXPECT_FALSE(h.update(35.0, false, false, p));  // a hold of exactly 35 one-second steps
}

TEST(AvoidanceHold, AFreshThreatAfterTheHoldReArmsIt) {
  const DetectParams p;
  AvoidanceHold h;
  EXPECT_TRUE(h.update(0.0, true, true, p));
  EXPECT_TRUE(h.update(10.0, true, true, p));  // a threat inside the hold does not extend it
  EXPECT_TRUE(h.update(35.0, true, true, p));  // after the hold: re-armed until 70
  EXPECT_TRUE(h.update(69.0, false, false, p));
  EXPECT_FALSE(h.update(70.0, false, false, p));
  // Off, then a new threat starts a new hold.
  EXPECT_TRUE(h.update(80.0, true, true, p));
  EXPECT_TRUE(h.update(114.0, false, false, p));
  EXPECT_FALSE(h.update(115.0, false, false, p));
}

TEST(AvoidanceHold, HoldParameterIsHonoured) {
  DetectParams p;
  p.hold_s = 5.0;
  AvoidanceHold h;
  EXPECT_TRUE(h.update(0.0, true, true, p));
  EXPECT_TRUE(h.update(4.0, false, false, p));
  EXPECT_FALSE(h.update(5.0, false, false, p));
  p.hold_s = 0.0;
  AvoidanceHold z;
  EXPECT_TRUE(z.update(0.0, true, true, p));
  EXPECT_FALSE(z.update(1.0, false, false, p));
}

TEST(DetectParams, TableRejectsNegativeLookahead) {
  DetectParams p;
  EXPECT_THROW(DetectParams::table().set(p, "lookahead_s", "-1"), InputError);
  DetectParams::table().set(p, "lookahead_s", "20");
  EXPECT_EQ(p.lookahead_s, 20.0);
  EXPECT_THROW(DetectParams::table().set(p, "replan_period_s", "0"), InputError);
}

}  // namespace
}  // namespace uavca
