// What the UAV flies of a plan: the autopilot's pure pursuit (sim/autopilot.hpp), tick by tick,
// along the A* planner's plans. The flyable form's plans are flown within a fraction of a metre
// of the planned track, well inside the margin the swept rule keeps beyond the crash distance
// (danger_clearance_m - crash_distance_m = 3.89 m; measured 2.9 m at worst); the thesis's grid
// form's plans are not (17 m).
// The distance is measured here, from each flown position to the nearest point of the plan's
// polyline.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/angle.hpp"
#include "core/rng.hpp"
#include "planners/astar/astar_planner.hpp"
#include "sim/autopilot.hpp"
#include "sim/sim_params.hpp"
#include "support/segment_distance.hpp"
#include "support/thesis_field.hpp"

namespace uavca {
namespace {

using testing_support::polyline_distance;

using testing_support::kThesisField;

// The farthest the UAV strays from its plan while flying it, over random plans with intruders
// on its way: it flies the plan by pursuit until within the acceptance radius of the plan's end.
double worst_straying_m(Motion motion, HeuristicKind kind) {
  AstarParams params;
  params.motion = motion;
  params.danger_model = DangerModel::kSwept;
  params.node_budget = 20000;
  AstarPlanner planner(kind, params);
  const SimParams sim;
  Rng rng(5);
  double worst = 0.0;
  for (int e = 0; e < 40; ++e) {
    UavMission m;
    m.id = "own";
    m.start = {rng.uniform(150, 350), rng.uniform(150, 350)};
    m.heading_rad = rng.uniform(0, 2 * kPi);
    const Vec2 goal = m.start + heading_unit(*m.heading_rad + rng.uniform(-2.5, 2.5)) * 120.0;
    m.waypoints = {goal};
    std::vector<Track> intruders;
    for (int i = 0; i < 3; ++i) {
      const Vec2 meet = m.start + (goal - m.start) * rng.uniform(0.2, 0.8);
      const Vec2 v = heading_unit(rng.uniform(0, 2 * kPi)) * 5.0;
      const Track t{meet - v * (distance(m.start, meet) / 5.0), v};
      if (distance(t.position_m, m.start) > 20.0) intruders.push_back(t);
    }
    PlanRequest r;
    r.field = &kThesisField;
    r.step_s = 1.0;
    r.own = {m.start, *m.heading_rad};
    r.spec = m.spec;
    r.own_velocity_mps = heading_unit(*m.heading_rad) * m.spec.speed_mps;
    r.goal_m = goal;
    r.intruders = intruders;
    const PlanResult plan = planner.plan(r);
    if (plan.status != PlanStatus::kPlanned) continue;
    std::vector<Vec2> line{m.start};
    line.insert(line.end(), plan.path_m.begin(), plan.path_m.end());
    Autopilot a;
    a.pose = {m.start, *m.heading_rad};
    a.leg_from = m.start;
    a.pursuit = PathPursuit(line);
    for (int k = 0; k < 3000 && distance(a.pose.position, goal) > sim.acceptance_radius_m; ++k) {
      a.pose = a.fly(kThesisField, m, sim).pose;
      worst = std::max(worst, polyline_distance(a.pose.position, line));
    }
  }
  return worst;
}

TEST(FlownPlan, TheFlyableFormIsFlownWithinTheSweptMargin) {
  const double margin_m = AstarParams{}.danger_clearance_m - SimParams{}.crash_distance_m;
  for (const HeuristicKind kind : {HeuristicKind::kConservative, HeuristicKind::kAggressive}) {
    const double flyable = worst_straying_m(Motion::kFlyable, kind);
    const double grid = worst_straying_m(Motion::kGrid, kind);
    std::printf("worst straying from the plan: flyable %.2f m, grid %.2f m\n", flyable, grid);
    EXPECT_LT(flyable, margin_m);
    // The grid form's corners and its start from the cell's centre are not flown as planned.
    EXPECT_GT(grid, margin_m);
  }
}

}  // namespace
}  // namespace uavca
