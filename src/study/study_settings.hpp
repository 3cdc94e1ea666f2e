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

// The settings to bind a store to: `ours`, each planner key spelt as the store (`stored`)
// spells the same parameter, by `name_of` (the registry's canonical_planner_key). A store written
// when the A* keys were bare (`alpha`, not `astar.alpha`) then resumes as it was, and one of other
// settings is refused naming the setting that truly differs, not the spelling.
[[nodiscard]] std::string settings_for_store(
    const std::string& ours, const std::string& stored,
    const std::function<std::string(std::string_view key)>& name_of);

}  // namespace uavca
