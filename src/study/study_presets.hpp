#pragma once
// What a preset sets of a study's grid. Most presets set only how a run flies (sim/preset.hpp);
// the comparison preset is also a study: every planner of the registry on the thesis grid and
// 32 UAVs, kept apart from the thesis study's folder.
#include <string>
#include <vector>

#include "study/study_spec.hpp"

namespace uavca {

// What the caller chose itself, which a study preset leaves as it is.
struct GridChoices {
  bool planners = false;
  bool uav_counts = false;
  bool out = false;
};

// Fills in what the study preset `spec.preset` sets and the caller left (`every_planner`: the
// registry's names, in its order; `study` does not know the registry), and sets `out` to the
// preset's folder unless the caller chose one.
void apply_study_preset(StudySpec& spec, const GridChoices& chosen,
                        const std::vector<std::string>& every_planner, std::string& out);

}  // namespace uavca
