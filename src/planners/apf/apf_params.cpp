#include "planners/apf/apf_params.hpp"

namespace uavca {

const ParamTable<ApfParams>& ApfParams::table() {
  static const auto t = [] {
    ParamTable<ApfParams> p;
    p.real("apf.influence_m", &ApfParams::influence_m, "m", 1, 1e4,
           "Khatib's d0: intruders predicted farther away exert no force")
        .real("apf.eta_m3", &ApfParams::eta_m3, "m^3", 0, 1e12,
              "Khatib's eta: FIRAS repulsion eta (1/d - 1/d0) / d^2")
        .choice("apf.attraction", &ApfParams::attraction, {"unit", "linear"},
                "attraction to the next waypoint: constant size or growing with its distance")
        .real("apf.attraction_gain", &ApfParams::attraction_gain, "", 1e-6, 1e6,
              "size of the attraction (per metre of goal distance when linear)")
        .real("apf.lead_s", &ApfParams::lead_s, "s", 0, 60,
              "repulsion at the closest approach within this horizon (0: present positions)")
        .real("apf.right_bias", &ApfParams::right_bias, "", 0, 10,
              "right-of-way tie-break: push to the right (in unit attractions), intruder ahead");
    return p;
  }();
  return t;
}

}  // namespace uavca
