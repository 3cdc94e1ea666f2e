// A whole thesis run: 16 UAVs in the 500 m field, generated scenarios, wall time per run
// (the target is under 200 ms).
#include <benchmark/benchmark.h>

#include "core/angle.hpp"
#include "planners/registry.hpp"
#include "sim/simulator.hpp"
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

BENCHMARK_CAPTURE(BM_ThesisRun, none, "none")->Apply(run_args);
BENCHMARK_CAPTURE(BM_ThesisRun, conservative, "astar-conservative")->Apply(run_args);
BENCHMARK_CAPTURE(BM_ThesisRun, aggressive, "astar-aggressive")->Apply(run_args);

}  // namespace
}  // namespace uavca
