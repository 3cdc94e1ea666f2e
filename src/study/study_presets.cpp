#include "study/study_presets.hpp"

namespace uavca {

void apply_study_preset(StudySpec& spec, const GridChoices& chosen,
                        const std::vector<std::string>& every_planner, std::string& out) {
  if (spec.preset != "compare") return;
  if (!chosen.planners) spec.planners = every_planner;
  if (!chosen.uav_counts) spec.uav_counts = {2, 4, 8, 16, 32};
  if (!chosen.out) out = "results-compare";
}

}  // namespace uavca
