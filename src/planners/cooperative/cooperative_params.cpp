#include "planners/cooperative/cooperative_params.hpp"

namespace uavca {

const ParamTable<CooperativeParams>& CooperativeParams::table() {
  static const auto t = [] {
    ParamTable<CooperativeParams> p;
    p.real("cooperative.separation_m", &CooperativeParams::separation_m, "m", 0.1, 1e4,
           "distance kept from every path another UAV has claimed")
        .real("cooperative.noncooperative_separation_m",
              &CooperativeParams::noncooperative_separation_m, "m", 0.1, 1e4,
              "radius of a non-cooperative intruder's predicted swept disc")
        .real("cooperative.noncooperative_growth_mps",
              &CooperativeParams::noncooperative_growth_mps, "m/s", 0, 100,
              "a non-cooperative intruder's disc grows by this much a second ahead")
        .real("cooperative.horizon_s", &CooperativeParams::horizon_s, "s", 1, 600,
              "claims and predictions are planned around this far ahead")
        .real("cooperative.resolution_m", &CooperativeParams::resolution_m, "m", 0.1, 100,
              "lattice poses of one heading this close are one configuration")
        .integer("cooperative.node_limit", &CooperativeParams::node_limit, "", 1, 10000000,
                 "poses expanded before the search falls back on its longest clear path");
    return p;
  }();
  return t;
}

}  // namespace uavca
