// The space-time A* planner: reaches the goal, avoids the dangerous grids in space and time,
// and reports budget exhaustion and no path as statuses.
#include "planners/astar/astar_planner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <optional>
#include <vector>

#include "core/angle.hpp"
#include "core/rng.hpp"
#include "planners/astar/danger_grid.hpp"
#include "support/escape_check.hpp"
#include "support/sampled_distance.hpp"
#include "support/thesis_field.hpp"
#include "world/field.hpp"

namespace uavca {
namespace {

using testing_support::kThesisField;

struct Encounter {
  Vec2 own_m;
  double heading_rad;
  Vec2 goal_m;
  std::vector<Track> intruders;
};

PlanRequest request_of(const Encounter& s) {
  PlanRequest r;
  r.field = &kThesisField;
  r.now_s = 0.0;
  r.step_s = 1.0;
  r.own = {s.own_m, s.heading_rad};
  r.spec = UavSpec{};
  r.own_velocity_mps = heading_unit(s.heading_rad) * r.spec.speed_mps;
  r.goal_m = s.goal_m;
  r.intruders = s.intruders;
  return r;
}

// A path point with the cell it stands for and its time step (arc length / speed, rounded).
struct Visit {
  Cell cell;
  int step;
};

// Rebuilds the search's (cell, step) sequence from a plan that starts at the centre of the UAV's
// cell: every point but the last is a cell centre; the last is the goal, in the goal's cell.
std::vector<Visit> visits_of(const PlanRequest& r, const PlanResult& plan) {
  std::vector<Visit> out;
  const Cell start = kThesisField.cell_of(r.own.position);
  out.push_back({start, 0});
  Vec2 prev = kThesisField.center_of(start);
  double arc_m = 0.0;
  for (std::size_t i = 0; i < plan.path_m.size(); ++i) {
    const Cell c = kThesisField.cell_of(plan.path_m[i]);
    const Vec2 centre = kThesisField.center_of(c);
    arc_m += distance(prev, centre);
    prev = centre;
    out.push_back({c, int(std::lround(arc_m / r.spec.speed_mps / r.step_s))});
  }
  return out;
}

std::optional<Cell> intruder_cell(const Track& t, int step, double step_s) {
  const Vec2 p = t.position_m + t.velocity_mps * (step * step_s);
  if (!kThesisField.contains(p)) return std::nullopt;
  return kThesisField.cell_of(p);
}

// The path's structure: 8-neighbour moves turning at most 45 degrees at a time, from the
// UAV's heading rounded to the nearest of the 8.
void expect_grid_moves(const PlanRequest& r, const std::vector<Visit>& v) {
  int heading = int(std::lround(wrap_two_pi(r.own.heading_rad) / (kPi / 4))) % 8;
  for (std::size_t i = 1; i < v.size(); ++i) {
    const int dx = v[i].cell.ix - v[i - 1].cell.ix, dy = v[i].cell.iy - v[i - 1].cell.iy;
    ASSERT_LE(std::max(std::abs(dx), std::abs(dy)), 1) << "point " << i;
    ASSERT_FALSE(dx == 0 && dy == 0) << "point " << i;
    const int h = int(std::lround(wrap_two_pi(std::atan2(dx, dy)) / (kPi / 4))) % 8;
    const int turn = ((h - heading) % 8 + 8) % 8;
    EXPECT_TRUE(turn == 0 || turn == 1 || turn == 7) << "point " << i << " turn " << turn;
    heading = h;
  }
}

// The thesis's cell rule as its definition reads: no visit in an intruder's predicted cell at
// its step, no swap. This restates the rule, so it cannot catch what the rule itself misses
// (pass-throughs between steps): HandBuiltEncountersKeepTheClearanceInBothSweptForms checks the
// same encounters by distance instead.
void expect_avoids(const PlanRequest& r, const std::vector<Visit>& v, int radius_cells = 0) {
  for (std::size_t i = 0; i < v.size(); ++i) {
    for (const Track& t : r.intruders) {
      const auto c = intruder_cell(t, v[i].step, r.step_s);
      if (!c) continue;
      const bool blocked = std::abs(c->ix - v[i].cell.ix) <= radius_cells &&
                           std::abs(c->iy - v[i].cell.iy) <= radius_cells;
      EXPECT_FALSE(blocked) << "point " << i << " cell (" << v[i].cell.ix << ", " << v[i].cell.iy
                            << ") at step " << v[i].step;
      if (i > 0) {
        const auto before = intruder_cell(t, v[i - 1].step, r.step_s);
        const bool swap = before && *before == v[i].cell && *c == v[i - 1].cell;
        EXPECT_FALSE(swap) << "swaps cells with an intruder at point " << i;
      }
    }
  }
}

class AstarBothHeuristics : public testing::TestWithParam<HeuristicKind> {};

// A budget that the test's searches do not run out of (the default is for real time).
AstarParams ample_budget() {
  AstarParams p;
  p.node_budget = 1000000;
  return p;
}

TEST_P(AstarBothHeuristics, NoIntruderFliesStraightAndEndsExactlyAtTheGoal) {
  AstarPlanner planner(GetParam(), AstarParams{});
  const Encounter s{{102.5, 252.5}, 0.5 * kPi, {301.0, 251.0}, {}};
  const PlanRequest r = request_of(s);
  const PlanResult plan = planner.plan(r);
  ASSERT_EQ(plan.status, PlanStatus::kPlanned);
  ASSERT_FALSE(plan.path_m.empty());
  EXPECT_EQ(plan.path_m.back(), s.goal_m);  // exactly the waypoint, not its cell's centre
  for (std::size_t i = 0; i + 1 < plan.path_m.size(); ++i) {
    EXPECT_EQ(plan.path_m[i].y, 252.5) << i;  // straight along the row
  }
  EXPECT_EQ(plan.path_m.size(), 40u);  // cells 21..59, then the goal in cell 60
  expect_grid_moves(r, visits_of(r, plan));
  EXPECT_GT(plan.nodes_expanded, 0u);
}

TEST_P(AstarBothHeuristics, GoalInTheOwnCellIsTheGoalPoint) {
  AstarPlanner planner(GetParam(), AstarParams{});
  const PlanResult plan = planner.plan(request_of({{102.5, 252.5}, 0.0, {104.0, 254.0}, {}}));
  ASSERT_EQ(plan.status, PlanStatus::kPlanned);
  ASSERT_EQ(plan.path_m.size(), 1u);
  EXPECT_EQ(plan.path_m[0], (Vec2{104.0, 254.0}));
}

TEST_P(AstarBothHeuristics, HeadOnIntruderIsAvoidedInSpaceAndTime) {
  AstarPlanner planner(GetParam(), ample_budget());
  // Own at cell (20, 50) flying east to cell (60, 50); the intruder at cell (40, 50) flying
  // west at 5 m/s: its cell at step k is (40 - k, 50), the straight path's is (20 + k, 50).
  const Encounter s{{102.5, 252.5}, 0.5 * kPi, {302.5, 252.5}, {{{202.5, 252.5}, {-5.0, 0.0}}}};
  const PlanRequest r = request_of(s);
  ASSERT_EQ(intruder_cell(s.intruders[0], 10, 1.0), (Cell{30, 50}));  // they would meet at k=10
  const PlanResult plan = planner.plan(r);
  ASSERT_EQ(plan.status, PlanStatus::kPlanned);
  EXPECT_EQ(plan.path_m.back(), s.goal_m);
  const auto v = visits_of(r, plan);
  expect_grid_moves(r, v);
  expect_avoids(r, v);
  bool left_the_row = false;
  for (const auto& p : plan.path_m) left_the_row = left_the_row || p.y != 252.5;
  EXPECT_TRUE(left_the_row);
}

TEST_P(AstarBothHeuristics, CrossingIntruderIsAvoidedInSpaceAndTime) {
  AstarPlanner planner(GetParam(), ample_budget());
  // The intruder flies north up column 50 and reaches row 50 at step 30, as the UAV would.
  const Encounter s{{102.5, 252.5}, 0.5 * kPi, {352.5, 252.5}, {{{252.5, 102.5}, {0.0, 5.0}}}};
  const PlanRequest r = request_of(s);
  ASSERT_EQ(intruder_cell(s.intruders[0], 30, 1.0), (Cell{50, 50}));
  const PlanResult plan = planner.plan(r);
  ASSERT_EQ(plan.status, PlanStatus::kPlanned);
  EXPECT_EQ(plan.path_m.back(), s.goal_m);
  const auto v = visits_of(r, plan);
  expect_grid_moves(r, v);
  expect_avoids(r, v);
}

TEST_P(AstarBothHeuristics, SwappingCellsWithAnIntruderIsAvoided) {
  // The intruder is in the next cell east, flying west: at step 1 it is in the UAV's cell
  // (20, 50). Flying straight would swap cells with it; nothing else blocks that move.
  AstarPlanner planner(GetParam(), ample_budget());
  const Encounter s{{102.5, 252.5}, 0.5 * kPi, {202.5, 252.5}, {{{107.5, 252.5}, {-5.0, 0.0}}}};
  const PlanRequest r = request_of(s);
  ASSERT_EQ(intruder_cell(s.intruders[0], 1, 1.0), (Cell{20, 50}));
  const PlanResult plan = planner.plan(r);
  ASSERT_EQ(plan.status, PlanStatus::kPlanned);
  ASSERT_FALSE(plan.path_m.empty());
  EXPECT_NE(kThesisField.cell_of(plan.path_m[0]), (Cell{21, 50}));
  const auto v = visits_of(r, plan);
  expect_grid_moves(r, v);
  expect_avoids(r, v);
}

TEST_P(AstarBothHeuristics, StationaryIntruderOnThePathIsGoneAround) {
  AstarPlanner planner(GetParam(), ample_budget());
  const Encounter s{{102.5, 252.5}, 0.5 * kPi, {302.5, 252.5}, {{{202.5, 252.5}, {0.0, 0.0}}}};
  const PlanRequest r = request_of(s);
  const PlanResult plan = planner.plan(r);
  ASSERT_EQ(plan.status, PlanStatus::kPlanned);
  const auto v = visits_of(r, plan);
  expect_avoids(r, v);
  for (const auto& visit : v) EXPECT_FALSE(visit.cell == (Cell{40, 50}));
}

TEST_P(AstarBothHeuristics, DangerRadiusWidensTheBlockedCells) {
  AstarParams params;
  params.danger_radius_cells = 2;
  AstarPlanner planner(GetParam(), params);
  const Encounter s{{102.5, 252.5}, 0.5 * kPi, {302.5, 252.5}, {{{202.5, 252.5}, {-5.0, 0.0}}}};
  const PlanRequest r = request_of(s);
  const PlanResult plan = planner.plan(r);
  ASSERT_EQ(plan.status, PlanStatus::kPlanned);
  expect_avoids(r, visits_of(r, plan), 2);
}

TEST_P(AstarBothHeuristics, NodeBudgetOfOneOnAFarGoalIsBudgetExhausted) {
  AstarParams params;
  params.node_budget = 1;
  AstarPlanner planner(GetParam(), params);
  const PlanResult plan = planner.plan(request_of({{102.5, 252.5}, 0.5 * kPi, {402.5, 402.5}, {}}));
  EXPECT_EQ(plan.status, PlanStatus::kBudgetExhausted);
  EXPECT_TRUE(is_fallback(plan.status));
  EXPECT_LE(plan.nodes_expanded, 1u);
  // A fallback may carry a partial path, but it does not claim to reach the goal.
  EXPECT_TRUE(plan.path_m.empty() || !(plan.path_m.back() == Vec2{402.5, 402.5}));
}

TEST_P(AstarBothHeuristics, CornerFacingOutHasNoPath) {
  // In the south-west corner cell heading south: every move (S, SE, SW) leaves the grid.
  AstarPlanner planner(GetParam(), AstarParams{});
  const PlanResult plan = planner.plan(request_of({{2.5, 2.5}, kPi, {100.0, 100.0}, {}}));
  EXPECT_EQ(plan.status, PlanStatus::kNoPath);
  EXPECT_TRUE(is_fallback(plan.status));
  EXPECT_TRUE(plan.path_m.empty());  // not a single move is possible
}

TEST_P(AstarBothHeuristics, SameRequestSamePlan) {
  const Encounter s{{102.5, 252.5},
                    0.5 * kPi,
                    {302.5, 252.5},
                    {{{202.5, 252.5}, {-5.0, 0.0}}, {{252.5, 102.5}, {0.0, 5.0}}}};
  AstarPlanner a(GetParam(), AstarParams{}), b(GetParam(), AstarParams{});
  const PlanResult pa = a.plan(request_of(s));
  const PlanResult pb = b.plan(request_of(s));
  const PlanResult pa2 = a.plan(request_of(s));  // a planner keeps no state that changes it
  ASSERT_EQ(pa.status, pb.status);
  EXPECT_EQ(pa.path_m, pb.path_m);
  EXPECT_EQ(pa.path_m, pa2.path_m);
  EXPECT_EQ(pa.nodes_expanded, pb.nodes_expanded);
}

// The least distance between a plan flown at constant speed from the UAV's position through
// its points and an intruder flying straight on as predicted, from samples every 2 cm of the
// path (no closest-approach algebra): the oracle of the swept rule.
double least_distance_along(const PlanRequest& r, const PlanResult& plan, const Track& t) {
  double least = std::numeric_limits<double>::infinity();
  Vec2 from = r.own.position;
  double t0 = 0.0;
  for (const Vec2 to : plan.path_m) {
    const double length = distance(from, to);
    const double t1 = t0 + length / r.spec.speed_mps;
    const int samples = std::max(2, int(std::ceil(length / 0.02)) + 1);
    least = std::min(least, testing_support::sampled_least_distance(from, t0, to, t1, t, samples));
    t0 = t1;
    from = to;
  }
  return least;
}

// An encounter with up to 15 intruders flying straight at 5 m/s, each heading for a point near
// the UAV's straight path at about the time the UAV gets there, and starting beyond `clear_m`.
Encounter random_encounter(Rng& rng, double clear_m) {
  Encounter s;
  s.own_m = {rng.uniform(150, 350), rng.uniform(150, 350)};
  s.heading_rad = rng.uniform(0, 2 * kPi);
  s.goal_m = s.own_m + heading_unit(s.heading_rad + rng.uniform(-0.5, 0.5)) * 120.0;
  const int intruders = 1 + int(rng.uniform(0, 15));
  while (int(s.intruders.size()) < intruders) {
    const double along_m = rng.uniform(10, 110);
    const Vec2 meet = s.own_m + heading_unit(s.heading_rad) * along_m +
                      Vec2{rng.uniform(-10, 10), rng.uniform(-10, 10)};
    const Vec2 v = heading_unit(rng.uniform(0, 2 * kPi)) * 5.0;
    const Track t{meet - v * (along_m / 5.0 + rng.uniform(-3, 3)), v};
    if (distance(t.position_m, s.own_m) > clear_m) s.intruders.push_back(t);
  }
  return s;
}

// Random encounters: every plan of the swept rule, flown as timed, keeps the clearance from
// every prediction; the thesis's cell rule, on the same draws, does not.
TEST_P(AstarBothHeuristics, SweptPlansKeepTheClearanceFromEveryPrediction) {
  AstarParams swept = ample_budget();
  swept.danger_model = DangerModel::kSwept;
  swept.node_budget = 20000;
  AstarParams cell = swept;
  cell.danger_model = DangerModel::kCell;
  AstarPlanner swept_planner(GetParam(), swept), cell_planner(GetParam(), cell);
  Rng rng(7);
  int planned = 0;
  int cell_passes_closer = 0;
  constexpr int kEncounters = 60;
  for (int e = 0; e < kEncounters; ++e) {
    const Encounter s = random_encounter(rng, swept.danger_clearance_m + 1.0);
    const PlanRequest r = request_of(s);
    const PlanResult plan = swept_planner.plan(r);
    if (plan.status == PlanStatus::kPlanned) ++planned;
    for (const Track& t : s.intruders) {
      EXPECT_GE(least_distance_along(r, plan, t), swept.danger_clearance_m - 1e-3)
          << "encounter " << e << ", status " << to_string(plan.status);
    }
    const PlanResult thesis = cell_planner.plan(r);
    if (thesis.status != PlanStatus::kPlanned) continue;
    for (const Track& t : s.intruders) {
      if (least_distance_along(r, thesis, t) < swept.danger_clearance_m - 1e-3) {
        ++cell_passes_closer;
        break;
      }
    }
  }
  EXPECT_GE(planned, kEncounters * 9 / 10);
  // The draw is hard enough that the thesis's rule lets plans through that pass closer.
  EXPECT_GT(cell_passes_closer, 0);
}

// The hand-built encounters above (head-on, crossing, a stationary intruder on the path), planned
// with the swept rule in both forms of moves: each plan, flown as timed, keeps the clearance
// from the prediction, measured by sampling (the oracle shares no algebra with the rule).
TEST_P(AstarBothHeuristics, HandBuiltEncountersKeepTheClearanceInBothSweptForms) {
  const Encounter encounters[] = {
      {{102.5, 252.5}, 0.5 * kPi, {302.5, 252.5}, {{{202.5, 252.5}, {-5.0, 0.0}}}},
      {{102.5, 252.5}, 0.5 * kPi, {352.5, 252.5}, {{{252.5, 102.5}, {0.0, 5.0}}}},
      {{102.5, 252.5}, 0.5 * kPi, {302.5, 252.5}, {{{202.5, 252.5}, {0.0, 0.0}}}},
      // Off the cell centres, and crossing at an angle.
      {{101.0, 248.7}, 1.3, {330.0, 290.0}, {{{250.0, 120.0}, {-1.5, 4.77}}}},
  };
  for (const Motion motion : {Motion::kGrid, Motion::kFlyable}) {
    AstarParams params = ample_budget();
    params.danger_model = DangerModel::kSwept;
    params.motion = motion;
    AstarPlanner planner(GetParam(), params);
    for (std::size_t e = 0; e < std::size(encounters); ++e) {
      const PlanRequest r = request_of(encounters[e]);
      const PlanResult plan = planner.plan(r);
      ASSERT_EQ(plan.status, PlanStatus::kPlanned)
          << "motion " << int(motion) << ", encounter " << e;
      EXPECT_EQ(plan.path_m.back(), encounters[e].goal_m);
      EXPECT_GE(least_distance_along(r, plan, encounters[e].intruders[0]),
                params.danger_clearance_m - 0.1)
          << "motion " << int(motion) << ", encounter " << e;
    }
  }
}

// The flyable form on the same kind of draw: each plan starts where the UAV is, turns no faster
// than the UAV can (the heading between successive points, measured from the points alone,
// changes by at most the turn rate times a decision step; the first point is within half of
// that of the UAV's heading; the last straight run onto the waypoint turns at most one and a
// half steps' worth at its start), spaces its points one decision step's flight apart, and
// keeps the clearance from every prediction along its chords (which are within 6 cm of the
// arcs the UAV flies).
TEST_P(AstarBothHeuristics, FlyablePlansTurnAsTheUavCanAndKeepTheClearance) {
  AstarParams flyable = ample_budget();
  flyable.motion = Motion::kFlyable;
  flyable.danger_model = DangerModel::kSwept;
  flyable.node_budget = 20000;
  AstarPlanner planner(GetParam(), flyable);
  Rng rng(11);
  const UavSpec spec;
  const double per_step = spec.max_turn_rate_rad_s * 1.0;
  int planned = 0, escapable_draws = 0, planned_escapable = 0;
  constexpr int kEncounters = 60;
  for (int e = 0; e < kEncounters; ++e) {
    const Encounter s = random_encounter(rng, flyable.danger_clearance_m + 1.0);
    const PlanRequest r = request_of(s);
    const PlanResult plan = planner.plan(r);
    const bool escape = testing_support::escapable({s.own_m, s.heading_rad}, UavSpec{}, s.intruders,
                                                   kThesisField, flyable.danger_clearance_m, 10);
    escapable_draws += escape;
    if (plan.status == PlanStatus::kPlanned) {
      ++planned;
      planned_escapable += escape;
    }
    // A fallback with no move (every first move blocked) leaves the UAV on its last plan.
    if (plan.path_m.empty()) {
      EXPECT_TRUE(is_fallback(plan.status)) << e;
      continue;
    }
    // Each move an arc at a constant rate within the limit (straight on included): its chord
    // runs along the mean heading, half the turn past the heading before it, and is
    // v dt sin(x)/x long (x half the turn). The last run onto the waypoint is straight, within
    // one step's turn of the heading.
    double heading = s.heading_rad;
    Vec2 from = s.own_m;
    for (std::size_t i = 0; i < plan.path_m.size(); ++i) {
      const Vec2 chord = plan.path_m[i] - from;
      const double half_turn = wrap_pi(heading_of(chord) - heading);
      const bool last_run = plan.status == PlanStatus::kPlanned && i + 1 == plan.path_m.size();
      if (last_run) {
        EXPECT_LE(std::abs(half_turn), per_step + 1e-9) << "encounter " << e << ", last run";
        EXPECT_LE(norm(chord), spec.speed_mps + 1e-9) << "encounter " << e << ", last run";
        break;
      }
      EXPECT_LE(std::abs(2.0 * half_turn), per_step + 1e-9) << "encounter " << e << ", point " << i;
      const double sinc = std::abs(half_turn) < 1e-9 ? 1.0 : std::sin(half_turn) / half_turn;
      EXPECT_NEAR(norm(chord), spec.speed_mps * sinc, 1e-6) << "encounter " << e << ", point " << i;
      heading += 2.0 * half_turn;
      from = plan.path_m[i];
    }
    for (const Track& t : s.intruders) {
      EXPECT_GE(least_distance_along(r, plan, t), flyable.danger_clearance_m - 0.1)
          << "encounter " << e << ", status " << to_string(plan.status);
    }
  }
  std::printf("flyable: %d of %d planned; %d of the %d escapable draws\n", planned, kEncounters,
              planned_escapable, escapable_draws);
  EXPECT_GE(planned_escapable, escapable_draws * 9 / 10);
}

// The UAV is near its cell's south-west corner; an intruder 8.8 m south of it flies north. The
// move east to the next cell's centre, flown from where the UAV is, passes 7.5 m from it; from
// the cell's centre it would pass 8.6 m: the first move must be judged from the UAV's position.
TEST_P(AstarBothHeuristics, TheSweptRuleJudgesTheFirstMoveFromWhereTheUavIs) {
  AstarParams swept = ample_budget();
  swept.danger_model = DangerModel::kSwept;
  AstarPlanner planner(GetParam(), swept);
  const Encounter s{{100.3, 250.3}, 0.5 * kPi, {200.0, 250.3}, {{{99.5, 241.5}, {0.0, 5.0}}}};
  const Vec2 east = kThesisField.center_of({21, 50});
  const double east_s = distance(s.own_m, east) / 5.0;
  ASSERT_LT(
      testing_support::sampled_least_distance(s.own_m, 0.0, east, east_s, s.intruders[0], 2001),
      swept.danger_clearance_m);
  ASSERT_GT(testing_support::sampled_least_distance(kThesisField.center_of({20, 50}), 0.0, east,
                                                    east_s, s.intruders[0], 2001),
            swept.danger_clearance_m);
  const PlanRequest r = request_of(s);
  const PlanResult plan = planner.plan(r);
  EXPECT_GE(least_distance_along(r, plan, s.intruders[0]), swept.danger_clearance_m - 1e-3)
      << to_string(plan.status);
}

INSTANTIATE_TEST_SUITE_P(Heuristics, AstarBothHeuristics,
                         testing::Values(HeuristicKind::kConservative, HeuristicKind::kAggressive),
                         [](const testing::TestParamInfo<HeuristicKind>& info) {
                           return info.param == HeuristicKind::kConservative ? "conservative"
                                                                             : "aggressive";
                         });

TEST(PlanStatus, NamesAndFallbacks) {
  EXPECT_EQ(to_string(PlanStatus::kPlanned), "planned");
  EXPECT_EQ(to_string(PlanStatus::kBudgetExhausted), "budget_exhausted");
  EXPECT_FALSE(is_fallback(PlanStatus::kPlanned));
  EXPECT_FALSE(is_fallback(PlanStatus::kKeepRoute));
  EXPECT_TRUE(is_fallback(PlanStatus::kNoPath));
}

}  // namespace
}  // namespace uavca
