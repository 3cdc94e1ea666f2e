#pragma once
// What gives a stored run its meaning besides its key, as the JSON a store is bound to: the
// seed, the preset and its parameters, the planners' parameters as run, and with courses, each
// course's digest. Two studies with the same settings text may share a store.
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "core/params.hpp"
#include "sim/preset.hpp"
#include "study/study_spec.hpp"

namespace uavca {

// `planner_overrides`: --set's planner keys, applied over the preset's planner defaults.
[[nodiscard]] std::string study_settings_json(const StudySpec& spec, const Preset& preset,
                                              const std::vector<ParamOverride>& planner_overrides);

// The settings to bind a store to: `ours`, or the store's own (`stored`) when they read as ours
// once its planner parameters are named by `name_of` (the registry's canonical_planner_key): a
// store written when the A* keys were bare (`alpha`, not `astar.alpha`) resumes as it was.
[[nodiscard]] std::string settings_for_store(
    const std::string& ours, const std::string& stored,
    const std::function<std::string(std::string_view key)>& name_of);

}  // namespace uavca
