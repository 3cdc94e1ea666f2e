// The `orca` planner on single decisions: its parameters' table and checks, straight to the
// goal when nothing constrains it, a flyable reactive plan when something does, the share of
// the avoidance it takes from cooperative and non-cooperative intruders, and its neighbour cap.
#include "planners/orca/orca_planner.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "core/angle.hpp"
#include "core/error.hpp"
#include "support/thesis_field.hpp"

namespace uavca {
namespace {

using testing_support::kThesisField;

PlanRequest east_bound(const std::vector<Track>& intruders) {
  PlanRequest r;
  r.field = &kThesisField;
  r.own = {{250.0, 250.0}, deg_to_rad(90.0)};
  r.own_velocity_mps = {5.0, 0.0};
  r.goal_m = {450.0, 250.0};
  r.intruders = intruders;
  return r;
}

double first_turn(const PlanResult& out, const PlanRequest& r) {
  return wrap_pi(heading_of(out.path_m.front() - r.own.position) - r.own.heading_rad);
}

TEST(OrcaParams, TableNamesEveryParameterWithItsDefault) {
  const auto infos = OrcaParams::table().describe(OrcaParams{});
  std::set<std::string> names;
  for (const ParamInfo& p : infos) {
    names.insert(p.name);
    EXPECT_EQ(p.name.rfind("orca.", 0), 0u) << p.name;
    EXPECT_FALSE(p.doc.empty()) << p.name;
  }
  EXPECT_EQ(names, (std::set<std::string>{"orca.time_horizon_s", "orca.radius_m",
                                          "orca.neighbor_distance_m", "orca.max_neighbors"}));
  // Every default is valid, and combined discs keep UAVs well clear of the 4.11 m crash.
  EXPECT_NO_THROW(OrcaParams::table().check(OrcaParams{}));
  EXPECT_GT(2.0 * OrcaParams{}.radius_m, 3.0 * 4.11);
}

TEST(OrcaPlanner, RejectsParametersOutOfRange) {
  OrcaParams zero_radius;
  zero_radius.radius_m = 0.0;
  EXPECT_THROW(OrcaPlanner{zero_radius}, InputError);
  OrcaParams no_neighbours;
  no_neighbours.max_neighbors = 0;
  EXPECT_THROW(OrcaPlanner{no_neighbours}, InputError);
  OrcaParams negative_horizon;
  negative_horizon.time_horizon_s = -1.0;
  EXPECT_THROW(OrcaPlanner{negative_horizon}, InputError);
  OrcaParams nan_range;
  nan_range.neighbor_distance_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(OrcaPlanner{nan_range}, InputError);
}

TEST(OrcaPlanner, UnconstrainedGoesStraightToTheGoal) {
  OrcaPlanner planner{OrcaParams{}};
  const PlanRequest alone = east_bound({});
  const PlanResult out = planner.plan(alone);
  EXPECT_EQ(out.status, PlanStatus::kPlanned);
  EXPECT_EQ(out.path_m, std::vector<Vec2>{alone.goal_m});
  // An intruder 60 m north flying alongside constrains nothing.
  const std::vector<Track> alongside{{{250.0, 310.0}, {5.0, 0.0}}};
  const PlanRequest r = east_bound(alongside);
  const PlanResult out2 = planner.plan(r);
  EXPECT_EQ(out2.path_m, std::vector<Vec2>{r.goal_m});
  EXPECT_EQ(out2.nodes_expanded, 1u);
}

TEST(OrcaPlanner, HeadOnTurnsRightWithAFlyablePlanThatEndsAtTheGoal) {
  OrcaPlanner planner{OrcaParams{}};
  const std::vector<Track> head_on{{{320.0, 250.0}, {-5.0, 0.0}}};
  const PlanRequest r = east_bound(head_on);
  const PlanResult out = planner.plan(r);
  ASSERT_EQ(out.status, PlanStatus::kPlanned);
  ASSERT_GE(out.path_m.size(), 2u);
  EXPECT_EQ(out.path_m.back(), r.goal_m);
  const double turn = first_turn(out, r);
  EXPECT_GT(turn, 0.0);  // clockwise: to the right, south
  EXPECT_LE(turn, r.spec.max_turn_rate_rad_s * r.step_s + 1e-12);
  // The points before the goal lie along one heading, a step's travel apart.
  Vec2 from = r.own.position;
  for (std::size_t k = 0; k + 1 < out.path_m.size(); ++k) {
    EXPECT_NEAR(distance(from, out.path_m[k]), r.spec.speed_mps * r.step_s, 1e-9);
    EXPECT_NEAR(wrap_pi(heading_of(out.path_m[k] - from) - r.own.heading_rad), turn, 1e-9);
    from = out.path_m[k];
  }
}

TEST(OrcaPlanner, NonCooperativeIntruderLeavesTheWholeAvoidanceToOwn) {
  const std::vector<Track> head_on{{{320.0, 250.0}, {-5.0, 0.0}}};
  OrcaPlanner planner{OrcaParams{}};
  PlanRequest r = east_bound(head_on);
  const std::vector<Intent> cooperative(1);
  r.intruder_intents = cooperative;
  const PlanResult shared = planner.plan(r);
  const double half = planner.last_half_planes().at(0).violation_mps(r.own_velocity_mps);
  // No intents at all: every intruder counts as cooperative.
  r.intruder_intents = {};
  (void)planner.plan(r);
  EXPECT_NEAR(planner.last_half_planes().at(0).violation_mps(r.own_velocity_mps), half, 1e-12);
  std::vector<Intent> silent(1);
  silent[0].is_cooperative = false;
  r.intruder_intents = silent;
  const PlanResult alone = planner.plan(r);
  const double whole = planner.last_half_planes().at(0).violation_mps(r.own_velocity_mps);
  EXPECT_GT(half, 0.0);
  EXPECT_NEAR(whole, 2.0 * half, 1e-9);
  // Taking all of it, own turns at least as hard.
  EXPECT_GE(first_turn(alone, r), first_turn(shared, r) - 1e-12);
}

TEST(OrcaPlanner, ConsidersOnlyTheNearestNeighboursWithinRange) {
  std::vector<Track> crowd;
  for (int i = 0; i < 30; ++i) crowd.push_back({{250.0 + 10.0 * i, 300.0}, {-5.0, 0.0}});
  OrcaParams params;
  params.max_neighbors = 5;
  OrcaPlanner planner{params};
  const PlanRequest r = east_bound(crowd);
  const PlanResult out = planner.plan(r);
  EXPECT_EQ(out.nodes_expanded, 5u);
  EXPECT_EQ(planner.last_half_planes().size(), 5u);
  params.neighbor_distance_m = 55.0;  // (250, 300) to (270, 300) only: 50, 51, 54 m
  OrcaPlanner near{params};
  EXPECT_EQ(near.plan(r).nodes_expanded, 3u);
}

TEST(OrcaPlanner, SameRequestSamePlanOnAReusedInstance) {
  std::vector<Track> crowd;
  for (int i = 0; i < 40; ++i) {
    crowd.push_back({{200.0 + 7.0 * (i % 8), 220.0 + 13.0 * (i / 8)}, {double(i % 3) - 1.0, -3.0}});
  }
  OrcaPlanner reused{OrcaParams{}};
  const PlanRequest r = east_bound(crowd);
  const PlanResult first = reused.plan(r);
  (void)reused.plan(east_bound({}));
  const PlanResult again = reused.plan(r);
  OrcaPlanner fresh{OrcaParams{}};
  EXPECT_EQ(first.path_m, again.path_m);
  EXPECT_EQ(first.path_m, fresh.plan(r).path_m);
}

}  // namespace
}  // namespace uavca
