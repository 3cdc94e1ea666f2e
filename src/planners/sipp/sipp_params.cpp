#include "planners/sipp/sipp_params.hpp"

namespace uavca {

const ParamTable<SippParams>& SippParams::table() {
  static const auto t = [] {
    ParamTable<SippParams> p;
    p.real("sipp.separation_m", &SippParams::separation_m, "m", 0.1, 1e4,
           "radius of each intruder's predicted swept disc")
        .real("sipp.horizon_s", &SippParams::horizon_s, "s", 1, 600,
              "the predictions are trusted this far ahead; beyond, the way is taken as clear")
        .real("sipp.growth_mps", &SippParams::growth_mps, "m/s", 0, 100,
              "each predicted disc grows by this much a second ahead")
        .real("sipp.resolution_m", &SippParams::resolution_m, "m", 0.1, 100,
              "lattice poses of one heading this close are one configuration")
        .integer("sipp.node_limit", &SippParams::node_limit, "", 1, 10000000,
                 "poses expanded before the search falls back on its longest clear path");
    return p;
  }();
  return t;
}

}  // namespace uavca
