// Dynamic Sparse A*: every leg is one the UAV can fly (minimum length, maximum turn), the path
// keeps the separation from the intruders' predicted positions at the times it is flown, the
// budget and bad parameters are handled, and two UAVs running it survive head-on and crossing
// encounters in the simulator.
#include "planners/dsas/dsas_planner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <tuple>
#include <vector>

#include "core/angle.hpp"
#include "core/error.hpp"
#include "planners/dsas/leg_separation.hpp"
#include "sim/simulator.hpp"
#include "support/thesis_field.hpp"

namespace uavca {
namespace {

using testing_support::kThesisField;
constexpr double kEast = 0.5 * kPi;

struct Encounter {
  Vec2 own_m;
  double heading_rad;
  Vec2 goal_m;
  std::vector<Track> intruders;
  UavSpec spec{};
};

PlanRequest request_of(const Encounter& s) {
  PlanRequest r;
  r.field = &kThesisField;
  r.own = {s.own_m, s.heading_rad};
  r.spec = s.spec;
  r.own_velocity_mps = heading_unit(s.heading_rad) * r.spec.speed_mps;
  r.goal_m = s.goal_m;
  r.intruders = s.intruders;
  return r;
}

// The flown polyline: the UAV's position, then the plan.
std::vector<Vec2> polyline(const PlanRequest& r, const PlanResult& plan) {
  std::vector<Vec2> points{r.own.position};
  points.insert(points.end(), plan.path_m.begin(), plan.path_m.end());
  return points;
}

// Every leg is at least the minimum long and turns at most the maximum from the one before
// (the first from the UAV's heading). The last leg into the goal is excepted from the length
// (the goal is where it is) and, within the goal radius, from the turn.
void expect_flyable_legs(const PlanRequest& r, const PlanResult& plan, const DsasParams& p,
                         double max_turn_deg, bool ends_at_goal) {
  const auto points = polyline(r, plan);
  double heading = r.own.heading_rad;
  for (std::size_t i = 1; i < points.size(); ++i) {
    const double length = distance(points[i - 1], points[i]);
    const bool last_into_goal = ends_at_goal && i + 1 == points.size();
    if (!last_into_goal) {
      EXPECT_GE(length, p.min_leg_m - 1e-9) << "leg " << i;
    }
    const double leg_heading = heading_of(points[i] - points[i - 1]);
    const double turn_deg = rad_to_deg(std::abs(wrap_pi(leg_heading - heading)));
    if (!(last_into_goal && length <= p.goal_radius_m)) {
      EXPECT_LE(turn_deg, max_turn_deg + 1e-6) << "leg " << i;
    }
    heading = leg_heading;
  }
}

// Flies the plan at constant speed and checks, every 0.05 s up to the horizon, the distance to
// each intruder's constant-velocity prediction at that time.
void expect_separation(const PlanRequest& r, const PlanResult& plan, double separation_m,
                       double horizon_s) {
  const auto points = polyline(r, plan);
  double t0 = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) {
    const double duration = distance(points[i - 1], points[i]) / r.spec.speed_mps;
    for (double dt = 0.0; dt <= duration && t0 + dt <= horizon_s; dt += 0.05) {
      const Vec2 own = points[i - 1] + (points[i] - points[i - 1]) * (dt / duration);
      for (const Track& t : r.intruders) {
        const Vec2 intruder = t.position_m + t.velocity_mps * (t0 + dt);
        EXPECT_GE(distance(own, intruder), separation_m - 1e-6)
            << "leg " << i << " at t = " << t0 + dt;
      }
    }
    t0 += duration;
  }
}

double path_length(const PlanRequest& r, const PlanResult& plan) {
  const auto points = polyline(r, plan);
  double length = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) length += distance(points[i - 1], points[i]);
  return length;
}

