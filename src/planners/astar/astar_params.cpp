#include "planners/astar/astar_params.hpp"

namespace uavca {

namespace {

// Each heuristic's own weights, unprefixed.
ParamTable<AstarParams> heuristic_keys(HeuristicKind kind) {
  ParamTable<AstarParams> p;
  if (kind == HeuristicKind::kConservative) {
    p.real("alpha", &AstarParams::alpha, "", 0, 1e6, "Eq. 3.4 weight of the goal distance")
        .real("beta", &AstarParams::beta, "", 0, 1e6, "Eq. 3.4 weight of intruder proximity")
        .real("lambda_cells", &AstarParams::lambda_cells, "cells", 0, 1e6,
              "Eq. 3.4 proximity reference lambda")
        .real("approach_gain", &AstarParams::approach_gain, "", 0, 1e6,
              "factor on alpha_i, beta_i: intruder approaching, move toward it")
        .real("retreat_gain", &AstarParams::retreat_gain, "", 0, 1e6,
              "factor on alpha_i, beta_i: intruder approaching, move away from it")
        .real("behind_gain", &AstarParams::behind_gain, "", 0, 1e6,
              "factor on alpha_i, beta_i: node behind the intruder")
        .real("right_of_way_gain", &AstarParams::right_of_way_gain, "", 0, 1e6,
              "extra factor when crossing ahead with the intruder on the right")
        .real("rules_cells_per_m", &AstarParams::rules_cells_per_m, "cells/m", 0, 1e6,
              "flyable form: cost of each metre flown the wrong way round a give-way intruder");
  } else if (kind == HeuristicKind::kAggressive) {
    p.real("aggressive_k", &AstarParams::aggressive_k, "", 0, 1e6,
           "Eq. 3.5 weight of the intruder-distance sum against the goal distance")
        .real("aggressive_weight", &AstarParams::aggressive_weight, "", 0, 1e6,
              "weight of the whole Eq. 3.5 heuristic against the flown length G")
        .real("aggressive_reach_cells", &AstarParams::aggressive_reach_cells, "cells", 0, 1e6,
              "cap on each intruder's distance in the Eq. 3.5 sum")
        .real("aggressive_tie_break", &AstarParams::aggressive_tie_break, "", 0, 1e6,
              "added per intruder ahead on the right: breaks mirror-image ties")
        .real("aggressive_right_of_way_cells", &AstarParams::aggressive_right_of_way_cells, "cells",
              0, 1e6, "flyable form: added for passing an intruder on the wrong side")
        .real("aggressive_rules_cells_per_m", &AstarParams::aggressive_rules_cells_per_m, "cells/m",
              0, 1e6,
              "flyable form: cost of each metre flown the wrong way round a give-way intruder");
  }
  return p;
}

// The flyable form's rules of the air, unprefixed.
ParamTable<AstarParams> rules_keys() {
  ParamTable<AstarParams> p;
  p.choice("rules_of_the_air", &AstarParams::rules_of_the_air, {"off", "on"},
           "flyable form: duties toward cooperative intruders (give way / stand on)")
      .real("stand_on_left_rad", &AstarParams::stand_on_left_rad, "rad", 0, 3.15,
            "flyable form: standing on, a heading this far left of the start (and left of the "
            "waypoint) is a left turn")
      .real("duty_margin_rad", &AstarParams::duty_margin_rad, "rad", 0, 1.5,
            "flyable form: this near a boundary of the rules' sectors, give way")
      .real("rules_range_m", &AstarParams::rules_range_m, "m", 0, 1e5,
            "flyable form: the wrong way round an intruder costs only within this range")
      .real("rules_miss_m", &AstarParams::rules_miss_m, "m", 0, 1e5,
            "flyable form: the rules apply toward an intruder whose closest approach is nearer")
      .real("duty_memory_s", &AstarParams::duty_memory_s, "s", 0, 1e6,
            "flyable form: a duty is held while its intruder was in a request this recently");
  return p;
}

ParamTable<AstarParams> astar_table(HeuristicKind kind) {
  ParamTable<AstarParams> p;
  p.add(heuristic_keys(kind), kAstarPrefix)
      .add(AstarParams::search_table(), kAstarPrefix)
      .add(rules_keys(), kAstarPrefix);
  return p;
}

}  // namespace

const ParamTable<AstarParams>& AstarParams::search_table() {
  static const ParamTable<AstarParams> table = [] {
    ParamTable<AstarParams> p;
    p.choice("motion", &AstarParams::motion, {"grid", "flyable"},
             "moves: the thesis's 8-heading cell grid, or decision steps flown at the turn rate")
        .choice("danger_model", &AstarParams::danger_model, {"cell", "swept"},
                "dangerous grids: the thesis's cell at the arrival step, or every moment of a move")
        .integer("danger_radius_cells", &AstarParams::danger_radius_cells, "cells", 0, 100,
                 "cell rule: cells this close to an intruder's predicted cell are blocked")
        .real("danger_clearance_m", &AstarParams::danger_clearance_m, "m", 0, 1e4,
              "swept rule: no move comes closer than this to an intruder's predicted position")
        .integer("edge_margin_cells", &AstarParams::edge_margin_cells, "cells", 0, 1000,
                 "cells this close to the field's edge are not searched (but the goal)")
        .integer("node_budget", &AstarParams::node_budget, "nodes", 1, 100000000,
                 "expanded nodes before the search gives up (fallback)")
        .integer("shot_every_steps", &AstarParams::shot_every_steps, "steps", 0, 1000,
                 "flyable form: from nodes at multiples of this step, try flying onto the "
                 "waypoint directly (0: never)")
        .integer("shot_after_nodes", &AstarParams::shot_after_nodes, "nodes", 0, 100000000,
                 "flyable form: the shot is tried only once the search expanded this many");
    return p;
  }();
  return table;
}

const ParamTable<AstarParams>& AstarParams::table(HeuristicKind kind) {
  static const auto conservative = astar_table(HeuristicKind::kConservative);
  static const auto aggressive = astar_table(HeuristicKind::kAggressive);
  static const auto zero = astar_table(HeuristicKind::kZero);
  switch (kind) {
    case HeuristicKind::kConservative:
      return conservative;
    case HeuristicKind::kAggressive:
      return aggressive;
    case HeuristicKind::kZero:
      break;
  }
  return zero;
}

}  // namespace uavca
