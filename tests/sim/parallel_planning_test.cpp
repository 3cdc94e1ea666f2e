// Planning a decision step's re-plans on several threads changes nothing but the planning
// times: on a crowded field (enough re-plans in a step to go parallel), every planner that
// plans independently gives the same metrics, the same trajectories and the same plans on 1
// and 3 threads; a planner that reads claimed paths is asked in order whatever the count.
#include <gtest/gtest.h>

#include <string>

#include "core/angle.hpp"
#include "io/result_json.hpp"
#include "planners/registry.hpp"
#include "sim/simulator.hpp"
#include "world/generator.hpp"

namespace uavca {
namespace {

nlohmann::json without_times(const RunMetrics& m) {
  nlohmann::json j = metrics_to_json(m);
  for (const char* key : {"plan_time_ms_p50", "plan_time_ms_p99", "plan_time_ms_max"}) j.erase(key);
  return j;
}

void expect_same_traces(const Trace& a, const Trace& b, const std::string& what) {
  ASSERT_EQ(a.samples.size(), b.samples.size()) << what;
  for (std::size_t u = 0; u < a.samples.size(); ++u) {
    ASSERT_EQ(a.samples[u].size(), b.samples[u].size()) << what << " u" << u;
    for (std::size_t k = 0; k < a.samples[u].size(); ++k) {
      const TraceSample& x = a.samples[u][k];
      const TraceSample& y = b.samples[u][k];
      ASSERT_TRUE(x.time_s == y.time_s && x.position_m.x == y.position_m.x &&
                  x.position_m.y == y.position_m.y && x.heading_rad == y.heading_rad &&
                  x.phase == y.phase)
          << what << " u" << u << " sample " << k;
    }
  }
  ASSERT_EQ(a.plans.size(), b.plans.size()) << what;
  for (std::size_t k = 0; k < a.plans.size(); ++k) {
    EXPECT_EQ(a.plans[k].time_s, b.plans[k].time_s) << what;
    EXPECT_EQ(a.plans[k].uav, b.plans[k].uav) << what;
    ASSERT_EQ(a.plans[k].path_m.size(), b.plans[k].path_m.size()) << what;
    for (std::size_t p = 0; p < a.plans[k].path_m.size(); ++p) {
      EXPECT_TRUE(a.plans[k].path_m[p].x == b.plans[k].path_m[p].x &&
                  a.plans[k].path_m[p].y == b.plans[k].path_m[p].y)
          << what << " plan " << k;
    }
  }
}

TEST(ParallelPlanning, TheSameRunOnAnyNumberOfThreads) {
  // 160 UAVs at 160 per km^2: scores of them re-plan in every decision step.
  Preset preset;
  preset.sim.max_time_s = 12.0;
  const Scenario scenario =
      generate_scenario({1000.0, 5.0}, {5.0, deg_to_rad(22.0)}, 160, 7, preset.generator);
  for (const std::string planner :
       {"none", "astar-conservative", "astar-aggressive", "orca", "sipp", "dsas", "cooperative"}) {
    const auto factory = find_planner(planner)->configure({});
    const RunOutput one = simulate(scenario, preset, factory, {planner, true, 1});
    EXPECT_GT(one.metrics.planner_calls, 12 * 32) << planner << ": too few re-plans to go parallel";
    for (const int threads : {3}) {  // more threads than cores: the most interleaving
      const RunOutput many = simulate(scenario, preset, factory, {planner, true, threads});
      const std::string what = planner + " on " + std::to_string(threads) + " threads";
      EXPECT_EQ(without_times(many.metrics), without_times(one.metrics)) << what;
      expect_same_traces(*many.trace, *one.trace, what);
    }
  }
}

TEST(ParallelPlanning, OnlyPlannersThatPlanIndependentlySaySo) {
  for (const std::string planner :
       {"none", "astar-conservative", "astar-aggressive", "orca", "sipp", "dsas"}) {
    EXPECT_TRUE(find_planner(planner)->configure({})().plans_independently()) << planner;
  }
  // Cooperative planning is prioritised: each UAV plans around the claims made before it.
  EXPECT_FALSE(find_planner("cooperative")->configure({})().plans_independently());
}

}  // namespace
}  // namespace uavca
