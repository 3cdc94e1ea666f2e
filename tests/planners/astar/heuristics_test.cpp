// The thesis heuristics on small hand-built cases: Eq. 3.4 with the intruder-awareness gains of
// 3.2.1, and Eq. 3.5 as SPEC 4 corrects it, each against arithmetic done by hand.
#include "planners/astar/heuristics.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace uavca {
namespace {

// Heading indices, clockwise from north.
constexpr int kN = 0, kNE = 1, kE = 2, kS = 4, kW = 6;

TEST(HeadingOffset, EightNeighboursClockwiseFromNorth) {
  EXPECT_EQ(heading_offset(kN), (Cell{0, 1}));
  EXPECT_EQ(heading_offset(kNE), (Cell{1, 1}));
  EXPECT_EQ(heading_offset(kE), (Cell{1, 0}));
  EXPECT_EQ(heading_offset(3), (Cell{1, -1}));
  EXPECT_EQ(heading_offset(kS), (Cell{0, -1}));
  EXPECT_EQ(heading_offset(5), (Cell{-1, -1}));
  EXPECT_EQ(heading_offset(kW), (Cell{-1, 0}));
  EXPECT_EQ(heading_offset(7), (Cell{-1, 1}));
  EXPECT_EQ(heading_offset(8), heading_offset(0));
  EXPECT_EQ(heading_offset(-1), heading_offset(7));
}

TEST(Manhattan, Cells) {
  EXPECT_EQ(manhattan_cells({10, 10}, {30, 25}), 35);
  EXPECT_EQ(manhattan_cells({30, 25}, {10, 10}), 35);
  EXPECT_EQ(manhattan_cells({3, 3}, {3, 3}), 0);
}

TEST(AwarenessGain, SignTestsByHand) {
  const AstarParams p;  // approach 2, retreat 0.5, behind 0.5, right of way 1.5
  ASSERT_EQ(p.approach_gain, 2.0);
  ASSERT_EQ(p.retreat_gain, 0.5);
  ASSERT_EQ(p.behind_gain, 0.5);
  ASSERT_EQ(p.right_of_way_gain, 1.5);
  const Cell node{10, 10};
  // Intruder 10 cells east flying west: rel = (10, 0), rel.v = -50 < 0, the node is ahead of it.
  const IntruderAtStep west_bound{{20, 10}, {-5, 0}};
  // Moving east, toward it (dir.rel = 10 > 0), dead ahead (cross = 0): approach_gain.
  EXPECT_DOUBLE_EQ(awareness_gain(node, kE, west_bound, p), 2.0);
  // Moving west, away from it (dir.rel = -10): retreat_gain.
  EXPECT_DOUBLE_EQ(awareness_gain(node, kW, west_bound, p), 0.5);
  // Moving north-east: toward it (dir.rel = 10), the intruder on the move's right
  // (cross((1,1),(10,0)) = -10 < 0): approach_gain * right_of_way_gain = 3.
  EXPECT_DOUBLE_EQ(awareness_gain(node, kNE, west_bound, p), 3.0);
  // Moving north: dir.rel = 0 is not toward, so retreat; cross((0,1),(10,0)) = -10: on the right.
  EXPECT_DOUBLE_EQ(awareness_gain(node, kN, west_bound, p), 0.5 * 1.5);
  // Moving south: cross((0,-1),(10,0)) = 10 > 0, the intruder on the left: plain retreat.
  EXPECT_DOUBLE_EQ(awareness_gain(node, kS, west_bound, p), 0.5);

  // Intruder east and a little south flying west: rel = (10, -5), on the right of an east move.
  const IntruderAtStep south_east{{20, 5}, {-5, 0}};
  EXPECT_DOUBLE_EQ(awareness_gain(node, kE, south_east, p), 3.0);
  // Intruder east and a little north: rel = (10, 5), on the left of an east move.
  const IntruderAtStep north_east{{20, 15}, {-5, 0}};
  EXPECT_DOUBLE_EQ(awareness_gain(node, kE, north_east, p), 2.0);

  // Intruder 10 cells east flying east: rel.v = 50 > 0, the node is behind it: behind_gain,
  // whatever the move.
  const IntruderAtStep east_bound{{20, 10}, {5, 0}};
  for (int h = 0; h < 8; ++h) EXPECT_DOUBLE_EQ(awareness_gain(node, h, east_bound, p), 0.5) << h;
}

TEST(AwarenessGain, UsesTheParameters) {
  AstarParams p;
  p.approach_gain = 4.0;
  p.retreat_gain = 0.25;
  p.behind_gain = 0.1;
  p.right_of_way_gain = 3.0;
  const Cell node{0, 0};
  const IntruderAtStep south_bound{{0, 5}, {0, -5}};  // rel (0, 5), rel.v = -25: node ahead
  EXPECT_DOUBLE_EQ(awareness_gain(node, kN, south_bound, p), 4.0);
  EXPECT_DOUBLE_EQ(awareness_gain(node, kS, south_bound, p), 0.25);
  // Moving east: dir.rel = 0, retreat; cross((1,0),(0,5)) = 5 > 0: on the left.
  EXPECT_DOUBLE_EQ(awareness_gain(node, kE, south_bound, p), 0.25);
  // Moving west: cross((-1,0),(0,5)) = -5 < 0: on the right.
  EXPECT_DOUBLE_EQ(awareness_gain(node, kW, south_bound, p), 0.25 * 3.0);
  const IntruderAtStep north_bound{{0, 5}, {0, 5}};
  EXPECT_DOUBLE_EQ(awareness_gain(node, kN, north_bound, p), 0.1);
}

TEST(ConservativeHeuristic, NoIntruderIsManhattan) {
  const AstarParams p;
  for (int h = 0; h < 8; ++h) {
    EXPECT_DOUBLE_EQ(conservative_heuristic({10, 10}, h, {30, 25}, {}, p), 35.0);
  }
  EXPECT_DOUBLE_EQ(conservative_heuristic({30, 25}, kE, {30, 25}, {}, p), 0.0);
}

TEST(ConservativeHeuristic, OneIntruderByHand) {
  const AstarParams p;                    // alpha 5, beta 1, lambda 50
  const Cell node{10, 10}, goal{30, 25};  // M = 35
  const std::vector<IntruderAtStep> one{IntruderAtStep{{20, 10}, {-5, 0}}};  // d = 10
  // gain 2 (approach): 5 * 2 * 35 + 1 * 2 * (50 - 10) = 350 + 80.
  EXPECT_DOUBLE_EQ(conservative_heuristic(node, kE, goal, one, p), 430.0);
  // gain 0.5 (retreat): 5 * 0.5 * 35 + 1 * 0.5 * 40 = 87.5 + 20.
  EXPECT_DOUBLE_EQ(conservative_heuristic(node, kW, goal, one, p), 107.5);
  // gain 3 (approach, intruder on the right): 5 * 3 * 35 + 1 * 3 * 40 = 525 + 120.
  EXPECT_DOUBLE_EQ(conservative_heuristic(node, kNE, goal, one, p), 645.0);
  // behind: gain 0.5 for any move: 87.5 + 20.
  const std::vector<IntruderAtStep> behind{IntruderAtStep{{20, 10}, {5, 0}}};
  EXPECT_DOUBLE_EQ(conservative_heuristic(node, kE, goal, behind, p), 107.5);
}

TEST(ConservativeHeuristic, ProximityTermFlooredAtZeroBeyondLambda) {
  const AstarParams p;
  // d = 70 > lambda = 50: only the goal term, 5 * 2 * 35.
  const std::vector<IntruderAtStep> far{IntruderAtStep{{80, 10}, {-5, 0}}};
  EXPECT_DOUBLE_EQ(conservative_heuristic({10, 10}, kE, {30, 25}, far, p), 350.0);
  // d = 50 exactly: the proximity term is 0 as well.
  const std::vector<IntruderAtStep> edge{IntruderAtStep{{60, 10}, {-5, 0}}};
  EXPECT_DOUBLE_EQ(conservative_heuristic({10, 10}, kE, {30, 25}, edge, p), 350.0);
}

TEST(ConservativeHeuristic, TwoIntrudersSum) {
  const AstarParams p;
  const Cell node{10, 10}, goal{30, 25};
  // Intruder 1 as above (gain 2, d 10): 430. Intruder 2 20 cells north flying north:
  // rel = (0, 20), rel.v = 100 > 0, behind: gain 0.5, d = 20: 5 * 0.5 * 35 + 0.5 * 30 = 102.5.
  const std::vector<IntruderAtStep> two{IntruderAtStep{{20, 10}, {-5, 0}},
                                        IntruderAtStep{{10, 30}, {0, 5}}};
  EXPECT_DOUBLE_EQ(conservative_heuristic(node, kE, goal, two, p), 430.0 + 102.5);
}

TEST(ConservativeHeuristic, UsesAlphaBetaLambda) {
  AstarParams p;
  p.alpha = 3.0;
  p.beta = 2.0;
  p.lambda_cells = 20.0;
  p.approach_gain = 4.0;
  // Node (0,0) moving north, goal (0,10): M = 10; intruder at (0,5) flying south: approach,
  // dead ahead, d = 5: 3 * 4 * 10 + 2 * 4 * (20 - 5) = 120 + 120.
  const std::vector<IntruderAtStep> one{IntruderAtStep{{0, 5}, {0, -5}}};
  EXPECT_DOUBLE_EQ(conservative_heuristic({0, 0}, kN, {0, 10}, one, p), 240.0);
}

TEST(ConservativeHeuristic, RulesOfTheAirARightTurnCostsLessThanALeftInAHeadOn) {
  // Head-on: own moving east at (10,10), intruder at (20,10) flying west. Turning right (SE)
  // keeps the intruder on the left; turning left (NE) puts it on the right: dearer.
  const AstarParams p;
  const std::vector<IntruderAtStep> one{IntruderAtStep{{20, 10}, {-5, 0}}};
  const double right = conservative_heuristic({11, 9}, 3, {30, 10}, one, p);    // moved SE
  const double left = conservative_heuristic({11, 11}, kNE, {30, 10}, one, p);  // moved NE
  EXPECT_LT(right, left);
}

// Eq. 3.5 alone: the cap on each distance out of reach, no tie-break, H weighted 1 against G.
AstarParams plain_equation_35() {
  AstarParams p;
  p.aggressive_k = 1.0;
  p.aggressive_weight = 1.0;
  p.aggressive_reach_cells = 1e6;
  p.aggressive_tie_break = 0.0;
  return p;
}

TEST(AggressiveHeuristic, CorrectedEquation35ByHand) {
  const AstarParams p = plain_equation_35();
  const Cell node{10, 10}, goal{30, 25};  // M = 35
  const std::vector<IntruderAtStep> two{IntruderAtStep{{20, 10}, {-5, 0}},
                                        IntruderAtStep{{10, 30}, {0, 5}}};
  // d1 = 10, d2 = 20: 35 + 1 * (2 * 100 - 30) = 205.
  EXPECT_DOUBLE_EQ(aggressive_heuristic(node, kE, goal, two, 100, p), 205.0);
  // A 200-cell field: 35 + (400 - 30).
  EXPECT_DOUBLE_EQ(aggressive_heuristic(node, kE, goal, two, 200, p), 405.0);
  // One intruder: 35 + (200 - 10).
  const std::vector<IntruderAtStep> one{IntruderAtStep{{20, 10}, {-5, 0}}};
  EXPECT_DOUBLE_EQ(aggressive_heuristic(node, kE, goal, one, 100, p), 225.0);
  AstarParams half = p;
  half.aggressive_k = 0.5;
  EXPECT_DOUBLE_EQ(aggressive_heuristic(node, kE, goal, two, 100, half), 35.0 + 0.5 * 170.0);
  // The corrected form rewards approaching the goal: one cell nearer the goal (and the
  // intruder) is 34 + (200 - 9).
  EXPECT_DOUBLE_EQ(aggressive_heuristic({11, 10}, kE, goal, one, 100, p), 34.0 + (200.0 - 9.0));
  // The intruders' velocities do not enter Eq. 3.5.
  const std::vector<IntruderAtStep> other_way{IntruderAtStep{{20, 10}, {5, 0}}};
  EXPECT_DOUBLE_EQ(aggressive_heuristic(node, kE, goal, other_way, 100, p), 225.0);
  // No intruder: the goal distance.
  EXPECT_DOUBLE_EQ(aggressive_heuristic(node, kE, goal, {}, 100, p), 35.0);
}

TEST(AggressiveHeuristic, WeightCapAndTieBreakByHand) {
  const Cell node{10, 10}, goal{30, 25};  // M = 35
  const std::vector<IntruderAtStep> two{IntruderAtStep{{20, 10}, {-5, 0}},
                                        IntruderAtStep{{10, 30}, {0, 5}}};
  // Each distance capped at 12 cells: 10 + min(20, 12) = 22: 35 + (200 - 22).
  AstarParams capped = plain_equation_35();
  capped.aggressive_reach_cells = 12.0;
  EXPECT_DOUBLE_EQ(aggressive_heuristic(node, kE, goal, two, 100, capped), 213.0);
  // The weight multiplies the whole of Eq. 3.5: 2 * (35 + 170).
  AstarParams weighted = plain_equation_35();
  weighted.aggressive_weight = 2.0;
  EXPECT_DOUBLE_EQ(aggressive_heuristic(node, kE, goal, two, 100, weighted), 410.0);
  EXPECT_DOUBLE_EQ(aggressive_heuristic(node, kE, goal, {}, 100, weighted), 70.0);
  // Tie-break: moving NE, ahead of the west-bound intruder with it on the right
  // (cross((1,1),(10,0)) = -10 < 0): + 0.05. Moving E (cross 0) or behind it: nothing.
  AstarParams tie = plain_equation_35();
  tie.aggressive_tie_break = 0.05;
  const std::vector<IntruderAtStep> one{IntruderAtStep{{20, 10}, {-5, 0}}};
  EXPECT_DOUBLE_EQ(aggressive_heuristic(node, kNE, goal, one, 100, tie), 225.05);
  EXPECT_DOUBLE_EQ(aggressive_heuristic(node, kE, goal, one, 100, tie), 225.0);
  const std::vector<IntruderAtStep> behind{IntruderAtStep{{20, 10}, {5, 0}}};
  EXPECT_DOUBLE_EQ(aggressive_heuristic(node, kNE, goal, behind, 100, tie), 225.0);
}

}  // namespace
}  // namespace uavca
