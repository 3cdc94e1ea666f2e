#include "study/flown_again.hpp"

#include <algorithm>
#include <stdexcept>

#include "core/error.hpp"

namespace uavca {

FlownAgain fly_again(const RunKey& key, const StudySpec& spec, const Preset& preset,
                     const PlannerFactories& planners) {
  const auto factory = std::find_if(planners.begin(), planners.end(),
                                    [&](const auto& p) { return p.first == key.planner; });
  if (factory == planners.end()) {
    throw std::logic_error("fly_again: no factory for planner '" + key.planner + "'");
  }
  FlownAgain out{key, scenario_of(spec, preset, key), {}};
  out.run = simulate(out.scenario, preset, factory->second, {key.planner, true});
  return out;
}

std::optional<RunKey> trajectory_run(const StudyStore& store, const StudySpec& spec) {
  if (spec.planners.empty()) return std::nullopt;
  const auto avoiding = std::find_if(spec.planners.begin(), spec.planners.end(),
                                     [](const std::string& p) { return p != "none"; });
  return store.worst_run(avoiding != spec.planners.end() ? *avoiding : spec.planners.front());
}

std::vector<NotableRun> replay_runs(const StudyStore& store, const StudySpec& spec) {
  std::vector<NotableRun> out;
  for (auto& notable : store.notable_runs()) {
    if (std::find(spec.planners.begin(), spec.planners.end(), notable.key.planner) !=
        spec.planners.end()) {
      out.push_back(std::move(notable));
    }
  }
  return out;
}

}  // namespace uavca