TEST(LegSeparation, ClosestApproachOverTheLegsTimeInterval) {
  // Own flies east along y = 0 from x = 0 to 50 in 10 s.
  const TimedLeg leg{{0, 0}, {50, 0}, 0.0, 10.0};
  // Head-on from x = 100: they meet at x = 50 at t = 10, the leg's end.
  EXPECT_NEAR(closest_distance_on_leg(leg, {{100, 0}, {-5, 0}}, 100.0), 0.0, 1e-9);
  // The same intruder 20 m north: its closest approach is 20 m.
  EXPECT_NEAR(closest_distance_on_leg(leg, {{100, 20}, {-5, 0}}, 100.0), 20.0, 1e-9);
  // Meeting at t = 15, after the leg: closest at the leg's end, 25 m apart.
  EXPECT_NEAR(closest_distance_on_leg(leg, {{125, 0}, {-5, 0}}, 100.0), 25.0, 1e-9);
  // Alongside at the same velocity: the distance never changes.
  EXPECT_NEAR(closest_distance_on_leg(leg, {{0, 7}, {5, 0}}, 100.0), 7.0, 1e-9);
  // The horizon cuts the leg at t = 5: 50 m apart then (own at 25, intruder at 75).
  EXPECT_NEAR(closest_distance_on_leg(leg, {{100, 0}, {-5, 0}}, 5.0), 50.0, 1e-9);
  // A leg that starts after the horizon is not checked.
  const TimedLeg later{{0, 0}, {50, 0}, 20.0, 30.0};
  EXPECT_EQ(closest_distance_on_leg(later, {{0, 0}, {0, 0}}, 10.0),
            std::numeric_limits<double>::infinity());
  // A later leg uses the intruder's position at the leg's start time.
  EXPECT_NEAR(closest_distance_on_leg(later, {{0, -100}, {0, 5}}, 100.0), 0.0, 1e-9);
}

TEST(Dsas, NoIntruderFliesStraightToTheGoal) {
  const DsasParams p;
  DsasPlanner planner(p);
  const Encounter s{{100, 250}, kEast, {301, 250}, {}};
  const PlanRequest r = request_of(s);
  const PlanResult plan = planner.plan(r);
  ASSERT_EQ(plan.status, PlanStatus::kPlanned);
  ASSERT_FALSE(plan.path_m.empty());
  EXPECT_EQ(plan.path_m.back(), s.goal_m);
  for (const Vec2 point : plan.path_m) EXPECT_NEAR(point.y, 250.0, 1e-6);
  EXPECT_NEAR(path_length(r, plan), 201.0, 1e-6);
  expect_flyable_legs(r, plan, p, p.max_turn_deg, true);
  EXPECT_GT(plan.nodes_expanded, 0u);
}

TEST(Dsas, GoalInsideTheGoalRadiusIsFlownToAtOnce) {
  DsasPlanner planner{DsasParams{}};
  // Behind the UAV, 6 m away: no turn limit inside the radius.
  const PlanResult plan = planner.plan(request_of({{100, 250}, kEast, {94, 250}, {}}));
  ASSERT_EQ(plan.status, PlanStatus::kPlanned);
  ASSERT_EQ(plan.path_m.size(), 1u);
  EXPECT_EQ(plan.path_m[0], (Vec2{94, 250}));
}

TEST(Dsas, GoalBehindIsReachedByFlyableLegs) {
  const DsasParams p;
  DsasPlanner planner(p);
  const Encounter s{{250, 250}, kEast, {200, 250}, {}};
  const PlanRequest r = request_of(s);
  const PlanResult plan = planner.plan(r);
  ASSERT_EQ(plan.status, PlanStatus::kPlanned);
  EXPECT_EQ(plan.path_m.back(), s.goal_m);
  expect_flyable_legs(r, plan, p, p.max_turn_deg, true);
}

TEST(Dsas, HeadOnIntruderOnTheDirectLineIsPassedAtTheSeparation) {
  const DsasParams p;
  DsasPlanner planner(p);
  // They would meet at (250, 250) at t = 15 s.
  const Encounter s{{100, 250}, kEast, {400, 250}, {{{400, 250}, {-5, 0}}}};
  const PlanRequest r = request_of(s);
  const PlanResult plan = planner.plan(r);
  ASSERT_EQ(plan.status, PlanStatus::kPlanned);
  EXPECT_EQ(plan.path_m.back(), s.goal_m);
  expect_flyable_legs(r, plan, p, p.max_turn_deg, true);
  expect_separation(r, plan, p.separation_m, p.horizon_s);
  // Rules of the air: heading east, it gives way to the right (south).
  double southmost = 250.0;
  for (const Vec2 point : plan.path_m) southmost = std::min(southmost, point.y);
  EXPECT_LT(southmost, 250.0 - p.separation_m / 2);
  for (const Vec2 point : plan.path_m) EXPECT_LE(point.y, 250.0 + 1e-6);
}

TEST(Dsas, CrossingIntruderIsAvoidedInSpaceAndTime) {
  const DsasParams p;
  DsasPlanner planner(p);
  // The intruder flies north and reaches (250, 250) at t = 30 s, as the UAV would.
  const Encounter s{{100, 250}, kEast, {400, 250}, {{{250, 100}, {0, 5}}}};
  const PlanRequest r = request_of(s);
  const PlanResult plan = planner.plan(r);
  ASSERT_EQ(plan.status, PlanStatus::kPlanned);
  EXPECT_EQ(plan.path_m.back(), s.goal_m);
  expect_flyable_legs(r, plan, p, p.max_turn_deg, true);
  expect_separation(r, plan, p.separation_m, p.horizon_s);
}

