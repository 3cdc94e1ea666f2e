// A whole thesis run (16 UAVs in the 500 m field, generated scenarios; target under 200 ms of
// wall time) and the whole thesis study.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <thread>

#include "core/angle.hpp"
#include "planners/registry.hpp"
#include "sim/simulator.hpp"
#include "study/study_runner.hpp"
#include "world/generator.hpp"

namespace uavca {
namespace {

void BM_ThesisRun(benchmark::State& state, const char* planner) {
  const Preset preset;
  std::vector<Scenario> scenarios;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    scenarios.push_back(generate_scenario({double(state.range(0)), 5.0}, {5.0, deg_to_rad(22.0)},
                                          int(state.range(1)), seed, preset.generator));
  }
  const auto factory = find_planner(planner)->configure({});
  std::size_t i = 0;
  for (auto _ : state) {
    const RunOutput out =
        simulate(scenarios[i++ % scenarios.size()], preset, factory, {planner, false});
    benchmark::DoNotOptimize(out);
  }
}

void run_args(benchmark::internal::Benchmark* b) {
  b->Args({500, 16})
      ->Args({1000, 16})
      ->ArgNames({"field_m", "uavs"})
      ->Unit(benchmark::kMillisecond);
}

// The whole thesis study (SPEC 6): 2 fields x {2, 4, 8, 16} UAVs x 100 scenarios x {none,
// conservative, aggressive} = 2,400 runs on all cores, without the store (its cost is the
// commits, a few ms a batch). Target: under 60 s on 2 cores.
void BM_ThesisStudy(benchmark::State& state) {
  const Preset preset;
  const StudySpec spec;
  const auto runs = enumerate_runs(spec);
  PlannerFactories factories;
  for (const auto& name : spec.planners)
    factories.emplace_back(name, find_planner(name)->configure({}));
  const int jobs = int(std::max(1u, std::thread::hardware_concurrency()));
  for (auto _ : state) {
    std::size_t stored = 0;
    StudyCallbacks callbacks;
    callbacks.on_batch = [&](std::vector<RunRecord>&& batch) { stored += batch.size(); };
    run_study(runs, spec, preset, factories, jobs, callbacks);
    benchmark::DoNotOptimize(stored);
  }
  state.counters["runs"] = double(runs.size());
  state.counters["runs_per_s"] = benchmark::Counter(
      double(runs.size()) * double(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["jobs"] = jobs;
}
BENCHMARK(BM_ThesisStudy)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

BENCHMARK_CAPTURE(BM_ThesisRun, none, "none")->Apply(run_args);
BENCHMARK_CAPTURE(BM_ThesisRun, conservative, "astar-conservative")->Apply(run_args);
BENCHMARK_CAPTURE(BM_ThesisRun, aggressive, "astar-aggressive")->Apply(run_args);

}  // namespace
}  // namespace uavca
