// The time-left estimate costs each run left from the finished runs most like it (issue 20,
// point 7), where the plain rate of the first, cheapest runs is far off.
#include "study/time_left.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace uavca {
namespace {

RunKey key(int uavs, int scenario, const std::string& planner = "astar-conservative") {
  return {500.0, uavs, scenario, planner, ""};
}

TEST(TimeLeft, CostsTheRunsLeftByTheirConfiguration) {
  // 10 scenarios each of 2, 4, 8 and 16 UAVs, a run costing n^2 / 100 s; two workers. The
  // runs of 2 and 4 UAVs are done, taking (10 x 0.04 + 10 x 0.16) / 2 = 1 s of wall time.
  std::vector<RunKey> all;
  for (const int n : {2, 4, 8, 16}) {
    for (int s = 0; s < 10; ++s) all.push_back(key(n, s));
  }
  TimeLeft left(all);
  EXPECT_FALSE(left.seconds_left(1.0).has_value());
  for (const int n : {2, 4}) {
    for (int s = 0; s < 10; ++s) left.finished(key(n, s), n * n / 100.0);
  }
  // By hand: the 8- and 16-UAV runs are 0.16 s x (8/4)^2 = 0.64 s and 2.56 s each; 10 of each
  // on two workers: (6.4 + 25.6) / 2 = 16 s. The plain rate, 20 runs a second, said 1 s.
  EXPECT_NEAR(left.expected_cost_s(key(8, 0)), 0.64, 1e-12);
  EXPECT_NEAR(left.expected_cost_s(key(16, 0)), 2.56, 1e-12);
  ASSERT_TRUE(left.seconds_left(1.0).has_value());
  EXPECT_NEAR(*left.seconds_left(1.0), 16.0, 1e-9);
  // Once 8-UAV runs are measured, they cost what they cost (here 0.5 s, less than the model).
  for (int s = 0; s < 10; ++s) left.finished(key(8, s), 0.5);
  EXPECT_NEAR(left.expected_cost_s(key(16, 0)), 0.5 * 4.0, 1e-12);
  EXPECT_NEAR(*left.seconds_left(3.5), 10 * 2.0 / ((0.4 + 1.6 + 5.0) / 3.5), 1e-9);
  for (int s = 0; s < 10; ++s) left.finished(key(16, s), 2.0);
  EXPECT_EQ(*left.seconds_left(13.5), 0.0);
}

TEST(TimeLeft, APlannerNotYetFlownIsCostedPerPairOfTheOthers) {
  TimeLeft left({key(4, 0, "none"), key(4, 0, "orca"), key(8, 0, "orca")});
  left.finished(key(4, 0, "none"), 0.16);
  // 0.16 s for 16 pairs' worth: 0.01 s per UAV squared, so 0.64 s for 8 UAVs of orca; 0.16 s
  // for its 4-UAV run; on one worker (0.16 s of cost in 0.16 s).
  EXPECT_NEAR(left.expected_cost_s(key(8, 0, "orca")), 0.64, 1e-12);
  EXPECT_NEAR(*left.seconds_left(0.16), 0.8, 1e-9);
}

TEST(TimeLeft, APlannerNotYetFlownIsCostedByTheMeanRunOfEachConfiguration) {
  // Two runs of `none` at 4 UAVs, 0.16 s each: 0.01 s per UAV squared, as with one run; the
  // per-pair cost is each configuration's mean run, not the sum of its runs.
  TimeLeft left({key(4, 0, "none"), key(4, 1, "none"), key(8, 0, "orca")});
  left.finished(key(4, 0, "none"), 0.16);
  left.finished(key(4, 1, "none"), 0.16);
  EXPECT_NEAR(left.expected_cost_s(key(8, 0, "orca")), 0.64, 1e-12);
}

TEST(TimeLeft, RunsOfUnknownCostFallBackToThePlainRate) {
  TimeLeft left({key(2, 0), key(2, 1), key(2, 2), key(2, 3)});
  left.finished(key(2, 0), 0.0);  // another rank's: no cost known
  EXPECT_NEAR(*left.seconds_left(2.0), 3 * 2.0, 1e-12);
}

}  // namespace
}  // namespace uavca
