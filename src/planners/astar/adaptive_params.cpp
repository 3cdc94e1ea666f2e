#include "planners/astar/adaptive_params.hpp"

namespace uavca {

const ParamTable<AdaptiveParams>& AdaptiveParams::table() {
  static const auto t = [] {
    ParamTable<AdaptiveParams> p;
    p.real("adaptive.density_threshold_per_km2", &AdaptiveParams::density_threshold_per_km2,
           "1/km^2", 0, 1e6, "traffic density from which the conservative heuristic plans");
    return p;
  }();
  return t;
}

}  // namespace uavca
