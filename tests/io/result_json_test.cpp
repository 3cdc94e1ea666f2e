// A run's metrics as JSON, with every key SPEC 8 names.
#include "io/result_json.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace uavca {
namespace {

RunMetrics sample_metrics() {
  RunMetrics m;
  m.planner = "astar-conservative";
  m.uav_count = 4;
  m.crashes = 1;
  m.crashed_uavs = 2;
  m.conflicts = 17;
  m.survival_rate = 0.5;
  m.deviation_ratio_mean = 1.07;
  m.deviation_ratio_max = 1.2;
  m.min_separation_m = 3.5;
  m.missions_completed = 2;
  m.planner_calls = 40;
  m.plan_time_ms_p50 = 0.12;
  m.plan_time_ms_p99 = 0.8;
  m.nodes_expanded = 1234;
  m.fallbacks = 3;
  m.crash_events.push_back({12.3, "u0", "u2", {100.0, 200.0}, 2.5});
  UavOutcome u;
  u.id = "u0";
  u.crashed = true;
  u.crash_time_s = 12.3;
  m.uavs.push_back(u);
  return m;
}

TEST(MetricsToJson, HasEverySpec8Key) {
  const nlohmann::json j = metrics_to_json(sample_metrics());
  for (const char* key : {"crashes", "crashed_uavs", "conflicts", "survival_rate",
                          "deviation_ratio_mean", "min_separation_m", "missions_completed",
                          "planner_calls", "plan_time_ms_p50", "plan_time_ms_p99", "fallbacks"}) {
    ASSERT_TRUE(j.contains(key)) << key;
    EXPECT_TRUE(j[key].is_number()) << key;
  }
}

TEST(MetricsToJson, ValuesAreTheMetrics) {
  const nlohmann::json j = metrics_to_json(sample_metrics());
  EXPECT_EQ(j["planner"], "astar-conservative");
  EXPECT_EQ(j["crash_rule"], "distance");  // reports say which rule was used
  EXPECT_EQ(j["crashes"], 1);
  EXPECT_EQ(j["crashed_uavs"], 2);
  EXPECT_EQ(j["conflicts"], 17);
  EXPECT_EQ(j["survival_rate"], 0.5);
  EXPECT_EQ(j["deviation_ratio_mean"], 1.07);
  EXPECT_EQ(j["min_separation_m"], 3.5);
  EXPECT_EQ(j["missions_completed"], 2);
  EXPECT_EQ(j["planner_calls"], 40);
  EXPECT_EQ(j["plan_time_ms_p50"], 0.12);
  EXPECT_EQ(j["plan_time_ms_p99"], 0.8);
  EXPECT_EQ(j["nodes_expanded"], 1234);
  EXPECT_EQ(j["fallbacks"], 3);
  ASSERT_EQ(j["crash_events"].size(), 1u);
  EXPECT_EQ(j["crash_events"][0]["uav_a"], "u0");
  EXPECT_EQ(j["crash_events"][0]["uav_b"], "u2");
  EXPECT_EQ(j["crash_events"][0]["time_s"], 12.3);
  ASSERT_EQ(j["uavs"].size(), 1u);
  EXPECT_EQ(j["uavs"][0]["id"], "u0");
  EXPECT_EQ(j["uavs"][0]["crashed"], true);
  EXPECT_TRUE(j["uavs"][0]["completion_time_s"].is_null());
}

TEST(MetricsToJson, MissingValuesAreNullNotSentinels) {
  RunMetrics m;
  m.min_separation_m = std::numeric_limits<double>::infinity();  // a single UAV
  m.crash_rule = CrashRule::kCell;
  const nlohmann::json j = metrics_to_json(m);
  EXPECT_TRUE(j["min_separation_m"].is_null());
  EXPECT_TRUE(j["deviation_ratio_mean"].is_null());
  EXPECT_EQ(j["crash_rule"], "cell");
  // The output is valid JSON (no inf or nan tokens).
  EXPECT_TRUE(nlohmann::json::accept(j.dump()));
}

}  // namespace
}  // namespace uavca
