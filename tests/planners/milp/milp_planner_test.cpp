// The receding-horizon MILP planner: the model's optimum in cases with a known answer, the
// speed polygon, turn limit and separation in its solutions, the fallback statuses, the joint
// (cooperative) model, and head-on and crossing encounters flown through the simulator.
#include "planners/milp/milp_planner.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "core/angle.hpp"
#include "core/error.hpp"
#include "planners/milp/cbc_solve.hpp"
#include "planners/milp/horizon_model.hpp"
#include "planners/milp/joint_plan.hpp"
#include "planners/milp/manoeuvres.hpp"
#include "sim/simulator.hpp"
#include "support/thesis_field.hpp"

namespace uavca {
namespace {

using testing_support::kThesisField;
const UavSpec kSpec{};
constexpr double kTol = 1e-6;

// The defaults, with only the node budget deciding where a solve stops. The wall-clock safety
// net behind it would make these results depend on the machine's speed: under valgrind, some
// fifty times slower, it cut solves short.
MilpParams by_nodes(MilpParams p = {}) {
  p.time_limit_ms = 1e7;
  return p;
}

// The thesis's 1 s step over 10 s: the numbers below are worked out for it.
MilpParams one_second_steps(SpeedModel speed_model) {
  MilpParams p = by_nodes();
  p.dt_s = 1.0;
  p.horizon_s = 10.0;
  p.speed_model = speed_model;
  return p;
}

MilpAgent agent(Vec2 position, double heading_deg, Vec2 goal) {
  return {position, heading_unit(deg_to_rad(heading_deg)) * kSpec.speed_mps, kSpec, goal};
}

// The model solved from its best candidate manoeuvre, as the planner does.
struct Solved {
  HorizonModel model;
  std::vector<Flight> start;
  MipSolution solution;
};

Solved solve(const std::vector<MilpAgent>& agents, const std::vector<Track>& intruders,
             const MilpParams& params) {
  Solved s;
  // The windows are laid around the candidate that costs least in the model without them.
  MilpParams unwindowed = params;
  if (params.speed_model == SpeedModel::kWindow) {
    unwindowed.speed_model = SpeedModel::kNone;
  }
  const HorizonModel plain = build_horizon_model(agents, intruders, kThesisField, unwindowed);
  double best = kNoBound;
  for (const Flight& f : candidate_manoeuvres(agents[0], params)) {
    const std::vector<Flight> flights{f};
    const auto x = complete_solution(plain, flights);
    if (plain.program.is_feasible(x, 1e-9) && plain.program.objective(x) < best) {
      best = plain.program.objective(x);
      s.start = flights;
    }
  }
  s.model = build_horizon_model(agents, intruders, kThesisField, params, s.start);
  const auto x = complete_solution(s.model, s.start);
  EXPECT_TRUE(s.model.program.is_feasible(x, 1e-9));
  s.solution = solve_with_cbc(s.model.program, {params.node_limit, params.time_limit_ms}, x);
  return s;
}

void expect_rows_hold(const Solved& s) {
  ASSERT_TRUE(has_solution(s.solution.outcome));
  EXPECT_TRUE(s.model.program.is_feasible(s.solution.values, kTol));
}

// The flight the model promises: within the speed circle, never slower than its minimum speed,
// and no turn sharper than the turn rate allows over one step.
void expect_flyable(const Solved& s, const MilpAgent& a, const MilpParams& params) {
  const double speed = a.spec.speed_mps;
  const double chord = 2.0 * speed * std::sin(a.spec.max_turn_rate_rad_s * params.dt_s / 2.0);
  Vec2 previous = a.velocity_mps / norm(a.velocity_mps) * speed;
  const Flight flown = planned_velocities(s.model, s.solution.values, 0);
  for (std::size_t k = 0; k < flown.size(); ++k) {
    const Vec2 v = flown[k];
    EXPECT_LE(norm(v), speed + kTol) << "step " << k;
    if (params.speed_model == SpeedModel::kFaces) {
      EXPECT_GE(norm(v), speed * std::cos(kPi / params.polygon_sides) - kTol) << "step " << k;
    } else if (params.speed_model == SpeedModel::kWindow) {
      const Vec2 ref = s.start[0][k] / norm(s.start[0][k]);
      EXPECT_GE(dot(v, ref), speed * std::cos(deg_to_rad(params.window_deg)) - kTol)
          << "step " << k;
    }
    EXPECT_LE(norm(v - previous), chord + kTol) << "step " << k;
    previous = v;
  }
}

double chebyshev(Vec2 a, Vec2 b) { return std::max(std::abs(a.x - b.x), std::abs(a.y - b.y)); }

// 250 m left at the end, plus 0.1 of 295, 290, ... 255 m at the nine steps before.
constexpr double kFreeFlightCost = 250.0 + 0.1 * (9 * 300.0 - 5.0 * 45.0);

class SpeedModels : public ::testing::TestWithParam<SpeedModel> {};

TEST_P(SpeedModels, FreeFlightEndsStraightAtTheGoalAtFullSpeed) {
  const MilpParams params = one_second_steps(GetParam());
  const std::vector<MilpAgent> agents{agent({100, 250}, 90, {400, 250})};
  const Solved s = solve(agents, {}, params);
  expect_rows_hold(s);
  expect_flyable(s, agents[0], params);
  EXPECT_EQ(s.solution.outcome, MipOutcome::kOptimal);
  const auto path = planned_positions(s.model, s.solution.values, 0);
  ASSERT_EQ(path.size(), 10u);
  for (std::size_t k = 0; k < path.size(); ++k) {
    EXPECT_NEAR(path[k].x, 100.0 + 5.0 * double(k + 1), 1e-6);
    EXPECT_NEAR(path[k].y, 250.0, 1e-6);
  }
  EXPECT_NEAR(s.solution.objective, kFreeFlightCost, 1e-6);
}

TEST_P(SpeedModels, FreeFlightTurnsTowardAnOffsetGoal) {
  const MilpParams params = one_second_steps(GetParam());
  // Goal 60 degrees right of the heading, far away: the UAV turns, then flies straight at it
  // (the 1-norm is measured along the goal line, not along the field's axes).
  const Vec2 start{250, 100};
  const Vec2 goal = start + heading_unit(deg_to_rad(60.0)) * 300.0;
  const std::vector<MilpAgent> agents{agent(start, 0, goal)};
  const Solved s = solve(agents, {}, params);
  expect_rows_hold(s);
  expect_flyable(s, agents[0], params);
  const auto path = planned_positions(s.model, s.solution.values, 0);
  EXPECT_NEAR(rad_to_deg(heading_of(path[9] - path[8])), 60.0, 3.0);
}

// An intruder crossing from the south would meet the UAV at (150, 250) at the horizon's end;
// one sitting still on the straight line 80 m ahead would be 30 m away there.
const std::vector<std::vector<Track>> kBlockers{{{{150, 200}, {0, 5}}}, {{{180, 250}, {0, 0}}}};

TEST_P(SpeedModels, IntruderOnTheStraightLineSeparatedAtEveryStep) {
  const MilpParams params = one_second_steps(GetParam());
  const std::vector<MilpAgent> agents{agent({100, 250}, 90, {400, 250})};
  for (const auto& intruders : kBlockers) {
    const Solved s = solve(agents, intruders, params);
    expect_rows_hold(s);
    expect_flyable(s, agents[0], params);
    EXPECT_LT(max_intrusion_m(s.model, s.solution.values), 1e-6);
    const auto path = planned_positions(s.model, s.solution.values, 0);
    for (std::size_t k = 0; k < path.size(); ++k) {
      const Vec2 q = intruders[0].position_m + intruders[0].velocity_mps * double(k + 1);
      EXPECT_GE(chebyshev(path[k], q), params.separation_m - 1e-6) << "step " << k + 1;
    }
    // Dearer than free flight, and no dearer than the manoeuvre it started from.
    const auto start = complete_solution(s.model, s.start);
    EXPECT_GT(s.solution.objective, kFreeFlightCost + 1.0);
    EXPECT_LE(s.solution.objective, s.model.program.objective(start) + 1e-6);
    // The detour of a 60 degree turn away and back costs less than 100 (worked out by hand:
    // the end point falls 25 m short along the line and 43 m off it, plus the stage terms).
    EXPECT_LT(s.solution.objective, kFreeFlightCost + 100.0);
  }
}

INSTANTIATE_TEST_SUITE_P(Milp, SpeedModels,
                         ::testing::Values(SpeedModel::kFaces, SpeedModel::kWindow),
                         [](const auto& info) {
                           return info.param == SpeedModel::kFaces ? "faces" : "window";
                         });

TEST(MilpModel, WithoutAMinimumSpeedTheUavPlansToWait) {
  // Why the model needs one: free to slow down, the UAV waits for the crossing intruder.
  const MilpParams params = one_second_steps(SpeedModel::kNone);
  const std::vector<MilpAgent> agents{agent({100, 250}, 90, {400, 250})};
  const Solved s = solve(agents, kBlockers[0], params);
  expect_rows_hold(s);
  double slowest = kNoBound;
  for (const Vec2 v : planned_velocities(s.model, s.solution.values, 0)) {
    slowest = std::min(slowest, norm(v));
  }
  EXPECT_LT(slowest, 0.5 * kSpec.speed_mps);
}

TEST(MilpModel, FarIntrudersAddNoDisjunctions) {
  const MilpParams params = one_second_steps(SpeedModel::kWindow);
  const std::vector<MilpAgent> agents{agent({100, 250}, 90, {400, 250})};
  const std::vector<Track> far{{{400, 400}, {0, -5}}};
  const HorizonModel m = build_horizon_model(agents, far, kThesisField, params);
  EXPECT_TRUE(m.separations.empty());
  EXPECT_EQ(m.program.integer_columns(), 0);
}

TEST(MilpModel, EveryCandidateManoeuvreIsFlyable) {
  for (const SpeedModel sm : {SpeedModel::kFaces, SpeedModel::kWindow}) {
    MilpParams params;
    params.speed_model = sm;
    const MilpAgent a = agent({250, 250}, 30, {100, 100});
    MilpParams plain = params;
    plain.speed_model = sm == SpeedModel::kWindow ? SpeedModel::kNone : sm;
    const std::vector<MilpAgent> agents{a};
    const HorizonModel m = build_horizon_model(agents, {}, kThesisField, plain);
    const auto candidates = candidate_manoeuvres(a, params);
    EXPECT_GE(candidates.size(), 15u);
    for (const Flight& f : candidates) {
      const std::vector<Flight> flights{f};
      EXPECT_TRUE(m.program.is_feasible(complete_solution(m, flights), 1e-9));
    }
  }
}

PlanRequest request(const Pose& own, Vec2 goal, std::span<const Track> intruders) {
  PlanRequest r;
  r.field = &kThesisField;
  r.own = own;
  r.spec = kSpec;
  r.own_velocity_mps = heading_unit(own.heading_rad) * kSpec.speed_mps;
  r.goal_m = goal;
  r.intruders = intruders;
  return r;
}

TEST(MilpPlanner, PlansAroundACrossingIntruderToTheGoal) {
  const MilpParams params = by_nodes();
  MilpPlanner planner{params};
  const PlanResult r =
      planner.plan(request({{100, 250}, deg_to_rad(90)}, {400, 250}, kBlockers[0]));
  EXPECT_EQ(r.status, PlanStatus::kPlanned);
  ASSERT_EQ(r.path_m.size(), std::size_t(params.steps()) + 1);
  EXPECT_EQ(r.path_m.back(), (Vec2{400, 250}));
  // It turned off the straight line.
  EXPECT_GT(std::abs(r.path_m[r.path_m.size() - 2].y - 250.0), 5.0);
}

TEST(MilpPlanner, APathReachingTheGoalEndsThere) {
  MilpPlanner planner{one_second_steps(SpeedModel::kWindow)};
  const PlanResult r = planner.plan(request({{100, 250}, deg_to_rad(90)}, {120, 250}, {}));
  EXPECT_EQ(r.status, PlanStatus::kPlanned);
  // Straight at it, cut one step short of it, then the goal itself: not the loop the model
  // flies afterwards (it cannot stop there).
  ASSERT_GE(r.path_m.size(), 2u);
  EXPECT_LT(r.path_m.size(), 10u);
  EXPECT_EQ(r.path_m.back(), (Vec2{120, 250}));
  for (std::size_t k = 0; k + 1 < r.path_m.size(); ++k) {
    EXPECT_NEAR(r.path_m[k].y, 250.0, 1e-6);
    EXPECT_LT(r.path_m[k].x, 120.0);
    if (k > 0) {
      EXPECT_GT(r.path_m[k].x, r.path_m[k - 1].x);
    }
  }
}

// Head-on, 20 m apart: no turn-rate-limited UAV keeps a 35 m square clear. Separation is soft,
// so the model is never infeasible; this is its infeasible case.
const std::vector<Track> kTooClose{{{120, 250}, {-5, 0}}};

TEST(MilpPlanner, UnavoidableIntrusionIsAFallbackWithTheLeastIntrusivePath) {
  const PlanRequest req = request({{100, 250}, deg_to_rad(90)}, {400, 250}, kTooClose);
  // Proving that no plan keeps the separation takes a few thousand nodes: no path.
  MilpParams generous;
  generous.node_limit = 100000;
  generous.time_limit_ms = 1e6;
  MilpPlanner proving{generous};
  const PlanResult proved = proving.plan(req);
  EXPECT_EQ(proved.status, PlanStatus::kNoPath);
  EXPECT_EQ(proved.path_m.size(), std::size_t(generous.steps()));  // the horizon, not the goal
  // Within the default budget it is not proved: the budget ran out, the best plan so far kept.
  MilpPlanner budgeted{by_nodes()};
  const PlanResult cut = budgeted.plan(req);
  EXPECT_EQ(cut.status, PlanStatus::kBudgetExhausted);
  EXPECT_EQ(cut.path_m.size(), std::size_t(generous.steps()));
}

TEST(MilpPlanner, ZeroBudgetIsBudgetExhausted) {
  MilpParams params;
  params.node_limit = 0;
  params.time_limit_ms = 0.0;
  MilpPlanner planner{params};
  const PlanResult r = planner.plan(request({{100, 250}, deg_to_rad(90)}, {400, 250}, kTooClose));
  EXPECT_EQ(r.status, PlanStatus::kBudgetExhausted);
  // The best start it had, still the least intrusive candidate manoeuvre.
  EXPECT_EQ(r.path_m.size(), std::size_t(params.steps()));
}

TEST(MilpPlanner, SameRequestSamePlan) {
  const std::vector<Track> intruders{{{150, 200}, {0, 5}}, {{200, 260}, {-5, 0}}};
  const PlanRequest req = request({{100, 250}, deg_to_rad(80)}, {400, 250}, intruders);
  MilpPlanner a{by_nodes()};
  MilpPlanner b{by_nodes()};
  const PlanResult ra = a.plan(req);
  const PlanResult rb = b.plan(req);
  EXPECT_EQ(ra.status, rb.status);
  EXPECT_EQ(ra.path_m, rb.path_m);
  EXPECT_EQ(ra.nodes_expanded, rb.nodes_expanded);
}

TEST(MilpPlanner, PrintsNothing) {
  MilpParams params = by_nodes();
  params.speed_model = SpeedModel::kFaces;
  params.node_limit = 20;
  MilpPlanner planner{params};
  const std::vector<Track> intruders{{{150, 200}, {0, 5}}, {{120, 250}, {-5, 0}}};
  ::testing::internal::CaptureStdout();
  const PlanResult r = planner.plan(request({{100, 250}, deg_to_rad(90)}, {400, 250}, intruders));
  EXPECT_EQ(::testing::internal::GetCapturedStdout(), "");
  EXPECT_FALSE(r.path_m.empty());
}

TEST(MilpParams, TableChecksNamesAndRanges) {
  const auto& table = MilpParams::table();
  MilpParams p;
  EXPECT_THROW(table.set(p, "milp.horizon_s", "-1"), InputError);
  EXPECT_THROW(table.set(p, "milp.dt_s", "0"), InputError);
  EXPECT_THROW(table.set(p, "milp.polygon_sides", "3"), InputError);
  EXPECT_THROW(table.set(p, "milp.node_limit", "1.5"), InputError);
  EXPECT_THROW(table.set(p, "milp.speed_model", "fast"), InputError);
  EXPECT_THROW(table.set(p, "horizon_s", "10"), InputError);
  table.set(p, "milp.horizon_s", "6");
  table.set(p, "milp.dt_s", "1");
  table.set(p, "milp.cooperative", "true");
  table.set(p, "milp.speed_model", "faces");
  EXPECT_EQ(p.steps(), 6);
  EXPECT_TRUE(p.cooperative);
  EXPECT_EQ(p.speed_model, SpeedModel::kFaces);
  for (const auto& info : table.describe(MilpParams{})) {
    EXPECT_EQ(info.name.rfind("milp.", 0), 0u) << info.name;
    EXPECT_FALSE(info.doc.empty()) << info.name;
    EXPECT_FALSE(info.value.empty()) << info.name;
  }
}

TEST(JointPlan, HeadOnPairSeparatedByOneModel) {
  const MilpParams params = by_nodes();
  const std::vector<MilpAgent> agents{agent({200, 250}, 90, {400, 250}),
                                      agent({300, 250}, 270, {100, 250})};
  const JointPlan plan = solve_joint(agents, {}, kThesisField, params);
  ASSERT_TRUE(has_solution(plan.outcome));
  ASSERT_EQ(plan.paths_m.size(), 2u);
  EXPECT_LT(plan.max_intrusion_m, 1e-6);
  for (std::size_t k = 0; k < plan.paths_m[0].size(); ++k) {
    EXPECT_GE(chebyshev(plan.paths_m[0][k], plan.paths_m[1][k]), params.separation_m - 1e-6);
  }
  EXPECT_GT(plan.binaries, 0);
  // The tie-break: each passes to its own right (a north of b, heading east).
  EXPECT_LT(plan.paths_m[0].back().y, plan.paths_m[1].back().y);
}

std::vector<MilpAgent> ring(int n) {
  // n UAVs 60 m from the centre, all heading for the opposite side.
  std::vector<MilpAgent> agents;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * kPi * i / n;
    const Vec2 p = Vec2{250, 250} + Vec2{std::cos(a), std::sin(a)} * 60.0;
    agents.push_back({p, (Vec2{250, 250} - p) / 12.0, kSpec, Vec2{500, 500} - p});
  }
  return agents;
}

TEST(JointPlan, ModelGrowsWithThePairsOfAgents) {
  const MilpParams params = by_nodes();
  const auto two = solve_joint(ring(2), {}, kThesisField, params);
  const auto four = solve_joint(ring(4), {}, kThesisField, params);
  ASSERT_TRUE(has_solution(four.outcome));
  ASSERT_EQ(four.paths_m.size(), 4u);
  // One pair against six: every pair meets in the centre.
  EXPECT_GT(four.binaries, 3 * two.binaries);
}

Scenario pair_scenario(Vec2 a_from, Vec2 a_to, Vec2 b_from, Vec2 b_to) {
  Scenario s{{500.0, 5.0}, {}};
  for (const auto& [id, from, to] :
       std::vector<std::tuple<std::string, Vec2, Vec2>>{{"a", a_from, a_to}, {"b", b_from, b_to}}) {
    UavMission m;
    m.id = id;
    m.start = from;
    m.waypoints = {to};
    s.uavs.push_back(m);
  }
  return s;
}

RunMetrics fly(const Scenario& s, const MilpParams& params) {
  const PlannerFactory factory = [params] { return std::make_unique<MilpPlanner>(params); };
  return simulate(s, Preset{}, factory, {"milp", false}).metrics;
}

const Scenario kHeadOn = pair_scenario({100, 250}, {400, 250}, {400, 250}, {100, 250});
const Scenario kCrossing = pair_scenario({100, 250}, {400, 250}, {250, 100}, {250, 400});

TEST(MilpEndToEnd, HeadOnSurvives) {
  const RunMetrics m = fly(kHeadOn, by_nodes());
  EXPECT_EQ(m.crashes, 0);
  EXPECT_EQ(m.missions_completed, 2);
  EXPECT_GT(m.planner_calls, 0);
  EXPECT_GT(m.min_separation_m, 20.0);
}

TEST(MilpEndToEnd, CrossingSurvives) {
  const RunMetrics m = fly(kCrossing, by_nodes());
  EXPECT_EQ(m.crashes, 0);
  EXPECT_EQ(m.missions_completed, 2);
  EXPECT_GT(m.planner_calls, 0);
  EXPECT_GT(m.min_separation_m, 20.0);
}

TEST(MilpEndToEnd, CooperativeAndFaceModelsSurviveHeadOnAndCrossing) {
  MilpParams cooperative = by_nodes();
  cooperative.cooperative = true;
  MilpParams faces = by_nodes();
  faces.speed_model = SpeedModel::kFaces;
  faces.node_limit = 20;
  for (const MilpParams& p : {cooperative, faces}) {
    for (const Scenario* s : {&kHeadOn, &kCrossing}) {
      const RunMetrics m = fly(*s, p);
      EXPECT_EQ(m.crashes, 0);
      EXPECT_EQ(m.missions_completed, 2);
    }
  }
}

}  // namespace
}  // namespace uavca
