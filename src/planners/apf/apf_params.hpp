#pragma once
// Parameters of the artificial-potential-field planner `apf` (Khatib 1986; thesis 2.4). Khatib
// gives the form of the forces, not numbers for UAVs: the defaults below are ours, chosen on the
// thesis scenarios (seeds 1-200; 4, 8, 16 UAVs; 500 m and 1000 m fields), written down here.
#include "core/params.hpp"
#include "planners/apf/forces.hpp"

namespace uavca {

struct ApfParams {
  // Khatib's d0: intruders predicted closer than this repel. 100 m sits between the conflict
  // distance (30 m) and the alert range (175 m, beyond which no intruder is handed over).
  double influence_m = 100.0;
  // Khatib's eta. 2.5e5 m^3 makes the repulsion equal the unit attraction at 50 m and 6.5 times
  // it at the conflict distance: the intruder wins inside the conflict distance, the goal
  // outside half the influence distance.
  double eta_m3 = 2.5e5;
  // unit or linear attraction; see AttractionKind. Unit: a constant-speed UAV gains
  // nothing from a pull that grows with the distance (Khatib's linear well is for stopping at
  // the goal), and a unit pull keeps eta's balance point the same on every leg.
  AttractionKind attraction = AttractionKind::kUnit;
  double attraction_gain = 1.0;  // |F| with unit attraction; per metre with linear
  // The intruder's repulsion is taken at the pair's closest approach within this horizon, both
  // flying on as they fly now (0: Khatib's present positions). A fixed-wing UAV cannot brake
  // and needs seconds to turn away (4 s for 90 degrees), so it reacts to where the intruder is
  // about to be: with 8 s a head-on pair closing at 10 m/s is repelled from 180 m, that is as
  // soon as it is handed over. Over the thesis scenarios 8 s kept more UAVs alive than 0, 3
  // or 5 s, and longer horizons (20, 35 s) made UAVs dodge intruders that would have turned.
  double lead_s = 8.0;
  // Weight of the right-of-way tie-break (forces.hpp), in units of the unit attraction. 0.8
  // settles a right-angle crossing early (the UAV with the intruder on its right passes behind
  // it); without it (or at 0.3) the two repel each other into flying side by side, a detour of
  // nearly twice the mission. Over the thesis scenarios 0.3 to 0.8 kept the same share alive
  // within noise.
  double right_bias = 0.8;

  [[nodiscard]] static const ParamTable<ApfParams>& table();
};

}  // namespace uavca
