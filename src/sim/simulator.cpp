#include "sim/simulator.hpp"

#include <cmath>

#include "core/limits.hpp"

namespace uavca {

void check_run_limits(std::size_t uavs, const Field& field, const SimParams& sim, bool tracing) {
  check_limit(Limit::kUavs, double(uavs), "UAVs in the scenario");
  check_field_limits(field, "the scenario's field");
  check_limit(Limit::kTimeS, sim.max_time_s, "max_time_s");
  const double ticks = std::ceil(sim.max_time_s / sim.tick_s);
  check_limit(Limit::kTicks, ticks, "ticks in a run (max_time_s / tick_s)");
  if (tracing) {
    check_limit(Limit::kTraceSamples, ticks * double(uavs),
                "trace samples (UAVs x ticks, 40 bytes each)");
  }
}

RunOutput simulate(const Scenario& scenario, const Preset& preset,
                   const PlannerFactory& make_planner, const SimOptions& options) {
  check_run_limits(scenario.uavs.size(), scenario.field, preset.sim, options.record_trace);
  World world(scenario, preset, make_planner, options);
  while (!world.over()) world.step();
  return world.finish();
}

}  // namespace uavca
