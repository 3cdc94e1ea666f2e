// The `orca` velocity policy on single decisions: its parameters' table and checks, straight to
// the goal when nothing constrains it, a flyable heading (flown as the guidance flies it) when
// something does, the share of the avoidance it takes from cooperative and non-cooperative
// intruders, and its neighbour cap (its work: one half-plane per neighbour).
#include "planners/orca/orca_planner.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "core/angle.hpp"
#include "core/error.hpp"
#include "sim/guidance.hpp"

namespace uavca {
namespace {

PolicyRequest east_bound(const std::vector<Track>& intruders) {
  PolicyRequest r;
  r.own = {{250.0, 250.0}, deg_to_rad(90.0)};
  r.own_velocity_mps = {5.0, 0.0};
  r.goal_m = {450.0, 250.0};
  r.intruders = intruders;
  return r;
}

// The path the guidance flies for the command.
std::vector<Vec2> flown(const PolicyResult& out, const PolicyRequest& r) {
  return command_path(out.command, r.own, r.spec.speed_mps, r.step_s, r.goal_m);
}

double first_turn(const PolicyResult& out, const PolicyRequest& r) {
  return wrap_pi(heading_of(flown(out, r).front() - r.own.position) - r.own.heading_rad);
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
  const PolicyRequest alone = east_bound({});
  const PolicyResult out = planner.command(alone);
  EXPECT_EQ(out.command, VelocityCommand::to_goal());
  EXPECT_EQ(flown(out, alone), std::vector<Vec2>{alone.goal_m});
  EXPECT_EQ(out.work, 0u);
  // An intruder 60 m north flying alongside constrains nothing.
  const std::vector<Track> alongside{{{250.0, 310.0}, {5.0, 0.0}}};
  const PolicyRequest r = east_bound(alongside);
  const PolicyResult out2 = planner.command(r);
  EXPECT_EQ(flown(out2, r), std::vector<Vec2>{r.goal_m});
  EXPECT_EQ(out2.work, 1u);
}

TEST(OrcaPlanner, HeadOnTurnsRightWithAFlyablePlanThatEndsAtTheGoal) {
  OrcaPlanner planner{OrcaParams{}};
  const std::vector<Track> head_on{{{320.0, 250.0}, {-5.0, 0.0}}};
  const PolicyRequest r = east_bound(head_on);
  const PolicyResult out = planner.command(r);
  ASSERT_EQ(out.command.kind, VelocityCommand::Kind::kHeading);
  EXPECT_EQ(out.command.hold_s, 3.0 * r.step_s);
  const std::vector<Vec2> path = flown(out, r);
  ASSERT_EQ(path.size(), 4u);
  EXPECT_EQ(path.back(), r.goal_m);
  const double turn = first_turn(out, r);
  EXPECT_NEAR(wrap_pi(out.command.heading_rad - r.own.heading_rad), turn, 1e-9);
  EXPECT_GT(turn, 0.0);  // clockwise: to the right, south
  EXPECT_LE(turn, r.spec.max_turn_rate_rad_s * r.step_s + 1e-12);
  // The points before the goal lie along one heading, a step's travel apart.
  Vec2 from = r.own.position;
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    EXPECT_NEAR(distance(from, path[k]), r.spec.speed_mps * r.step_s, 1e-9);
    EXPECT_NEAR(wrap_pi(heading_of(path[k] - from) - r.own.heading_rad), turn, 1e-9);
    from = path[k];
  }
}

TEST(OrcaPlanner, NonCooperativeIntruderLeavesTheWholeAvoidanceToOwn) {
  const std::vector<Track> head_on{{{320.0, 250.0}, {-5.0, 0.0}}};
  OrcaPlanner planner{OrcaParams{}};
  PolicyRequest r = east_bound(head_on);
  const std::vector<Intent> cooperative(1);
  r.intruder_intents = cooperative;
  const PolicyResult shared = planner.command(r);
  const double half = planner.last_half_planes().at(0).violation_mps(r.own_velocity_mps);
  // No intents at all: every intruder counts as cooperative.
  r.intruder_intents = {};
  (void)planner.command(r);
  EXPECT_NEAR(planner.last_half_planes().at(0).violation_mps(r.own_velocity_mps), half, 1e-12);
  std::vector<Intent> silent(1);
  silent[0].is_cooperative = false;
  r.intruder_intents = silent;
  const PolicyResult alone = planner.command(r);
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
  const PolicyRequest r = east_bound(crowd);
  const PolicyResult out = planner.command(r);
  EXPECT_EQ(out.work, 5u);
  EXPECT_EQ(planner.last_half_planes().size(), 5u);
  params.neighbor_distance_m = 55.0;  // (250, 300) to (270, 300) only: 50, 51, 54 m
  OrcaPlanner near{params};
  EXPECT_EQ(near.command(r).work, 3u);
}

TEST(OrcaPlanner, SameRequestSamePlanOnAReusedInstance) {
  std::vector<Track> crowd;
  for (int i = 0; i < 40; ++i) {
    crowd.push_back({{200.0 + 7.0 * (i % 8), 220.0 + 13.0 * (i / 8)}, {double(i % 3) - 1.0, -3.0}});
  }
  OrcaPlanner reused{OrcaParams{}};
  const PolicyRequest r = east_bound(crowd);
  const PolicyResult first = reused.command(r);
  (void)reused.command(east_bound({}));
  const PolicyResult again = reused.command(r);
  OrcaPlanner fresh{OrcaParams{}};
  EXPECT_EQ(first.command, again.command);
  EXPECT_EQ(first.command, fresh.command(r).command);
}

}  // namespace
}  // namespace uavca