TEST(Dsas, SeveralIntrudersAreAllKeptAtTheSeparation) {
  const DsasParams p;
  DsasPlanner planner(p);
  const Encounter s{
      {100, 250},
      kEast,
      {350, 260},
      {{{300, 250}, {-5, 0}}, {{230, 150}, {0, 5}}, {{200, 330}, {0, -3}}, {{180, 250}, {0, 0}}}};
  const PlanRequest r = request_of(s);
  const PlanResult plan = planner.plan(r);
  ASSERT_EQ(plan.status, PlanStatus::kPlanned);
  expect_flyable_legs(r, plan, p, p.max_turn_deg, true);
  expect_separation(r, plan, p.separation_m, p.horizon_s);
}

TEST(Dsas, ParametersShapeTheLegs) {
  DsasParams p;
  p.min_leg_m = 30.0;
  p.max_turn_deg = 30.0;
  p.branches = 3;
  p.separation_m = 50.0;
  DsasPlanner planner(p);
  const Encounter s{{100, 250}, kEast, {400, 250}, {{{400, 250}, {-5, 0}}}};
  const PlanRequest r = request_of(s);
  const PlanResult plan = planner.plan(r);
  ASSERT_EQ(plan.status, PlanStatus::kPlanned);
  expect_flyable_legs(r, plan, p, p.max_turn_deg, true);
  expect_separation(r, plan, p.separation_m, p.horizon_s);
}

TEST(Dsas, TurnConeNarrowsToWhatTheTurnRadiusCanFly) {
  const DsasParams p;
  DsasPlanner planner(p);
  Encounter s{{100, 250}, kEast, {400, 250}, {{{400, 250}, {-5, 0}}}};
  s.spec.max_turn_rate_rad_s = deg_to_rad(5.0);  // radius 57.3 m
  const PlanRequest r = request_of(s);
  const PlanResult plan = planner.plan(r);
  ASSERT_EQ(plan.status, PlanStatus::kPlanned);
  const double flyable_deg =
      rad_to_deg(2.0 * std::atan(p.min_leg_m / (2.0 * s.spec.turn_radius_m())));
  ASSERT_LT(flyable_deg, p.max_turn_deg);
  expect_flyable_legs(r, plan, p, flyable_deg, true);
  expect_separation(r, plan, p.separation_m, p.horizon_s);
}

TEST(Dsas, LegsStayOffTheFieldsEdge) {
  const DsasParams p;
  DsasPlanner planner(p);
  // Heading north along the east edge margin toward a goal in the north-east corner region,
  // with an intruder coming down the same line.
  const Encounter s{{470, 300}, 0.0, {470, 470}, {{{470, 470}, {0, -5}}}};
  const PlanRequest r = request_of(s);
  const PlanResult plan = planner.plan(r);
  ASSERT_FALSE(plan.path_m.empty());
  for (std::size_t i = 0; i + 1 < plan.path_m.size(); ++i) {
    const Vec2 q = plan.path_m[i];
    const double depth = std::min({q.x, q.y, kThesisField.size_m - q.x, kThesisField.size_m - q.y});
    EXPECT_GE(depth, std::min(p.edge_margin_m, 30.0) - 1e-6) << "point " << i;
  }
  expect_separation(r, plan, p.separation_m, p.horizon_s);
}

TEST(Dsas, NodeBudgetExhaustionReturnsASafePartialPath) {
  DsasParams p;
  p.node_budget = 6;
  DsasPlanner planner(p);
  const Encounter s{{100, 250}, kEast, {400, 250}, {{{250, 250}, {-5, 0}}}};
  const PlanRequest r = request_of(s);
  const PlanResult plan = planner.plan(r);
  ASSERT_EQ(plan.status, PlanStatus::kBudgetExhausted);
  EXPECT_EQ(plan.nodes_expanded, 6u);
  ASSERT_FALSE(plan.path_m.empty());
  EXPECT_NE(plan.path_m.back(), s.goal_m);
  expect_flyable_legs(r, plan, p, p.max_turn_deg, false);
  expect_separation(r, plan, p.separation_m, p.horizon_s);
}

TEST(Dsas, IntruderAlreadyInsideTheSeparationIsNotApproachedFurther) {
  const DsasParams p;
  DsasPlanner planner(p);
  // 20 m to the north, flying east beside the UAV: legs may not come closer than 20 m.
  const Encounter s{{100, 250}, kEast, {300, 250}, {{{100, 270}, {5, 0}}}};
  const PlanRequest r = request_of(s);
  const PlanResult plan = planner.plan(r);
  ASSERT_EQ(plan.status, PlanStatus::kPlanned);
  expect_flyable_legs(r, plan, p, p.max_turn_deg, true);
  expect_separation(r, plan, 20.0 - 0.01, p.horizon_s);
}

