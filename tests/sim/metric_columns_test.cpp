// The metric schema against the places that show it: the result JSON holds exactly its keys,
// and the README's metric table names every run metric of it and nothing else.
#include "sim/metric_columns.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "io/result_json.hpp"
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

}  // namespace
}  // namespace uavca
