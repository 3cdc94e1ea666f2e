#pragma once
// Runs a list of study runs on a pool of worker threads. Each run is a pure function of its key
// and the settings (its scenario is generated from its own seed, its planners are fresh), so the
// results are the same for any number of workers; only the planning times differ, being wall
// time. Results reach the caller in batches, on the calling thread, for the store to commit.
#include <functional>
#include <span>
#include <vector>

#include "plan/planner.hpp"
#include "sim/simulator.hpp"
#include "study/run_record.hpp"
#include "study/study_spec.hpp"

namespace uavca {

struct StudyProgress {
  std::size_t done = 0;
  std::size_t total = 0;
  double elapsed_s = 0.0;
};

struct StudyCallbacks {
  // Called on the calling thread with finished runs, in no particular order; a batch is the
  // unit the store commits.
  std::function<void(std::vector<RunRecord>&&)> on_batch;
  std::function<void(const StudyProgress&)> on_progress;
  double batch_period_s = 0.5;
  // When set, every run is flown with its trace recorded and handed here before it is stored,
  // on the worker thread that flew it (so it must be thread-safe); throwing stops the study and
  // the error leaves run_study. Recording a trace changes no metric.
  std::function<void(const RunKey&, const Scenario&, const RunOutput&)> inspect_traced_run;
};

// One factory per planner name, checked before the study starts.
using PlannerFactories = std::vector<std::pair<std::string, PlannerFactory>>;

void run_study(std::span<const RunKey> runs, const StudySpec& spec, const Preset& preset,
               const PlannerFactories& planners, int jobs, const StudyCallbacks& callbacks);

}  // namespace uavca
