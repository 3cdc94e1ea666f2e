// The metric schema against the places that show it: the result JSON holds exactly its keys,
// and the README's metric table names every run metric of it and nothing else; and what a
// planner counted goes to its family's column: nodes_expanded for a path planner, policy_work
// (with its unit) for a velocity policy, the other null.
#include "sim/metric_columns.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "io/result_json.hpp"
#include "sim/world.hpp"
#include "test_support.hpp"

namespace uavca {
namespace {

TEST(MetricColumns, TheResultJsonHoldsExactlyTheSchemasKeys) {
  const Scenario s =
      testing_support::scenario({testing_support::uav("a", {100, 250}, {{400, 250}}),
                                 testing_support::uav("b", {400, 250}, {{100, 250}})});
  const nlohmann::json j = metrics_to_json(testing_support::run(s, "astar-conservative").metrics);
  std::set<std::string> expected{"planner", "crash_events", "uavs"};
  for (const auto& c : run_metric_columns()) expected.insert(std::string(c.json_key));
  std::set<std::string> keys;
  for (const auto& [k, v] : j.items()) keys.insert(k);
  EXPECT_EQ(keys, expected);
  std::set<std::string> uav_expected{"waypoint_passes"};
  for (const auto& c : uav_metric_columns()) {
    if (!c.json_key.empty()) uav_expected.insert(std::string(c.json_key));
  }
  std::set<std::string> uav_keys;
  for (const auto& [k, v] : j["uavs"][0].items()) uav_keys.insert(k);
  EXPECT_EQ(uav_keys, uav_expected);
  EXPECT_TRUE(j["uavs"][0]["crashed"].is_boolean()) << "a bool column is a JSON bool";
  EXPECT_TRUE(j["crashes"].is_number_integer());
}

TEST(MetricColumns, TheReadmesTableNamesEveryRunMetric) {
  std::ifstream in(UAVCA_SOURCE_DIR "/README.md");
  ASSERT_TRUE(in) << "README.md";
  std::stringstream text;
  text << in.rdbuf();
  const std::string readme = text.str();
  const auto start = readme.find("\n## Metrics\n");
  ASSERT_NE(start, std::string::npos);
  const auto end = readme.find("\n## ", start + 1);
  const std::string section = readme.substr(start, end - start);
  // The first cell of each table row: one key or several, each in backticks.
  std::set<std::string> listed;
  std::istringstream lines(section);
  const std::regex key("`([a-z0-9_]+)`");
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("| `", 0) != 0) continue;
    const std::string first = line.substr(0, line.find('|', 1));
    for (std::sregex_iterator it(first.begin(), first.end(), key), stop; it != stop; ++it) {
      listed.insert((*it)[1]);
    }
  }
  std::set<std::string> schema;
  for (const auto& c : run_metric_columns()) schema.insert(std::string(c.json_key));
  EXPECT_EQ(listed, schema);
}

TEST(MetricColumns, NamesAreUniqueAndOnlyThePlanningTimesVary) {
  std::set<std::string_view> names;
  for (const auto& c : run_metric_columns()) {
    EXPECT_TRUE(names.insert(c.name).second) << c.name;
    EXPECT_FALSE(c.description.empty()) << c.name;
    EXPECT_EQ(c.deterministic, c.name.find("plan_time_ms") == std::string_view::npos) << c.name;
  }
  names.clear();
  for (const auto& c : uav_metric_columns()) {
    EXPECT_TRUE(names.insert(c.name).second) << c.name;
    EXPECT_TRUE(c.deterministic) << c.name;
  }
}

// A path planner that expands 5 nodes a call, and a velocity policy that counts 3 "things" a
// call; each flies straight at the goal.
class FiveNodes : public PathPlanner {
 public:
  PlanResult plan(const PlanRequest& r) override {
    PlanResult out;
    out.status = PlanStatus::kPlanned;
    out.path_m = {r.goal_m};
    out.nodes_expanded = 5;
    return out;
  }
};
class ThreeThings : public VelocityPolicy {
 public:
  PolicyResult command(const PolicyRequest&) override { return {VelocityCommand::to_goal(), 3}; }
  std::string_view work_unit() const override { return "things"; }
};

