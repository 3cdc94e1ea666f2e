// Resume at the study level: a study stopped part way and run again ends with exactly the
// runs, and the metrics, of one run straight through; the worker count changes nothing.
#include <gtest/gtest.h>

#include "memory_store.hpp"
#include "planners/registry.hpp"
#include "sim/metric_columns.hpp"
#include "sim/preset.hpp"
#include "study/flown_again.hpp"
#include "study/study_plan.hpp"
#include "study/study_runner.hpp"
#include "study/study_settings.hpp"

namespace uavca {
namespace {

using testing_support::MemoryStore;

StudySpec tiny_grid() {
  StudySpec spec;
  spec.planners = {"none", "astar-conservative"};
  spec.uav_counts = {4};
  spec.fields_m = {500.0};
  spec.scenarios = 3;
  spec.seed = 11;
  return spec;
}

PlannerFactories factories_of(const StudySpec& spec) {
  PlannerFactories out;
  for (const auto& name : spec.planners) out.emplace_back(name, find_planner(name)->configure({}));
  return out;
}

// Runs `which` of the plan's pending runs into the store, as the command does.
void fly(const StudyPlan& plan, const std::vector<std::uint32_t>& which, const StudySpec& spec,
         const Preset& preset, int jobs, StudyStore& store) {
  std::vector<RunKey> runs;
  for (const auto i : which) runs.push_back(plan.runs[i]);
  StudyCallbacks callbacks;
  callbacks.on_batch = [&](std::vector<RunRecord>&& batch) { store.add(batch); };
  run_study(runs, spec, preset, factories_of(spec), jobs, callbacks);
}

// Every deterministic metric of a run (the schema's, so none is left out), as values.
std::vector<ColumnValue> deterministic(const RunMetrics& m) {
  std::vector<ColumnValue> out;
  for (const auto& c : run_metric_columns()) {
    if (c.deterministic) out.push_back(c.value(m));
  }
  return out;
}

void expect_same_runs(const MemoryStore& a, const MemoryStore& b) {
  ASSERT_EQ(a.finished_run_ids(), b.finished_run_ids());
  for (const auto& [id, run] : a.runs) {
    const RunRecord& other = b.runs.at(id);
    EXPECT_EQ(run.scenario_seed, other.scenario_seed) << id;
    EXPECT_EQ(deterministic(run.metrics), deterministic(other.metrics)) << id;
    EXPECT_EQ(run.metrics.uavs.size(), other.metrics.uavs.size()) << id;
  }
}

TEST(StudyResume, AStoppedStudyRunAgainEqualsOneRunStraightThrough) {
  const StudySpec spec = tiny_grid();
  const Preset preset = preset_by_name("thesis");
  const std::string settings = study_settings_json(spec, preset, {});

  MemoryStore whole;
  const StudyPlan all = plan_study(spec, {}, settings, whole);
  ASSERT_EQ(all.runs.size(), 6u);
  ASSERT_EQ(all.pending.size(), 6u);
  fly(all, all.pending, spec, preset, 1, whole);

  MemoryStore stopped;
  const StudyPlan first = plan_study(spec, {}, settings, stopped);
  fly(first, {0, 3, 4}, spec, preset, 2, stopped);  // the study was killed after three runs
  const StudyPlan rest = plan_study(spec, {}, settings, stopped);
  EXPECT_EQ(rest.pending, (std::vector<std::uint32_t>{1, 2, 5}));
  fly(rest, rest.pending, spec, preset, 2, stopped);
  EXPECT_TRUE(plan_study(spec, {}, settings, stopped).pending.empty());
  expect_same_runs(whole, stopped);
}

TEST(StudyResume, ShardsRunApartHoldTheWholeGrid) {
  const StudySpec spec = tiny_grid();
  const Preset preset = preset_by_name("thesis");
  const std::string settings = study_settings_json(spec, preset, {});
  MemoryStore whole;
  const StudyPlan all = plan_study(spec, {}, settings, whole);
  fly(all, all.pending, spec, preset, 2, whole);

  MemoryStore merged;
  for (int k = 1; k <= 4; ++k) {
    MemoryStore shard;
    const StudyPlan plan = plan_study(spec, {k, 4}, settings, shard);
    fly(plan, plan.pending, spec, preset, 1, shard);
    for (const auto& [id, run] : shard.runs) merged.add(std::span(&run, 1));
  }
  expect_same_runs(whole, merged);
}

TEST(StudyResume, AStoreOfOtherSettingsRefusesTheStudy) {
  StudySpec spec = tiny_grid();
  const Preset preset = preset_by_name("thesis");
  MemoryStore store;
  (void)plan_study(spec, {}, study_settings_json(spec, preset, {}), store);
  spec.seed = 12;
  EXPECT_THROW((void)plan_study(spec, {}, study_settings_json(spec, preset, {}), store),
               InputError);
  // A planner's parameter is part of what a run means, too.
  spec.seed = 11;
  EXPECT_THROW(
      (void)plan_study(spec, {}, study_settings_json(spec, preset, {{"alpha", "4"}}), store),
      InputError);
}

// A store written when the A* keys were bare (`alpha`, `motion`: the compare preset's defaults
// and --set's keys as earlier versions recorded them) resumes: its settings read as this
// version's once its keys are named as they are now. Other values still refuse it.
TEST(StudySettings, AStoreWrittenWithTheBareAstarKeysResumes) {
  const StudySpec spec = tiny_grid();
  const Preset preset = preset_by_name("compare");
  Preset bare = preset;
  for (ParamOverride& d : bare.planner_defaults) {
    if (d.key.starts_with("astar.")) d.key = d.key.substr(6);
  }
  ASSERT_NE(bare.planner_defaults.front().key, preset.planner_defaults.front().key);
  const std::string ours = study_settings_json(spec, preset, {{"astar.alpha", "4"}});
  const std::string stored = study_settings_json(spec, bare, {{"alpha", "4"}});
  ASSERT_NE(ours, stored);
  EXPECT_NE(stored.find("\"motion\":\"flyable\""), std::string::npos) << stored;

  EXPECT_EQ(settings_for_store(ours, stored, canonical_planner_key), stored);
  EXPECT_EQ(settings_for_store(ours, "", canonical_planner_key), ours);  // a new store
  EXPECT_EQ(settings_for_store(ours, ours, canonical_planner_key), ours);
  // Another value is another study, which the store refuses, naming the value, not the spelling;
  // without the renaming, the bare keys are other keys.
  const std::string other = study_settings_json(spec, bare, {{"alpha", "5"}});
  EXPECT_EQ(settings_for_store(ours, other, canonical_planner_key), stored);
  const auto same_name = [](std::string_view key) { return std::string(key); };
  EXPECT_EQ(settings_for_store(ours, stored, same_name), ours);
  EXPECT_EQ(settings_for_store(ours, "{not json", canonical_planner_key), ours);

  MemoryStore store;
  const StudyPlan first = plan_study(spec, {}, stored, store);
  fly(first, first.pending, spec, preset, 1, store);
  const StudyPlan again =
      plan_study(spec, {}, settings_for_store(ours, stored, canonical_planner_key), store);
  EXPECT_TRUE(again.pending.empty());
  MemoryStore of_other;
  of_other.bind_settings(other);
  EXPECT_THROW(
      (void)plan_study(spec, {}, settings_for_store(ours, other, canonical_planner_key), of_other),
      InputError);
}

TEST(StudySettings, CoursesReplaceTheSeedWithTheirDigests) {
  StudySpec spec = tiny_grid();
  const Preset preset = preset_by_name("thesis");
  const std::string seeded = study_settings_json(spec, preset, {{"alpha", "4"}});
  EXPECT_NE(seeded.find("\"seed\":\"11\""), std::string::npos) << seeded;
  EXPECT_NE(seeded.find("\"alpha\":\"4\""), std::string::npos) << seeded;
  spec.courses = {{"north", 77, {}}};
  const std::string given = study_settings_json(spec, preset, {});
  EXPECT_EQ(given.find("\"seed\""), std::string::npos) << given;
  EXPECT_NE(given.find("\"courses\":{\"north\":\"77\"}"), std::string::npos) << given;
}

TEST(FlownAgain, TheTrajectoryRunIsTheFirstAvoidingPlannersWorst) {
  StudySpec spec = tiny_grid();
  MemoryStore store;
  store.worst["astar-conservative"] = {500.0, 4, 2, "astar-conservative", ""};
  EXPECT_EQ(trajectory_run(store, spec)->id(), "f0500-n04-s002-astar-conservative");
  spec.planners = {"none"};
  EXPECT_FALSE(trajectory_run(store, spec));  // the baseline alone, with no stored run
  EXPECT_EQ(store.asked_worst, (std::vector<std::string>{"astar-conservative", "none"}));
}

TEST(FlownAgain, ReplaysAreOfThisStudysPlannersOnly) {
  MemoryStore store;
  store.notable = {{{500.0, 4, 0, "none", ""}, "most crashes"},
                   {{500.0, 4, 0, "orca", ""}, "most crashes"},  // an earlier grid's planner
                   {{500.0, 4, 1, "astar-conservative", ""}, "largest deviation"}};
  const auto runs = replay_runs(store, tiny_grid());
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].key.planner, "none");
  EXPECT_EQ(runs[1].why, "largest deviation");
}

TEST(FlownAgain, AStoredRunFlownAgainHasItsMetricsAndATrace) {
  const StudySpec spec = tiny_grid();
  const Preset preset = preset_by_name("thesis");
  MemoryStore store;
  const StudyPlan plan = plan_study(spec, {}, study_settings_json(spec, preset, {}), store);
  fly(plan, plan.pending, spec, preset, 2, store);
  for (const auto& [id, stored] : store.runs) {
    const FlownAgain again = fly_again(stored.key, spec, preset, factories_of(spec));
    ASSERT_TRUE(again.run.trace) << id;
    EXPECT_FALSE(again.run.trace->samples.empty()) << id;
    EXPECT_EQ(deterministic(again.run.metrics), deterministic(stored.metrics)) << id;
  }
}

}  // namespace
}  // namespace uavca
