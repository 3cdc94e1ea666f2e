#pragma once
// What gives a stored run its meaning besides its key, as the JSON a store is bound to: the
// seed, the preset and its parameters, the planners' parameters as run, and with courses, each
// course's digest. Two studies with the same settings text may share a store.
#include <string>
#include <vector>

#include "core/params.hpp"
#include "sim/preset.hpp"
#include "study/study_spec.hpp"

namespace uavca {

// `planner_overrides`: --set's planner keys, applied over the preset's planner defaults.
[[nodiscard]] std::string study_settings_json(const StudySpec& spec, const Preset& preset,
                                              const std::vector<ParamOverride>& planner_overrides);

}  // namespace uavca