TEST(Dsas, NoSafeFirstLegFallsBackToTheLegThatKeepsFarthest) {
  const DsasParams p;
  DsasPlanner planner(p);
  // Head-on, 15 m apart and closing at 10 m/s: every leg of the cone closes in.
  const Encounter s{{100, 250}, kEast, {300, 250}, {{{115, 250}, {-5, 0}}}};
  const PlanResult plan = planner.plan(request_of(s));
  ASSERT_EQ(plan.status, PlanStatus::kNoPath);
  ASSERT_EQ(plan.path_m.size(), 1u);
  // The hardest turn of the cone, and to the right (south), both equally far: right first.
  const double turn_deg = rad_to_deg(wrap_pi(heading_of(plan.path_m[0] - s.own_m) - kEast));
  EXPECT_NEAR(std::abs(turn_deg), p.max_turn_deg, 1e-6);
}

TEST(Dsas, BadParametersAreInputErrors) {
  const auto with = [](auto change) {
    DsasParams p;
    change(p);
    return p;
  };
  EXPECT_THROW(DsasPlanner(with([](DsasParams& p) { p.min_leg_m = 0.0; })), InputError);
  EXPECT_THROW(DsasPlanner(with([](DsasParams& p) { p.max_turn_deg = 120.0; })), InputError);
  EXPECT_THROW(DsasPlanner(with([](DsasParams& p) { p.branches = 1; })), InputError);
  EXPECT_THROW(DsasPlanner(with([](DsasParams& p) { p.separation_m = -1.0; })), InputError);
  EXPECT_THROW(DsasPlanner(with([](DsasParams& p) { p.node_budget = 0; })), InputError);
  EXPECT_THROW(DsasPlanner(with([](DsasParams& p) { p.horizon_s = std::nan(""); })), InputError);
  EXPECT_THROW(DsasPlanner(with([](DsasParams& p) { p.closed_cell_m = 25.0; })), InputError);
  EXPECT_NO_THROW(DsasPlanner(DsasParams{}));

  const auto& table = DsasParams::table();
  DsasParams p;
  EXPECT_THROW(table.set(p, "dsas.branches", "1"), InputError);
  EXPECT_THROW(table.set(p, "dsas.branches", "4.5"), InputError);
  EXPECT_THROW(table.set(p, "dsas.max_turn_deg", "nan"), InputError);
  EXPECT_THROW(table.set(p, "dsas.separation_m", "-3"), InputError);
  EXPECT_THROW(table.set(p, "dsas.unknown", "1"), InputError);
  EXPECT_THROW(table.set(p, "min_leg_m", "20"), InputError);  // the prefix is part of the name
  table.set(p, "dsas.min_leg_m", "25");
  EXPECT_EQ(p.min_leg_m, 25.0);
  for (const auto& info : table.describe(DsasParams{})) {
    EXPECT_EQ(info.name.rfind("dsas.", 0), 0u) << info.name;
    EXPECT_FALSE(info.doc.empty()) << info.name;
  }
}

// End to end: two UAVs both running DSAS in the simulator.
RunMetrics fly_pair(Vec2 a_start, Vec2 a_goal, Vec2 b_start, Vec2 b_goal) {
  Scenario s{{500.0, 5.0}, {}};
  for (const auto& [id, start, goal] :
       {std::tuple{"a", a_start, a_goal}, std::tuple{"b", b_start, b_goal}}) {
    UavMission m;
    m.id = id;
    m.start = start;
    m.waypoints = {goal};
    s.uavs.push_back(m);
  }
  const PlannerFactory factory = [] { return std::make_unique<DsasPlanner>(DsasParams{}); };
  return simulate(s, Preset{}, factory, {"dsas", false}).metrics;
}

TEST(DsasEndToEnd, HeadOnPairSurvives) {
  const RunMetrics m = fly_pair({100, 250}, {400, 250}, {400, 250}, {100, 250});
  EXPECT_EQ(m.crashes, 0);
  EXPECT_EQ(m.missions_completed, 2);
  EXPECT_GT(m.planner_calls, 0);
  EXPECT_GE(m.min_separation_m, 30.0);  // not even a conflict
}

TEST(DsasEndToEnd, CrossingPairSurvives) {
  const RunMetrics m = fly_pair({100, 250}, {400, 250}, {250, 100}, {250, 400});
  EXPECT_EQ(m.crashes, 0);
  EXPECT_EQ(m.missions_completed, 2);
  EXPECT_GT(m.planner_calls, 0);
  EXPECT_GE(m.min_separation_m, 30.0);  // not even a conflict
}

}  // namespace
}  // namespace uavca
