#pragma once
// Small hand-built scenarios and a one-call run for the simulator tests.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/angle.hpp"
#include "planners/registry.hpp"
#include "sim/simulator.hpp"
#include "support/planner_context.hpp"
#include "world/generator.hpp"

namespace uavca::testing_support {

inline UavMission uav(std::string id, Vec2 start, std::vector<Vec2> waypoints,
                      double speed_mps = 5.0) {
  UavMission m;
  m.id = std::move(id);
  m.start = start;
  m.waypoints = std::move(waypoints);
  m.spec.speed_mps = speed_mps;
  m.spec.max_turn_rate_rad_s = deg_to_rad(22.0);
  return m;
}

inline Scenario scenario(std::vector<UavMission> uavs, double size_m = 500.0) {
  return Scenario{{size_m, 5.0}, std::move(uavs)};
}

inline RunOutput run(const Scenario& s, const std::string& planner, const Preset& preset = {},
                     bool trace = false) {
  const PlannerEntry* entry = find_planner(planner);
  EXPECT_NE(entry, nullptr) << planner;
  return simulate(s, preset, entry->configure({}, test_planner_context()), {planner, trace});
}

// The share of UAVs alive at the end over the first 20 thesis scenarios (seeds 1-20) of a
// configuration: the statistic of the acceptance tests.
inline double survival_over_seeds(const std::string& planner, int uavs, double field_m) {
  const Preset preset;
  int alive = 0, total = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const Scenario s =
        generate_scenario({field_m, 5.0}, {5.0, deg_to_rad(22.0)}, uavs, seed, preset.generator);
    const RunMetrics m = run(s, planner, preset).metrics;
    alive += m.uav_count - m.crashed_uavs;
    total += m.uav_count;
  }
  return double(alive) / total;
}

}  // namespace uavca::testing_support
