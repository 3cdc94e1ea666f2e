// The World driven one decision step at a time, as the Python environment and any other driver
// will drive it, against a whole simulate() run of the same scenario: after every step the
// UAVs are where simulate()'s trace has them at that time, the metrics so far are its events
// up to then, and the end is the same run.
#include "sim/world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "planners/registry.hpp"
#include "sim/simulator.hpp"
#include "test_support.hpp"

namespace uavca {
namespace {

using Case = std::tuple<std::string, CrashRule>;

class WorldStepByStep : public ::testing::TestWithParam<Case> {};

TEST_P(WorldStepByStep, IsSimulatesRunStepForStep) {
  const auto& [planner, rule] = GetParam();
  Preset preset;
  preset.sim.crash_rule = rule;
  const Scenario s =
      generate_scenario({500.0, 5.0}, {5.0, deg_to_rad(22.0)}, 16, 3, preset.generator);
  const PlannerFactory factory = find_planner(planner)->configure({});
  const RunOutput whole = simulate(s, preset, factory, {planner, /*record_trace=*/true});
  ASSERT_TRUE(whole.trace);
  const Trace& trace = *whole.trace;

  World world(s, preset, factory, {planner, false});
  int steps = 0;
  std::int64_t conflicts_seen = 0;
  std::size_t crashes_seen = 0;
  while (!world.over()) {
    const double before = world.time_s();
    world.step();
    ++steps;
    const double now = world.time_s();
    EXPECT_LE(now - before, preset.sim.step_s + 1e-9);
    if (!world.over()) {
      EXPECT_NEAR(now - before, preset.sim.step_s, 1e-9);
    }
    // Every UAV still flying is where the trace's sample at this time has it.
    const auto tick = std::size_t(std::lround(now / preset.sim.tick_s));
    for (std::size_t i = 0; i < world.flights().size(); ++i) {
      const FlyingUav& f = world.flights()[i];
      if (!f.airborne) continue;
      ASSERT_LT(tick, trace.samples[i].size());
      const TraceSample& sample = trace.samples[i][tick];
      ASSERT_NEAR(sample.time_s, now, 1e-9);
      EXPECT_EQ(sample.position_m, f.pose().position) << "UAV " << i << " at " << now;
      EXPECT_EQ(sample.phase, f.phase());
    }
    // The metrics so far: the trace's conflicts up to now (those counted at the next decision
    // step, at this time, not yet; the evaluator's, counted at each tick's end, up to this
    // one), and never fewer than before.
    std::int64_t conflicts = 0;
    for (const auto& c : trace.conflicts) {
      const bool counted =
          rule == CrashRule::kSampled ? c.time_s <= now + 1e-9 : c.time_s < now - 1e-9;
      if (counted) conflicts += c.pairs;
    }
    EXPECT_EQ(world.metrics_so_far().conflicts, conflicts) << "at " << now;
    EXPECT_GE(world.metrics_so_far().conflicts, conflicts_seen);
    EXPECT_GE(world.metrics_so_far().crash_events.size(), crashes_seen);
    conflicts_seen = world.metrics_so_far().conflicts;
    crashes_seen = world.metrics_so_far().crash_events.size();
  }
  world.step();  // a step after the end changes nothing
  const RunMetrics stepped = world.finish().metrics;
  const RunMetrics& m = whole.metrics;
  // The draw is crowded enough to matter: without avoidance UAVs crash, with it they re-plan.
  if (planner == "none") {
    EXPECT_GT(m.crashes, 0);
  } else {
    EXPECT_GT(m.planner_calls, 0);
  }
  EXPECT_GT(m.conflicts, 0);
  EXPECT_EQ(stepped.duration_s, m.duration_s);
  EXPECT_EQ(steps, int(std::ceil(m.duration_s / preset.sim.step_s - 1e-9)));
  EXPECT_EQ(stepped.crashes, m.crashes);
  EXPECT_EQ(stepped.conflicts, m.conflicts);
  EXPECT_EQ(stepped.min_separation_m, m.min_separation_m);
  EXPECT_EQ(stepped.planner_calls, m.planner_calls);
  EXPECT_EQ(stepped.nodes_expanded, m.nodes_expanded);
  EXPECT_EQ(stepped.missions_completed, m.missions_completed);
  ASSERT_EQ(stepped.uavs.size(), m.uavs.size());
  for (std::size_t i = 0; i < m.uavs.size(); ++i) {
    EXPECT_EQ(stepped.uavs[i].waypoints_reached, m.uavs[i].waypoints_reached);
    EXPECT_EQ(stepped.uavs[i].distance_flown_m, m.uavs[i].distance_flown_m);
    EXPECT_EQ(stepped.uavs[i].crash_time_s, m.uavs[i].crash_time_s);
  }
}

INSTANTIATE_TEST_SUITE_P(PlannersAndRules, WorldStepByStep,
                         ::testing::Values(Case{"none", CrashRule::kDistance},
                                           Case{"none", CrashRule::kCell},
                                           Case{"none", CrashRule::kSampled},
                                           Case{"astar-conservative", CrashRule::kDistance},
                                           Case{"astar-aggressive", CrashRule::kCell},
                                           Case{"orca", CrashRule::kDistance},
                                           Case{"cooperative", CrashRule::kDistance}),
                         [](const auto& info) {
                           std::string name = std::get<0>(info.param) + "_" +
                                              std::to_string(int(std::get<1>(info.param)));
                           for (char& c : name) {
                             if (c == '-') c = '_';
                           }
                           return name;
                         });

TEST(World, OwnsWhatItFlies) {
  // The scenario and preset it was made from may go; it flies on.
  auto world = [] {
    const Scenario s =
        testing_support::scenario({testing_support::uav("a", {100, 250}, {{400, 250}}),
                                   testing_support::uav("b", {400, 250}, {{100, 250}})});
    return std::make_unique<World>(s, Preset{}, find_planner("astar-conservative")->configure({}),
                                   SimOptions{"astar-conservative"});
  }();
  while (!world->over()) world->step();
  const RunMetrics m = world->finish().metrics;
  EXPECT_EQ(m.crashes, 0);
  EXPECT_EQ(m.missions_completed, 2);
  EXPECT_GT(m.planner_calls, 0);
}

// A UAV heading north from the field's centre, its waypoint far ahead, flown by `planner`.
std::unique_ptr<World> northbound_world(const std::string& planner = "none") {
  const Scenario s =
      testing_support::scenario({testing_support::uav("a", {250, 250}, {{250, 480}})});
  return std::make_unique<World>(s, Preset{}, find_planner(planner)->configure({}),
                                 SimOptions{planner});
}

TEST(WorldSteering, AHeldTurnRateIsTheArcOfThatRate) {
  auto world = northbound_world();
  const double rate = 0.2;  // rad/s, under the 22 deg/s limit
  const std::vector<std::optional<Steering>> steer{Steering::turn(rate)};
  world->step(steer);
  // The circle of radius v / rate, flown for the step (x east, y north, heading clockwise from
  // north): x = (v / w)(1 - cos wt), y = (v / w) sin wt.
  const double r = 5.0 / rate, turned = rate * 1.0;
  const Pose& pose = world->flights()[0].pose();
  EXPECT_NEAR(pose.heading_rad, turned, 1e-12);
  EXPECT_NEAR(pose.position.x, 250.0 + r * (1.0 - std::cos(turned)), 1e-9);
  EXPECT_NEAR(pose.position.y, 250.0 + r * std::sin(turned), 1e-9);
}

TEST(WorldSteering, AHeadingOrATurnBeyondTheLimitIsFlownAtTheLimit) {
  const double limit = deg_to_rad(22.0);
  for (const Steering steering : {Steering::heading(deg_to_rad(90.0)), Steering::turn(3.0)}) {
    auto world = northbound_world();
    const std::vector<std::optional<Steering>> steer{steering};
    world->step(steer);
    EXPECT_NEAR(world->flights()[0].pose().heading_rad, limit, 1e-12);
    world->step(steer);
    EXPECT_NEAR(world->flights()[0].pose().heading_rad, 2.0 * limit, 1e-12);
  }
  // A heading within a step's turn is reached and held.
  auto world = northbound_world();
  const std::vector<std::optional<Steering>> steer{Steering::heading(deg_to_rad(10.0))};
  world->step(steer);
  world->step(steer);
  EXPECT_NEAR(world->flights()[0].pose().heading_rad, deg_to_rad(10.0), 1e-12);
}

TEST(WorldSteering, ASteeredUavsPlannerIsNotAskedAndUnsteeredItFliesOn) {
  const auto head_on = [] {
    const Scenario s =
        testing_support::scenario({testing_support::uav("a", {100, 250}, {{400, 250}}),
                                   testing_support::uav("b", {400, 250}, {{100, 250}})});
    return std::make_unique<World>(s, Preset{}, find_planner("astar-conservative")->configure({}),
                                   SimOptions{"astar-conservative"});
  };
  auto steered = head_on();
  // Each held on its heading (east and west): straight at each other, the planner never asked.
  const std::vector<std::optional<Steering>> hold{Steering::heading(deg_to_rad(90.0)),
                                                  Steering::heading(deg_to_rad(270.0))};
  while (!steered->over()) steered->step(hold);
  const RunMetrics crashed = steered->finish().metrics;
  EXPECT_EQ(crashed.planner_calls, 0);
  EXPECT_EQ(crashed.crashes, 1);

  // Steered for 5 s, then left to the planner: it avoids and both complete.
  auto released = head_on();
  for (int k = 0; k < 5; ++k) released->step(hold);
  while (!released->over()) released->step();
  const RunMetrics m = released->finish().metrics;
  EXPECT_GT(m.planner_calls, 0);
  EXPECT_EQ(m.crashes, 0);
  EXPECT_EQ(m.missions_completed, 2);
}

}  // namespace
}  // namespace uavca
