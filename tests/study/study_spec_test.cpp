// The grid's fixed order, its ids and its shards, against lists written out by hand.
#include "study/study_spec.hpp"

#include <gtest/gtest.h>

#include <set>

#include "core/error.hpp"
#include "sim/preset.hpp"
#include "study/study_plan.hpp"
#include "study/study_presets.hpp"

namespace uavca {
namespace {

StudySpec small_grid() {
  StudySpec spec;
  spec.planners = {"none", "astar-conservative"};
  spec.uav_counts = {2, 4};
  spec.fields_m = {500.0, 1000.0};
  spec.scenarios = 2;
  return spec;
}

std::vector<std::string> ids(const std::vector<RunKey>& runs) {
  std::vector<std::string> out;
  for (const auto& r : runs) out.push_back(r.id());
  return out;
}

TEST(StudyGrid, RunsComeFieldThenUavsThenScenarioThenPlanner) {
  const std::vector<std::string> expected = {
      "f0500-n02-s000-none", "f0500-n02-s000-astar-conservative",
      "f0500-n02-s001-none", "f0500-n02-s001-astar-conservative",
      "f0500-n04-s000-none", "f0500-n04-s000-astar-conservative",
      "f0500-n04-s001-none", "f0500-n04-s001-astar-conservative",
      "f1000-n02-s000-none", "f1000-n02-s000-astar-conservative",
      "f1000-n02-s001-none", "f1000-n02-s001-astar-conservative",
      "f1000-n04-s000-none", "f1000-n04-s000-astar-conservative",
      "f1000-n04-s001-none", "f1000-n04-s001-astar-conservative"};
  EXPECT_EQ(ids(enumerate_runs(small_grid())), expected);
}

TEST(StudyGrid, CoursesComeInTheGivenOrderEachByEveryPlanner) {
  StudySpec spec = small_grid();
  Scenario three;
  three.field = {800.0, 10.0};
  three.uavs.resize(3);
  Scenario five;
  five.field = {600.0, 10.0};
  five.uavs.resize(5);
  spec.courses = {{"zulu", 1, three}, {"alpha", 2, five}};
  const auto runs = enumerate_runs(spec);
  EXPECT_EQ(ids(runs), (std::vector<std::string>{"c-zulu-none", "c-zulu-astar-conservative",
                                                 "c-alpha-none", "c-alpha-astar-conservative"}));
  EXPECT_EQ(runs[2].uavs, 5);
  EXPECT_EQ(runs[2].field_m, 600.0);
  EXPECT_EQ(runs[2].scenario, 1);                  // the course's place, which scenario_of looks up
  EXPECT_EQ(scenario_seed_of(spec, runs[3]), 2u);  // a course's number is its digest
}

TEST(StudyGrid, ShardsPartitionTheGridByIndex) {
  const auto all = enumerate_runs(small_grid());
  std::multiset<std::string> seen;
  for (int k = 1; k <= 3; ++k) {
    const auto mine = shard_of(all, k, 3);
    // Shard k holds grid indices k-1, k+2, k+5, ...
    ASSERT_EQ(mine.size(), k == 1 ? 6u : 5u);
    for (std::size_t j = 0; j < mine.size(); ++j)
      EXPECT_EQ(mine[j], all[3 * j + std::size_t(k - 1)]);
    for (const auto& r : mine) seen.insert(r.id());
  }
  const auto every = ids(all);
  EXPECT_EQ(seen, std::multiset<std::string>(every.begin(), every.end()));
  EXPECT_EQ(runs_of(small_grid(), {2, 3}), shard_of(all, 2, 3));
  EXPECT_EQ(runs_of(small_grid(), {}), all);
}

TEST(StudyGrid, EveryPlannerAndFieldFliesTheSameScenarioOfAnIndex) {
  const StudySpec spec = small_grid();
  const Preset preset = preset_by_name("thesis");
  const RunKey a{500.0, 4, 1, "none", ""};
  const RunKey b{500.0, 4, 1, "astar-conservative", ""};
  EXPECT_EQ(scenario_seed_of(spec, a), scenario_seed_of(spec, b));
  EXPECT_EQ(scenario_seed_of(spec, a), scenario_seed_of(spec, {1000.0, 2, 1, "none", ""}));
  EXPECT_NE(scenario_seed_of(spec, a), scenario_seed_of(spec, {500.0, 4, 0, "none", ""}));
  const Scenario sa = scenario_of(spec, preset, a);
  const Scenario sb = scenario_of(spec, preset, b);
  ASSERT_EQ(sa.uavs.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(sa.uavs[i].start.x, sb.uavs[i].start.x);
    EXPECT_EQ(sa.uavs[i].start.y, sb.uavs[i].start.y);
  }
  // SPEC 2's nesting: the 2-UAV scenario is the first two UAVs of the 4-UAV one.
  const Scenario two = scenario_of(spec, preset, {500.0, 2, 1, "none", ""});
  ASSERT_EQ(two.uavs.size(), 2u);
  EXPECT_EQ(two.uavs[1].start.x, sa.uavs[1].start.x);
}

TEST(StudyGrid, CheckingSortsUavCountsAndNamesWhatIsWrong) {
  StudySpec spec = small_grid();
  spec.uav_counts = {8, 2, 8, 4};
  check_grid(spec);
  EXPECT_EQ(spec.uav_counts, (std::vector<int>{2, 4, 8}));

  const auto message = [](auto change) {
    StudySpec s = small_grid();
    change(s);
    try {
      check_grid(s);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message([](StudySpec& s) { s.planners.clear(); }),
            "--planners: give at least one planner");
  EXPECT_EQ(message([](StudySpec& s) {
              s.uav_counts = {2, 0};
            }),
            "--uavs: every UAV count must be at least 1, got 0");
  EXPECT_EQ(message([](StudySpec& s) {
              s.fields_m = {500.0, -1.0};
            }),
            "--fields: a field size must be positive");
  EXPECT_EQ(message([](StudySpec& s) { s.scenarios = 0; }), "--scenarios must be at least 1");
}

TEST(StudyPresets, TheComparisonPresetFillsOnlyWhatTheCallerLeft) {
  const std::vector<std::string> every = {"none", "orca", "dijkstra"};
  StudySpec spec = small_grid();
  spec.preset = "compare";
  std::string out = "results";
  apply_study_preset(spec, {}, every, out);
  EXPECT_EQ(spec.planners, every);
  EXPECT_EQ(spec.uav_counts, (std::vector<int>{2, 4, 8, 16, 32}));
  EXPECT_EQ(out, "results-compare");

  spec = small_grid();
  spec.preset = "compare";
  out = "mine";
  apply_study_preset(spec, {true, true, true}, every, out);
  EXPECT_EQ(spec.planners, small_grid().planners);
  EXPECT_EQ(spec.uav_counts, small_grid().uav_counts);
  EXPECT_EQ(out, "mine");

  spec = small_grid();
  spec.preset = "thesis";
  out = "results";
  apply_study_preset(spec, {}, every, out);
  EXPECT_EQ(spec.planners, small_grid().planners);
  EXPECT_EQ(out, "results");
}

}  // namespace
}  // namespace uavca
