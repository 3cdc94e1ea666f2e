// astar-adaptive (thesis ch. 5): the aggressive search in sparse traffic, the conservative one
// from the density threshold on.
#include "planners/astar/adaptive_planner.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "core/angle.hpp"

namespace uavca {
namespace {

// A crossing intruder ahead on the right: the two heuristics plan different paths around it.
struct Crossing {
  Field field{500.0, 5.0};
  std::vector<Track> intruders{{{252.5, 152.5}, {0.0, 5.0}}};
  PlanRequest request(double density) const {
    PlanRequest r;
    r.field = &field;
    r.own = {{102.5, 252.5}, 0.5 * kPi};
    r.own_velocity_mps = {5.0, 0.0};
    r.goal_m = {402.5, 252.5};
    r.intruders = intruders;
    r.traffic_density_per_km2 = density;
    return r;
  }
};

TEST(AdaptivePlanner, PlansAggressivelyBelowTheThresholdAndConservativelyFromIt) {
  const Crossing c;
  AdaptiveParams params;
  const auto conservative =
      AstarPlanner(HeuristicKind::kConservative, params.astar).plan(c.request(0.0));
  const auto aggressive =
      AstarPlanner(HeuristicKind::kAggressive, params.astar).plan(c.request(0.0));
  ASSERT_NE(conservative.path_m, aggressive.path_m) << "the encounter does not tell them apart";

  AdaptivePlanner adaptive(params);
  EXPECT_EQ(adaptive.plan(c.request(7.9)).path_m, aggressive.path_m);
  EXPECT_EQ(adaptive.plan(c.request(8.0)).path_m, conservative.path_m);
  EXPECT_EQ(adaptive.plan(c.request(64.0)).path_m, conservative.path_m);
  // And back: switching keeps nothing of the other search.
  EXPECT_EQ(adaptive.plan(c.request(2.0)).path_m, aggressive.path_m);

  params.density_threshold_per_km2 = 100.0;
  AdaptivePlanner sparse_minded(params);
  EXPECT_EQ(sparse_minded.plan(c.request(64.0)).path_m, aggressive.path_m);
}

}  // namespace
}  // namespace uavca
