#pragma once
// Stored runs flown again with their traces recorded, for the figures and replays a study
// writes at its end: runs are deterministic, so a stored run's trace is not kept but remade.
// Which runs: the worst run of the study's first avoiding planner (the thesis's Fig. 4.10), and
// each configuration's notable runs (study/study_store.hpp).
#include <optional>
#include <string>
#include <vector>

#include "sim/simulator.hpp"
#include "study/study_runner.hpp"
#include "study/study_store.hpp"

namespace uavca {

struct FlownAgain {
  RunKey key;
  Scenario scenario;
  RunOutput run;  // with its trace
};

// The run of `key` flown again by its planner's factory, with its trace.
[[nodiscard]] FlownAgain fly_again(const RunKey& key, const StudySpec& spec, const Preset& preset,
                                   const PlannerFactories& planners);

// The run for the trajectory figure: the worst stored run of the study's first planner other
// than the baseline `none` (the baseline when it is alone); none when it has no stored run.
[[nodiscard]] std::optional<RunKey> trajectory_run(const StudyStore& store, const StudySpec& spec);

// The store's notable runs of this study's planners (a folder may hold runs of an earlier
// grid's planners too, which this study cannot fly again).
[[nodiscard]] std::vector<NotableRun> replay_runs(const StudyStore& store, const StudySpec& spec);

}  // namespace uavca