ColumnValue run_column(const RunMetrics& m, std::string_view name) {
  for (const auto& c : run_metric_columns()) {
    if (c.name == name) return c.value(m);
  }
  ADD_FAILURE() << name;
  return {};
}

Scenario head_on() {
  return testing_support::scenario({testing_support::uav("a", {100, 250}, {{400, 250}}),
                                    testing_support::uav("b", {400, 250}, {{100, 250}})});
}

TEST(MetricColumns, WhatAPlannerCountedGoesToItsFamilysColumn) {
  const Preset preset;
  const RunMetrics searched =
      simulate(head_on(), preset, [] { return std::make_unique<FiveNodes>(); }, {"five", false})
          .metrics;
  ASSERT_GT(searched.planner_calls, 0);
  EXPECT_EQ(searched.nodes_expanded, 5 * searched.planner_calls);
  EXPECT_EQ(run_column(searched, "nodes_expanded"), ColumnValue(5 * searched.planner_calls));
  EXPECT_EQ(run_column(searched, "policy_work"), ColumnValue());
  EXPECT_EQ(run_column(searched, "policy_work_unit"), ColumnValue());

  const RunMetrics policy =
      simulate(head_on(), preset, [] { return std::make_unique<ThreeThings>(); }, {"three", false})
          .metrics;
  ASSERT_GT(policy.planner_calls, 0);
  EXPECT_EQ(run_column(policy, "nodes_expanded"), ColumnValue());
  EXPECT_EQ(run_column(policy, "policy_work"), ColumnValue(3 * policy.planner_calls));
  EXPECT_EQ(run_column(policy, "policy_work_unit"), ColumnValue(std::string("things")));
  // ... in the result JSON too, and back.
  const nlohmann::json j = metrics_to_json(policy);
  EXPECT_TRUE(j["nodes_expanded"].is_null());
  EXPECT_EQ(j["policy_work"], 3 * policy.planner_calls);
  EXPECT_EQ(j["policy_work_unit"], "things");
  const RunMetrics back = metrics_from_json(j);
  EXPECT_EQ(back.nodes_expanded, std::nullopt);
  EXPECT_EQ(back.policy_work, policy.policy_work);
  EXPECT_EQ(back.policy_work_unit, "things");

  // A lone UAV never asks its policy: still a velocity policy's run, which counted nothing.
  const Scenario alone =
      testing_support::scenario({testing_support::uav("a", {100, 250}, {{400, 250}})});
  const RunMetrics idle =
      simulate(alone, preset, [] { return std::make_unique<ThreeThings>(); }, {"three", false})
          .metrics;
  EXPECT_EQ(idle.planner_calls, 0);
  EXPECT_EQ(run_column(idle, "nodes_expanded"), ColumnValue());
  EXPECT_EQ(run_column(idle, "policy_work"), ColumnValue(std::int64_t(0)));
}

// The registered planners, each in its family's column, with the unit its entry names.
TEST(MetricColumns, EachRegisteredPlannerCountsInItsFamilysColumn) {
  for (const auto& e : planner_registry()) {
    if (e.name == "milp" || e.name == "astar-adaptive") continue;  // slow, and searches alike
    const RunMetrics m = testing_support::run(head_on(), e.name).metrics;
    ASSERT_GT(m.planner_calls, 0) << e.name;
    if (e.family == PlannerFamily::kVelocityPolicy) {
      EXPECT_EQ(m.nodes_expanded, std::nullopt) << e.name;
      ASSERT_TRUE(m.policy_work.has_value()) << e.name;
      EXPECT_GT(*m.policy_work, 0) << e.name;
      EXPECT_EQ(m.policy_work_unit, e.work_unit) << e.name;
    } else {
      ASSERT_TRUE(m.nodes_expanded.has_value()) << e.name;
      if (e.name != "none") {
        EXPECT_GT(*m.nodes_expanded, 0) << e.name;
      }
      EXPECT_EQ(m.policy_work, std::nullopt) << e.name;
      EXPECT_EQ(run_column(m, "policy_work_unit"), ColumnValue()) << e.name;
    }
  }
}

}  // namespace
}  // namespace uavca
