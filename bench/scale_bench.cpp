// Scale: wall time per simulated second of the `none` planner at 100, 1,000 and 10,000 UAVs,
// the field sized to keep the density constant (20 km x 20 km for 10,000: the side scales as
// sqrt(N / 10,000), 25 UAVs per km^2). Legs of 1 km so that no mission ends inside the
// simulated time and the traffic stays the same throughout. With the broad phase
// (detect/spatial_grid.hpp) a decision step and a tick cost about linear time in N.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>

#include "core/angle.hpp"
#include "planners/registry.hpp"
#include "sim/simulator.hpp"
#include "world/generator.hpp"

namespace uavca {
namespace {

// The scale goal's field: 10,000 UAVs in 20 km x 20 km.
constexpr double kReferenceUavs = 10000.0;
constexpr double kReferenceField_m = 20000.0;
constexpr double kLeg_m = 1000.0;  // four of them outlast any simulated time below at 5 m/s

void BM_ScaleRun(benchmark::State& state) {
  const int uavs = int(state.range(0));
  const double simulated_s = double(state.range(1));
  Preset preset;
  preset.sim.max_time_s = simulated_s;
  preset.generator.leg_m = kLeg_m;
  const double field_m = kReferenceField_m * std::sqrt(double(uavs) / kReferenceUavs);
  const Scenario scenario =
      generate_scenario({field_m, 5.0}, {5.0, deg_to_rad(22.0)}, uavs, 1, preset.generator);
  const auto factory = find_planner("none")->configure({});
  double flown_s = 0.0;
  double wall_s = 0.0;
  for (auto _ : state) {
    const auto started = std::chrono::steady_clock::now();
    const RunOutput out = simulate(scenario, preset, factory, {"none", false});
    wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    flown_s += out.metrics.duration_s;
    benchmark::DoNotOptimize(out);
  }
  state.counters["field_m"] = field_m;
  state.counters["ms_per_sim_s"] = flown_s > 0.0 ? 1e3 * wall_s / flown_s : 0.0;
}
BENCHMARK(BM_ScaleRun)
    ->Args({100, 60})
    ->Args({1000, 60})
    ->Args({10000, 60})
    ->ArgNames({"uavs", "sim_s"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace uavca
