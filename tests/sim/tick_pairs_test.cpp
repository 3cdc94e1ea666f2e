// The tick's broad phase against brute force: on seeded random motions, pairs_closer_than gives
// exactly the pairs (and separations, in order) of a loop over all pairs, and least_separation
// the least over all pairs, under every crash rule; tick_close_pairs, what the simulator and
// the simulated fleet ask each tick, names the UAVs by their index in the run.
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <vector>

#include "core/rng.hpp"
#include "sim/crash_check.hpp"

namespace uavca {
namespace {

TEST(TickPairs, MatchAllPairsOnRandomMotions) {
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    Rng rng(seed);
    const double field_m = rng.uniform(50.0, 3000.0);
    const int count = int(rng.uniform(2.0, 300.0));
    const double step_m = rng.uniform(0.0, 20.0);  // up to 200 m/s over a 0.1 s tick
    std::vector<Vec2> start;
    std::vector<Vec2> end;
    for (int k = 0; k < count; ++k) {
      start.push_back({rng.uniform(0.0, field_m), rng.uniform(0.0, field_m)});
      end.push_back(start.back() +
                    Vec2{rng.uniform(-step_m, step_m), rng.uniform(-step_m, step_m)});
    }
    for (const CrashRule rule : {CrashRule::kDistance, CrashRule::kCell, CrashRule::kSampled}) {
      double least = std::numeric_limits<double>::infinity();
      for (const double reach_m : {0.0, 4.11, 30.0, 0.3 * field_m}) {
        std::vector<PairSeparation> expected;
        for (std::size_t i = 0; i < start.size(); ++i) {
          for (std::size_t j = i + 1; j < start.size(); ++j) {
            const double d = separation_over_tick(rule, start[i], end[i], start[j], end[j]);
            least = std::min(least, d);
            if (d < reach_m) expected.push_back({{i, j}, d});
          }
        }
        const auto found = pairs_closer_than(rule, start, end, reach_m);
        ASSERT_EQ(found.size(), expected.size()) << "seed " << seed << " reach " << reach_m;
        for (std::size_t k = 0; k < found.size(); ++k) {
          EXPECT_EQ(found[k].pair, expected[k].pair);
          EXPECT_EQ(found[k].separation_m, expected[k].separation_m);
        }
      }
      EXPECT_EQ(least_separation(rule, start, end, 4.11), least) << "seed " << seed;
    }
  }
}

TEST(TickPairs, LeastSeparationOfFewerThanTwoIsInfinite) {
  const std::vector<Vec2> one{{1.0, 2.0}};
  EXPECT_EQ(least_separation(CrashRule::kDistance, one, one, 1.0),
            std::numeric_limits<double>::infinity());
}

// The tick of a run whose UAVs 1, 4 and 6 are still flying (the others landed or crashed): the
// pairs come back under those indices, the least separation is found on first use and then
// only lowered, and the floor lets pairs farther than it through.
TEST(TickPairs, ClosePairsNameTheRunsUavsAndKeepTheLeastSeparation) {
  TickMotion motion;
  motion.add(1, {0.0, 0.0}, {1.0, 0.0});
  motion.add(4, {100.0, 0.0}, {99.0, 0.0});  // 98 m from UAV 1 at the tick's end
  motion.add(6, {0.0, 30.0}, {1.0, 30.0});   // 30 m from UAV 1 all tick
  double least = std::numeric_limits<double>::infinity();
  auto pairs = tick_close_pairs(CrashRule::kDistance, motion, 0.0, least);
  EXPECT_EQ(least, 30.0);
  // Nothing is closer than the least separation, which only the pair that set it reaches.
  EXPECT_TRUE(pairs.empty());

  pairs = tick_close_pairs(CrashRule::kDistance, motion, 99.0, least);
  ASSERT_EQ(pairs.size(), 2u);
  EXPECT_EQ(pairs[0].pair, (IndexPair{1, 4}));
  EXPECT_EQ(pairs[0].separation_m, 98.0);
  EXPECT_EQ(pairs[1].pair, (IndexPair{1, 6}));
  EXPECT_EQ(least, 30.0);

  least = 50.0;  // a closer pair earlier in the run
  pairs = tick_close_pairs(CrashRule::kDistance, motion, 0.0, least);
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_EQ(pairs[0].pair, (IndexPair{1, 6}));
  EXPECT_EQ(least, 30.0);

  TickMotion alone;
  alone.add(3, {0.0, 0.0}, {1.0, 0.0});
  least = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(tick_close_pairs(CrashRule::kDistance, alone, 10.0, least).empty());
  EXPECT_EQ(least, std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace uavca
