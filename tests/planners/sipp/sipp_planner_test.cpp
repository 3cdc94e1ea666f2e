// The `sipp` planner's front: to_plan_result turns a search's poses into the path the simulator
// flies (up to the goal, the goal itself when it is still ahead), the planner keeps its
// separation from each intruder's constant-velocity prediction along the flown path, is
// deterministic, rejects bad parameters, and survives the classic encounters in the simulator.
#include "planners/sipp/sipp_planner.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "core/angle.hpp"
#include "core/error.hpp"
#include "planners/sipp/sipp_plan_path.hpp"
#include "sim/simulator.hpp"
#include "support/thesis_field.hpp"

namespace uavca {
namespace {

using testing_support::kThesisField;

SippState state(Vec2 p, int heading, int leg, double t) {
  SippState s;
  s.position_m = p;
  s.heading = std::int8_t(heading);
  s.leg = std::uint8_t(leg);
  s.time_s = t;
  return s;
}

TEST(ToPlanResult, EndsAtTheGoalWhenItIsAhead) {
  SippPlan plan;
  plan.outcome = SearchOutcome::kFound;
  plan.complete = true;
  plan.nodes_expanded = 17;
  // East (heading 4) along y = 0; the third move passes the goal at (14, 2) within reach.
  plan.states = {state({5, 0}, 4, 0, 1), state({10, 0}, 4, 0, 2), state({12, 0}, 4, 1, 3),
                 state({20, 0}, 4, 1, 4)};
  const PlanResult r = to_plan_result(plan, {14.0, 2.0});
  EXPECT_EQ(r.status, PlanStatus::kPlanned);
  EXPECT_EQ(r.nodes_expanded, 17u);
  const std::vector<Vec2> want{{5, 0}, {10, 0}, {12, 0}, {14, 2}};
  EXPECT_EQ(r.path_m, want);
}

TEST(ToPlanResult, NoTurningBackToAGoalBehind) {
  SippPlan plan;
  plan.outcome = SearchOutcome::kFound;
  plan.complete = true;
  plan.states = {state({5, 0}, 4, 0, 1), state({10, 0}, 4, 1, 2), state({15, 0}, 4, 1, 3)};
  const PlanResult r = to_plan_result(plan, {8.0, 3.0});  // passed: behind the pose
  const std::vector<Vec2> want{{5, 0}, {10, 0}};
  EXPECT_EQ(r.path_m, want);
}

TEST(ToPlanResult, HorizonPlanGoesOnToTheGoal) {
  SippPlan plan;
  plan.outcome = SearchOutcome::kFound;
  plan.complete = true;
  plan.states = {state({5, 0}, 4, 0, 1), state({10, 0}, 4, 0, 2)};
  const PlanResult r = to_plan_result(plan, {300.0, 0.0});
  const std::vector<Vec2> want{{5, 0}, {10, 0}, {300, 0}};
  EXPECT_EQ(r.path_m, want);
}

TEST(ToPlanResult, FallbacksCarryTheirPartialPath) {
  SippPlan plan;
  plan.outcome = SearchOutcome::kBudgetExhausted;
  plan.states = {state({5, 0}, 4, 0, 1), state({10, 0}, 4, 0, 2)};
  PlanResult r = to_plan_result(plan, {300.0, 0.0});
  EXPECT_EQ(r.status, PlanStatus::kBudgetExhausted);
  const std::vector<Vec2> partial{{5, 0}, {10, 0}};
  EXPECT_EQ(r.path_m, partial);
  plan.outcome = SearchOutcome::kExhausted;
  r = to_plan_result(plan, {300.0, 0.0});
  EXPECT_EQ(r.status, PlanStatus::kNoPath);
  EXPECT_EQ(r.path_m, partial);
  // A relaxed (half-radius) plan is a fallback with its full path.
  plan.complete = true;
  r = to_plan_result(plan, {300.0, 0.0});
  EXPECT_EQ(r.status, PlanStatus::kNoPath);
  EXPECT_EQ(r.path_m.back(), (Vec2{300.0, 0.0}));
  plan.states.clear();
  plan.complete = false;
  EXPECT_TRUE(to_plan_result(plan, {300.0, 0.0}).path_m.empty());
}

PlanRequest request(Vec2 own, double heading_rad, Vec2 goal, std::span<const Track> intruders) {
  PlanRequest r;
  r.field = &kThesisField;
  r.own = {own, heading_rad};
  r.own_velocity_mps = heading_unit(heading_rad) * r.spec.speed_mps;
  r.goal_m = goal;
  r.intruders = intruders;
  return r;
}

// Least distance, over the flown path (from the UAV's position through the plan at its speed),
// of the UAV from each intruder's constant-velocity prediction, up to `horizon_s`.
double least_distance_to_predictions(const PlanRequest& r, const PlanResult& plan,
                                     double horizon_s) {
  std::vector<Vec2> points{r.own.position};
  points.insert(points.end(), plan.path_m.begin(), plan.path_m.end());
  double least = std::numeric_limits<double>::infinity();
  double t = 0.0;
  for (std::size_t i = 1; i < points.size() && t < horizon_s; ++i) {
    const double leg_s = distance(points[i - 1], points[i]) / r.spec.speed_mps;
    for (double s = 0.0; s < leg_s && t + s <= horizon_s; s += 0.01) {
      const Vec2 own = points[i - 1] + (points[i] - points[i - 1]) * (s / leg_s);
      for (const Track& k : r.intruders) {
        least = std::min(least, distance(own, k.position_m + k.velocity_mps * (t + s)));
      }
    }
    t += leg_s;
  }
  return least;
}

TEST(SippPlanner, FreeSpacePlanEndsAtTheGoal) {
  SippPlanner planner{SippParams{}};
  const PlanRequest r = request({100.0, 250.0}, deg_to_rad(80.0), {220.0, 260.0}, {});
  const PlanResult p = planner.plan(r);
  EXPECT_EQ(p.status, PlanStatus::kPlanned);
  ASSERT_FALSE(p.path_m.empty());
  EXPECT_EQ(p.path_m.back(), r.goal_m);
  for (const Vec2& q : p.path_m) EXPECT_TRUE(kThesisField.contains(q));
}

TEST(SippPlanner, KeepsTheSeparationFromPredictions) {
  SippParams params;
  params.node_limit = 20000;  // a plan for every encounter: the property, not the budget
  int planned = 0;
  double least = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 12; ++k) {
    if (k == 3) continue;  // the intruder would fly with the UAV, on top of it
    // An intruder met head-on, crossing, or overtaking at a range of angles, timed to meet.
    const double angle = deg_to_rad(30.0 * k);
    const Vec2 meet{200.0, 250.0};
    const Vec2 v = heading_unit(angle) * 5.0;
    const std::vector<Track> intruders{{meet - v * 20.0, v},
                                       {meet + Vec2{40.0, 30.0} - v * 24.0, v}};
    const PlanRequest r = request({100.0, 250.0}, deg_to_rad(95.0), {350.0, 250.0}, intruders);
    SippPlanner planner{params};
    const PlanResult p = planner.plan(r);
    if (p.status != PlanStatus::kPlanned) continue;
    ++planned;
    // The path points are the lattice poses; flown along their chords at the UAV's speed the
    // clock runs a little ahead of the arcs' (the chords are shorter), some decimetres by the
    // end of the horizon. SippSearch's tests check the arcs themselves.
    const double d = least_distance_to_predictions(r, p, params.horizon_s);
    EXPECT_GE(d, params.separation_m - 0.5) << "angle " << 30 * k;
    least = std::min(least, d);
  }
  EXPECT_GE(planned, 10);
  std::printf("[ sipp ] %d of 11 encounters planned, least distance to a prediction %.3f m\n",
              planned, least);
}

TEST(SippPlanner, Deterministic) {
  const std::vector<Track> intruders{{{250.0, 250.0}, {-5.0, 0.0}}, {{200.0, 330.0}, {0.0, -5.0}}};
  const PlanRequest r = request({100.0, 250.0}, deg_to_rad(90.0), {350.0, 250.0}, intruders);
  SippPlanner a{SippParams{}};
  const PlanResult first = a.plan(r);
  const PlanResult again = a.plan(r);
  SippPlanner b{SippParams{}};
  const PlanResult other = b.plan(r);
  EXPECT_EQ(first.status, again.status);
  EXPECT_EQ(first.path_m, again.path_m);
  EXPECT_EQ(first.path_m, other.path_m);
  EXPECT_EQ(first.nodes_expanded, other.nodes_expanded);
}

TEST(SippPlanner, BudgetExhaustedIsAFallbackWithAPath) {
  SippParams params;
  params.node_limit = 5;
  SippPlanner planner{params};
  const std::vector<Track> intruders{{{250.0, 250.0}, {-5.0, 0.0}}};
  const PlanResult p =
      planner.plan(request({100.0, 250.0}, deg_to_rad(95.0), {450.0, 250.0}, intruders));
  EXPECT_EQ(p.status, PlanStatus::kBudgetExhausted);
  EXPECT_TRUE(is_fallback(p.status));
  EXPECT_FALSE(p.path_m.empty());
  EXPECT_GE(p.nodes_expanded, 10u) << "the full search and the relaxed ones";
}

TEST(SippPlanner, RejectsBadParameters) {
  const auto bad = [](auto set) {
    SippParams p;
    set(p);
    return p;
  };
  EXPECT_THROW(SippPlanner{bad([](SippParams& p) { p.separation_m = 0.0; })}, InputError);
  EXPECT_THROW(SippPlanner{bad([](SippParams& p) { p.horizon_s = -1.0; })}, InputError);
  EXPECT_THROW(SippPlanner{bad([](SippParams& p) { p.resolution_m = 0.0; })}, InputError);
  EXPECT_THROW(SippPlanner{bad([](SippParams& p) { p.node_limit = 0; })}, InputError);
  EXPECT_NO_THROW(SippPlanner{SippParams{}});
}

// ---- through the simulator ---------------------------------------------------------------------

UavMission uav(std::string id, Vec2 start, Vec2 waypoint) {
  UavMission m;
  m.id = std::move(id);
  m.start = start;
  m.waypoints = {waypoint};
  return m;
}

struct Encounter {
  std::string name;
  std::vector<UavMission> uavs;
};

void PrintTo(const Encounter& e, std::ostream* os) { *os << e.name; }

class SippEncounter : public testing::TestWithParam<Encounter> {};

// The classic encounters (as tests/planners/apf/encounters_test.cpp flies them): no crash, every
// mission completed, with a modest detour.
TEST_P(SippEncounter, NoCrashAndEveryMissionCompleted) {
  const Encounter& e = GetParam();
  const PlannerFactory factory = [] { return std::make_unique<SippPlanner>(SippParams{}); };
  const Scenario s{{500.0, 5.0}, e.uavs};
  const RunMetrics m = simulate(s, Preset{}, factory, {"sipp", false}).metrics;
  EXPECT_EQ(m.crashes, 0);
  EXPECT_EQ(m.missions_completed, int(e.uavs.size()));
  EXPECT_GT(m.planner_calls, 0);
  EXPECT_GT(m.min_separation_m, 10.0);
  ASSERT_TRUE(m.deviation_ratio_max.has_value());
  EXPECT_LT(*m.deviation_ratio_max, 1.3);
  std::printf("[ sipp ] %s: least separation %.2f m, %ld fallbacks\n", e.name.c_str(),
              m.min_separation_m, long(m.fallbacks));
}

INSTANTIATE_TEST_SUITE_P(
    Classic, SippEncounter,
    testing::Values(
        Encounter{"head_on", {uav("a", {100, 250}, {400, 250}), uav("b", {400, 250}, {100, 250})}},
        // A metre off the line: the symmetry of the exact head-on broken.
        Encounter{"head_on_offset",
                  {uav("a", {100, 250}, {400, 250}), uav("b", {400, 251}, {100, 251})}},
        Encounter{"crossing", {uav("a", {100, 250}, {400, 250}), uav("c", {250, 100}, {250, 400})}},
        Encounter{"four_way",
                  {uav("a", {100, 250}, {400, 250}), uav("b", {400, 250}, {100, 250}),
                   uav("c", {250, 100}, {250, 400}), uav("d", {250, 400}, {250, 100})}}),
    [](const testing::TestParamInfo<Encounter>& info) { return info.param.name; });

}  // namespace
}  // namespace uavca
