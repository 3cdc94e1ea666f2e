#pragma once
// A study (SPEC 6): a grid of configurations (fields x UAV counts x planners x scenarios). Run
// keys come in one fixed order, so shards, resumes and exports agree on what "run i" is.
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "core/params.hpp"
#include "sim/preset.hpp"
#include "world/scenario.hpp"

namespace uavca {

// A scenario a study is given rather than draws: a course file of the test bed.
struct GivenScenario {
  std::string name;          // as run ids spell it: [a-z0-9-]
  std::uint64_t digest = 0;  // of the file's bytes: a changed file is another study
  Scenario scenario;
};

struct StudySpec {
  // Where the given scenarios came from (`--courses`), for study.json and the report.
  std::string courses_folder;
  std::vector<std::string> planners{"none", "astar-conservative", "astar-aggressive"};
  std::vector<int> uav_counts{2, 4, 8, 16};
  std::vector<double> fields_m{500.0, 1000.0};
  int scenarios = 100;
  std::uint64_t seed = 1;
  std::string preset = "thesis";
  std::vector<ParamOverride> overrides;  // --set, as given
  // When given, the study's scenarios are these (planners x courses), not the seeded grid:
  // fields, UAV counts, scenarios and seed do not apply.
  std::vector<GivenScenario> courses;
};

struct RunKey {
  double field_m = 500.0;
  int uavs = 2;
  int scenario = 0;
  std::string planner;
  std::string course;  // the given scenario's name; empty in a seeded grid

  // e.g. "f0500-n16-s007-astar-conservative": sorts in grid order within a planner; a
  // course's run is "c-<course>-<planner>".
  [[nodiscard]] std::string id() const;
  friend bool operator==(const RunKey&, const RunKey&) = default;
};

// Checks the grid (at least one planner and scenario, UAV counts of at least 1, positive
// fields; InputError naming the option otherwise) and sorts the UAV counts, dropping repeats.
void check_grid(StudySpec& spec);

// Every configuration within the limits (core/limits.hpp) before a run starts, and the grid
// itself: its run list is allocated whole.
void check_study_limits(const StudySpec& spec, const Preset& preset);

// Refuses, naming the configuration, a grid whose generator cannot keep its promises for some
// scenario (starts too crowded for their separation, legs too long for the field).
void check_scenarios_can_be_drawn(const StudySpec& spec, const Preset& preset);

// Every run of the grid in its fixed order: field, UAV count, scenario, planner; with courses,
// course (in the given order), planner.
[[nodiscard]] std::vector<RunKey> enumerate_runs(const StudySpec& spec);

// Shard k of n (1-based k): the runs whose grid index i has i % n == k - 1.
[[nodiscard]] std::vector<RunKey> shard_of(const std::vector<RunKey>& runs, int k, int n);

// The seed of scenario s (the same for every field, UAV count and planner).
[[nodiscard]] std::uint64_t scenario_seed(std::uint64_t study_seed, int scenario);

// Scenario s of a field with `uavs` UAVs: the first `uavs` of the largest draw (SPEC 2 nesting).
[[nodiscard]] Scenario study_scenario(const Preset& preset, double field_m, int uavs,
                                      std::uint64_t seed);

// What a run of the study flies, and the number that identifies it: the scenario seed, or a
// given scenario's digest.
[[nodiscard]] Scenario scenario_of(const StudySpec& spec, const Preset& preset, const RunKey& key);
[[nodiscard]] std::uint64_t scenario_seed_of(const StudySpec& spec, const RunKey& key);

// A name as run ids spell it: lower case, every character but [a-z0-9] a '-'.
[[nodiscard]] std::string run_id_name(std::string_view name);

}  // namespace uavca
