// A run's metrics as JSON, with every key SPEC 8 names.
#include "io/result_json.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "core/error.hpp"
#include "sim/metric_columns.hpp"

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

// The JSON is read back by the same schema it is written by: every column of every run and UAV
// comes back as it was, compared column by column through the schema's own getters and, for a
// few, against values written here by hand.
TEST(MetricsFromJson, ReadsBackEveryColumnOfTheSchema) {
  RunMetrics m = sample_metrics();
  m.crash_rule = CrashRule::kSampled;
  m.time_to_complete_s_mean = 77.5;
  m.duration_s = 120.0;
  m.plan_time_ms_max = 2.5;
  m.nodes_expanded.reset();
  m.policy_work = 99;
  m.policy_work_unit = "half-planes";
  m.boundary_clamps = 6;
  UavOutcome v;
  v.id = "u1";
  v.cooperative = false;
  v.completed = true;
  v.completion_time_s = 80.25;
  v.waypoints_reached = 3;
  v.waypoints_total = 3;
  v.distance_flown_m = 410.5;
  v.straight_length_m = 400.0;
  v.deviation_ratio = 1.02625;
  v.planner_calls = 12;
  v.fallbacks = 1;
  v.waypoint_passes = {{10.0, 1.5}, {20.0, 0.25}};
  m.uavs.push_back(v);

  const RunMetrics back = metrics_from_json(metrics_to_json(m));
  EXPECT_EQ(back.planner, m.planner);
  for (const auto& c : run_metric_columns()) {
    EXPECT_EQ(c.value(back), c.value(m)) << c.name;
  }
  ASSERT_EQ(back.uavs.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    for (const auto& c : uav_metric_columns()) {
      EXPECT_EQ(c.value(back.uavs[i]), c.value(m.uavs[i])) << c.name << " of UAV " << i;
    }
  }
  EXPECT_EQ(back.crash_rule, CrashRule::kSampled);
  EXPECT_EQ(back.nodes_expanded, std::nullopt);
  EXPECT_EQ(back.policy_work, 99);
  EXPECT_FALSE(back.uavs[1].cooperative);
  EXPECT_EQ(back.uavs[1].completion_time_s, 80.25);
  EXPECT_EQ(back.uavs[1].waypoint_passes.size(), 2u);
  EXPECT_EQ(back.crash_events.size(), 1u);
  // One UAV: no separation, which is null in the JSON and infinite again once read.
  RunMetrics lone;
  lone.min_separation_m = std::numeric_limits<double>::infinity();
  EXPECT_EQ(metrics_from_json(metrics_to_json(lone)).min_separation_m,
            std::numeric_limits<double>::infinity());
}

TEST(MetricsFromJson, AMissingKeyOrANullWhereNoneMayBeIsMalformed) {
  const nlohmann::json good = metrics_to_json(sample_metrics());
  const auto message_of = [](const nlohmann::json& j) -> std::string {
    try {
      (void)metrics_from_json(j);
    } catch (const InputError& e) {
      return e.what();
    }
    return "(accepted)";
  };
  nlohmann::json missing = good;
  missing.erase("conflicts");
  EXPECT_NE(message_of(missing).find("conflicts"), std::string::npos) << message_of(missing);
  nlohmann::json null_count = good;
  null_count["crashes"] = nullptr;
  EXPECT_NE(message_of(null_count).find("crashes"), std::string::npos) << message_of(null_count);
  nlohmann::json bad_rule = good;
  bad_rule["crash_rule"] = "nearby";
  EXPECT_NE(message_of(bad_rule).find("nearby"), std::string::npos) << message_of(bad_rule);
  nlohmann::json null_id = good;
  null_id["uavs"][0]["id"] = nullptr;
  EXPECT_NE(message_of(null_id).find("id"), std::string::npos) << message_of(null_id);
  nlohmann::json null_mean = good;  // optional: null is fine
  null_mean["deviation_ratio_mean"] = nullptr;
  EXPECT_EQ(message_of(null_mean), "(accepted)");
}

}  // namespace
}  // namespace uavca
