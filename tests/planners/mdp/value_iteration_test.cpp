// Value iteration converges (the residual falls below the tolerance and never grows), and the
// solved policy turns away from a head-on intruder, to the right when the encounter is
// symmetric, and holds when the intruder is far or diverging.
#include "planners/mdp/value_iteration.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/angle.hpp"
#include "core/error.hpp"
#include "mdp_test_support.hpp"
#include "planners/mdp/policy.hpp"

namespace uavca {
namespace {

TEST(ValueIteration, ConvergesWithAResidualThatNeverGrows) {
  const MdpParams p = mdp_test::coarse_params();
  const EncounterModel model(p);
  const ValueIterationResult vi = value_iteration(model, p.tolerance, p.max_iterations);
  ASSERT_TRUE(vi.converged);
  ASSERT_GT(vi.residuals.size(), 10u);
  EXPECT_LT(vi.residuals.back(), p.tolerance);
  for (std::size_t i = 1; i < vi.residuals.size(); ++i) {
    // A contraction: each sweep's change is at most the discount times the last one.
    EXPECT_LE(vi.residuals[i], p.discount * vi.residuals[i - 1] * (1 + 1e-9) + 1e-12) << i;
  }
  // Every reward is a cost: no value above 0, and the worst below the near-miss penalty.
  EXPECT_LE(*std::max_element(vi.values.begin(), vi.values.end()), 0.0);
  EXPECT_GE(*std::min_element(vi.values.begin(), vi.values.end()),
            -(p.near_miss_penalty + p.conflict_penalty) / (1 - p.discount));
}

TEST(ValueIteration, TooFewSweepsIsAnInputErrorNamingTheKey) {
  MdpParams p = mdp_test::coarse_params();
  p.max_iterations = 3;
  try {
    (void)solve_policy(p);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("mdp.max_iterations"), std::string::npos) << e.what();
  }
}

// How long the solve takes is BM_MdpPolicySolve's (bench/planning_bench.cpp), not a test's.
TEST(ValueIteration, TheDefaultModelConverges) {
  const Policy& policy = mdp_test::default_policy();
  EXPECT_EQ(policy.model().state_count(), 41u * 41u * 24u);
  EXPECT_LT(policy.solve_info().residual, MdpParams{}.tolerance);
  RecordProperty("iterations", policy.solve_info().iterations);
}

TEST(Policy, TurnsAwayFromAHeadOnIntruder) {
  const Policy& policy = mdp_test::default_policy();
  // Slightly to the left, 60 m ahead, head-on: turn right, away from it.
  EXPECT_EQ(policy.best_action({-10.0, 60.0, kPi}), MdpAction::kRight);
  // Slightly to the right: turn left.
  EXPECT_EQ(policy.best_action({10.0, 60.0, kPi}), MdpAction::kLeft);
  // Dead ahead the two turns are worth the same (the model is mirror-symmetric): the planner's
  // rules of the air pick right; holding is worse than either.
  const auto q = policy.q_values({0.0, 60.0, kPi});
  EXPECT_NEAR(q[int(MdpAction::kLeft)], q[int(MdpAction::kRight)], 1e-9);
  EXPECT_LT(q[int(MdpAction::kHold)], q[int(MdpAction::kRight)] - 1.0);
  EXPECT_EQ(policy.best_action({0.0, 60.0, kPi}), MdpAction::kRight);
}

TEST(Policy, HoldsWhenTheIntruderIsFarOrDiverging) {
  const Policy& policy = mdp_test::default_policy();
  EXPECT_EQ(policy.best_action({0.0, 190.0, kPi}), MdpAction::kHold);        // far, head-on
  EXPECT_EQ(policy.best_action({0.0, -60.0, kPi}), MdpAction::kHold);        // behind, diverging
  EXPECT_EQ(policy.best_action({80.0, 20.0, 0.5 * kPi}), MdpAction::kHold);  // off to the right
  // Diverging is clear: nothing to pay but the turn.
  const auto q = policy.q_values({0.0, -60.0, kPi});
  EXPECT_GT(q[int(MdpAction::kHold)], -1e-3);
}

}  // namespace
}  // namespace uavca
