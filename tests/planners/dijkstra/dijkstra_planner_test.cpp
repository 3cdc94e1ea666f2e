// Dijkstra's algorithm on the thesis's space-time grid: the shortest flown path by the grid's
// own move lengths (worked out by hand in free air), never longer than either heuristic's path
// on the same request (it is optimal on the same graph, they are not), found by expanding at
// least as many nodes, and flown clear of an intruder in the simulator (checked by sampling the
// flown chords, not by the grid's rule).
#include "planners/dijkstra/dijkstra_planner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/angle.hpp"
#include "core/error.hpp"
#include "core/rng.hpp"
#include "planners/astar/astar_planner.hpp"
#include "planners/registry.hpp"
#include "sim/simulator.hpp"
#include "sim/test_support.hpp"
#include "support/thesis_field.hpp"

namespace uavca {
namespace {

using testing_support::kThesisField;

PlanRequest request(Vec2 own_m, double heading_rad, Vec2 goal_m, std::span<const Track> intruders) {
  PlanRequest r;
  r.field = &kThesisField;
  r.step_s = 1.0;
  r.own = {own_m, heading_rad};
  r.own_velocity_mps = heading_unit(heading_rad) * r.spec.speed_mps;
  r.goal_m = goal_m;
  r.intruders = intruders;
  return r;
}

// The path's length from the centre of the UAV's cell through its points: the grid's moves.
double flown_cells(const PlanRequest& r, const PlanResult& p) {
  Vec2 at = kThesisField.center_of(kThesisField.cell_of(r.own.position));
  double m = 0.0;
  for (const Vec2 q : p.path_m) {
    const Vec2 centre = kThesisField.center_of(kThesisField.cell_of(q));
    m += distance(at, centre);
    at = centre;
  }
  return m / kThesisField.cell_m;
}

DijkstraParams budget(int nodes) {
  DijkstraParams p;
  p.node_budget = nodes;
  return p;
}

TEST(Dijkstra, InFreeAirTheShortestPathByTheGridsMoves) {
  // Heading east at cell (20, 20)'s centre, the goal at (30, 24): with turns of 45 degrees a
  // move, the shortest is 6 straight moves and 4 diagonal ones (one turn each way), 6 + 4
  // sqrt 2 cells, whatever their order.
  const Vec2 own = kThesisField.center_of({20, 20});
  const Vec2 goal = kThesisField.center_of({30, 24});
  DijkstraPlanner planner(budget(1000000));
  const PlanRequest r = request(own, kPi / 2, goal, {});
  const PlanResult p = planner.plan(r);
  ASSERT_EQ(p.status, PlanStatus::kPlanned);
  EXPECT_NEAR(flown_cells(r, p), 6.0 + 4.0 * std::numbers::sqrt2, 1e-9);
  EXPECT_EQ(p.path_m.back(), goal);
}

TEST(Dijkstra, NeverLongerThanEitherHeuristicAndNeverCheaperToFind) {
  // Random encounters in the thesis field: an intruder crossing near the own path. Where both
  // searches find a plan, Dijkstra's is no longer (it is the shortest on the same graph of
  // cells, headings and steps, with the same dangerous grids) and took at least as many nodes.
  Rng rng(19);
  int compared = 0, strictly_more_nodes = 0;
  for (int k = 0; k < 60; ++k) {
    const Vec2 own{rng.uniform(150, 350), rng.uniform(150, 350)};
    const double heading = rng.uniform(0, 2 * kPi);
    const Vec2 goal = own + heading_unit(heading + rng.uniform(-0.5, 0.5)) * rng.uniform(40, 90);
    const Vec2 meet = own + heading_unit(heading) * 30.0;
    const double from = rng.uniform(0, 2 * kPi);
    const std::vector<Track> intruders{
        {meet + heading_unit(from) * 40.0, heading_unit(from) * -5.0}};
    const PlanRequest r = request(own, heading, goal, intruders);
    DijkstraPlanner dijkstra(budget(1000000));
    const PlanResult d = dijkstra.plan(r);
    for (const HeuristicKind kind : {HeuristicKind::kConservative, HeuristicKind::kAggressive}) {
      AstarParams params;
      params.node_budget = 1000000;
      AstarPlanner astar(kind, params);
      const PlanResult a = astar.plan(r);
      if (d.status != PlanStatus::kPlanned || a.status != PlanStatus::kPlanned) continue;
      ++compared;
      EXPECT_LE(flown_cells(r, d), flown_cells(r, a) + 1e-9) << "encounter " << k;
      EXPECT_GE(d.nodes_expanded, a.nodes_expanded) << "encounter " << k;
      if (d.nodes_expanded > a.nodes_expanded) ++strictly_more_nodes;
    }
  }
  EXPECT_GE(compared, 60);
  EXPECT_GT(strictly_more_nodes, compared / 2) << "the heuristics prune";
}

TEST(Dijkstra, ARunOutBudgetIsAFallbackNotAnException) {
  DijkstraPlanner planner(budget(50));
  const PlanRequest r =
      request(kThesisField.center_of({20, 20}), kPi / 2, kThesisField.center_of({80, 20}), {});
  const PlanResult p = planner.plan(r);
  EXPECT_EQ(p.status, PlanStatus::kBudgetExhausted);
  EXPECT_LE(p.nodes_expanded, 50u);
}

TEST(Dijkstra, IsInTheRegistryWithItsOwnKeys) {
  const PlannerEntry* e = find_planner("dijkstra");
  ASSERT_NE(e, nullptr);
  EXPECT_TRUE(e->plans_independently);
  EXPECT_EQ(e->family, PlannerFamily::kPathPlanner);
  EXPECT_TRUE(e->accepts("dijkstra.node_budget"));
  EXPECT_FALSE(e->accepts("node_budget")) << "A*'s key, not Dijkstra's";
  EXPECT_FALSE(e->accepts("dijkstra.alpha")) << "no heuristic, no weights";
  const std::vector<ParamOverride> bad{{"dijkstra.node_budget", "0"}};
  EXPECT_THROW((void)e->configure(bad), InputError);
}

// Closest approach of two UAVs over their flown samples, by sampling each tick's chords.
double sampled_min_separation(const Trace& t) {
  double least = 1e9;
  for (std::size_t k = 0; k + 1 < t.samples[0].size() && k + 1 < t.samples[1].size(); ++k) {
    for (int j = 0; j <= 20; ++j) {
      const double f = j / 20.0;
      const Vec2 a = t.samples[0][k].position_m * (1 - f) + t.samples[0][k + 1].position_m * f;
      const Vec2 b = t.samples[1][k].position_m * (1 - f) + t.samples[1][k + 1].position_m * f;
      least = std::min(least, distance(a, b));
    }
  }
  return least;
}

TEST(Dijkstra, FliesAHeadOnEncounterClear) {
  const Scenario s =
      testing_support::scenario({testing_support::uav("a", {100, 250}, {{400, 250}}),
                                 testing_support::uav("b", {400, 250}, {{100, 250}})});
  const Preset preset;
  const RunOutput out = simulate(s, preset, find_planner("dijkstra")->configure({}),
                                 {"dijkstra", /*record_trace=*/true});
  EXPECT_EQ(out.metrics.crashes, 0);
  EXPECT_EQ(out.metrics.missions_completed, 2);
  EXPECT_GT(out.metrics.planner_calls, 0);
  EXPECT_GT(sampled_min_separation(*out.trace), preset.sim.crash_distance_m);
}

}  // namespace
}  // namespace uavca
