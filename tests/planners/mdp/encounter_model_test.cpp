// The encounter model: relative states in the body frame, one step of the pair's motion, and
// the grid's interpolation weights.
#include "planners/mdp/encounter_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "core/angle.hpp"
#include "core/error.hpp"
#include "mdp_test_support.hpp"

namespace uavca {
namespace {

using mdp_test::kEast;

TEST(RelativeState, BodyFrameOfTheOwnUav) {
  // Own flying east; the intruder 100 m east of it flying west: dead ahead, head-on.
  const Pose own{{100, 250}, kEast};
  const RelativeState ahead = relative_state(own, {{200, 250}, {-5, 0}});
  EXPECT_NEAR(ahead.x_m, 0.0, 1e-9);
  EXPECT_NEAR(ahead.y_m, 100.0, 1e-9);
  EXPECT_NEAR(std::abs(ahead.heading_rad), kPi, 1e-9);
  // 50 m south of an east-bound UAV is to its right; flying north, it heads 90 deg left.
  const RelativeState right = relative_state(own, {{100, 200}, {0, 5}});
  EXPECT_NEAR(right.x_m, 50.0, 1e-9);
  EXPECT_NEAR(right.y_m, 0.0, 1e-9);
  EXPECT_NEAR(right.heading_rad, -0.5 * kPi, 1e-9);
}

TEST(EncounterModel, HeadOnStepClosesAtTwiceTheSpeed) {
  const MdpParams p;
  const EncounterModel m(p);
  const auto outcomes = m.step({0.0, 100.0, kPi}, 0.0);
  double total = 0.0;
  for (const auto& o : outcomes) total += o.probability;
  EXPECT_DOUBLE_EQ(total, 1.0);
  const StepOutcome& straight = outcomes[1];
  EXPECT_DOUBLE_EQ(straight.probability, 1.0 - p.intruder_turn_prob);
  EXPECT_NEAR(straight.next.y_m, 100.0 - 2 * p.speed_mps * p.step_s, 1e-9);
  EXPECT_NEAR(straight.next.x_m, 0.0, 1e-9);
  EXPECT_EQ(straight.reward, 0.0);
  EXPECT_FALSE(straight.terminal);
  // The intruder's turns are mirror images of each other.
  EXPECT_NEAR(outcomes[0].next.x_m, -outcomes[2].next.x_m, 1e-9);
}

TEST(EncounterModel, PenaltiesFromTheClosestDistanceDuringTheStep) {
  const MdpParams p;
  const EncounterModel m(p);
  // 25 m ahead head-on: the pair passes within the conflict distance, and through the near-miss
  // distance (it flies through zero range during the step).
  const auto through = m.step({0.0, 8.0, kPi}, 0.0)[1];
  EXPECT_TRUE(through.terminal);
  EXPECT_DOUBLE_EQ(through.reward, -(p.near_miss_penalty + p.conflict_penalty));
  // 20 m abeam, flying the same way: a conflict, not a near miss.
  const auto abeam = m.step({20.0, 0.0, 0.0}, 0.0)[1];
  EXPECT_FALSE(abeam.terminal);
  EXPECT_DOUBLE_EQ(abeam.reward, -p.conflict_penalty);
  // 100 m abeam: nothing.
  EXPECT_EQ(m.step({100.0, 0.0, 0.0}, 0.0)[1].reward, 0.0);
}

TEST(EncounterModel, OwnTurnRotatesTheFrame) {
  const MdpParams p;
  const EncounterModel m(p);
  // A parallel intruder far ahead: after a right turn it lies to the left and heads left of
  // the new own heading by the turn.
  const double turn = m.action_turn_rad(MdpAction::kRight);
  EXPECT_NEAR(turn, deg_to_rad(p.turn_rate_dps) * p.step_s, 1e-12);
  const StepOutcome o = m.step({0.0, 150.0, 0.0}, turn)[1];
  EXPECT_LT(o.next.x_m, -40.0);
  EXPECT_NEAR(o.next.heading_rad, -turn, 1e-12);
  EXPECT_NEAR(std::hypot(o.next.x_m, o.next.y_m), 150.0, 1.0);
}

TEST(EncounterModel, InterpolationWeightsSumToOne) {
  const EncounterModel m(mdp_test::coarse_params());
  for (const RelativeState s : {RelativeState{3.0, -17.0, 0.3}, RelativeState{-160.0, 160.0, 3.1},
                                RelativeState{159.9, 0.0, -3.14}}) {
    const GridCorners g = m.corners(s);
    ASSERT_TRUE(g.on_grid);
    EXPECT_NEAR(std::accumulate(g.weight.begin(), g.weight.end(), 0.0), 1.0, 1e-12);
    for (int k = 0; k < 8; ++k) EXPECT_LT(g.index[k], m.state_count());
  }
  EXPECT_FALSE(m.corners({170.0, 0.0, 0.0}).on_grid);
  // On a node, the node's value comes back exactly.
  std::vector<double> values(m.state_count());
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = double(i);
  for (const std::size_t i : {std::size_t(0), std::size_t(77), m.state_count() - 1}) {
    EXPECT_NEAR(m.value_at(values, m.state_of(i)), double(i), 1e-9);
  }
  EXPECT_EQ(m.value_at(values, {0.0, 500.0, 0.0}), 0.0);  // off the grid: clear of conflict
}

TEST(EncounterModel, RejectsAGridThatDoesNotFit) {
  MdpParams p;
  p.spacing_m = 15.0;  // 200 is not a multiple of 15
  EXPECT_THROW((void)EncounterModel(p), InputError);
  p = MdpParams{};
  p.near_miss_m = 40.0;  // above the conflict distance
  try {
    (void)EncounterModel(p);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("mdp.near_miss_m"), std::string::npos);
  }
}

}  // namespace
}  // namespace uavca
