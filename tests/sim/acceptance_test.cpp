// Statistical acceptance of the thesis planners, after OMPL's planner tests: fixed seeds,
// explicit thresholds. Over the first 20 thesis scenarios (seeds 1-20) of each configuration,
// each A* heuristic keeps more UAVs alive than flying straight, and at least the share below.
// Measured when this was written: at 8 UAVs / 500 m none 0.912, conservative 0.988,
// aggressive 0.988; at 16 UAVs / 500 m none 0.894, conservative 0.975, aggressive 0.963; at
// 16 UAVs / 1000 m none 0.981, conservative 0.994, aggressive 0.981.
#include <gtest/gtest.h>

#include "sim/test_support.hpp"

namespace uavca {
namespace {

using testing_support::survival_over_seeds;

struct Acceptance {
  int uavs;
  double field_m;
  double conservative_at_least;
  double aggressive_at_least;
};

// Without this, gtest prints the value's bytes, padding and string buffers included, which
// reads uninitialised memory (valgrind's memcheck reports it).
void PrintTo(const Acceptance& a, std::ostream* os) {
  *os << a.uavs << " UAVs in " << a.field_m << " m";
}

class PlannerAcceptance : public testing::TestWithParam<Acceptance> {};

TEST_P(PlannerAcceptance, BothHeuristicsBeatStraightFlight) {
  const Acceptance a = GetParam();
  const double none = survival_over_seeds("none", a.uavs, a.field_m);
  const double conservative = survival_over_seeds("astar-conservative", a.uavs, a.field_m);
  const double aggressive = survival_over_seeds("astar-aggressive", a.uavs, a.field_m);
  EXPECT_GE(conservative, a.conservative_at_least);
  EXPECT_GE(aggressive, a.aggressive_at_least);
  EXPECT_GE(conservative, none);
  EXPECT_GE(aggressive, none);
}

INSTANTIATE_TEST_SUITE_P(ThesisGrid, PlannerAcceptance,
                         testing::Values(Acceptance{4, 500.0, 0.99, 0.99},
                                         Acceptance{8, 500.0, 0.97, 0.97},
                                         Acceptance{16, 500.0, 0.95, 0.94},
                                         Acceptance{16, 1000.0, 0.98, 0.97}));

}  // namespace
}  // namespace uavca
