#include "planners/dijkstra/dijkstra_params.hpp"

namespace uavca {

const ParamTable<DijkstraParams>& DijkstraParams::table() {
  static const ParamTable<DijkstraParams> table = [] {
    ParamTable<DijkstraParams> p;
    p.choice("dijkstra.motion", &DijkstraParams::motion, {"grid", "flyable"},
             "moves: the thesis's 8-heading cell grid, or decision steps flown at the turn rate")
        .choice("dijkstra.danger_model", &DijkstraParams::danger_model, {"cell", "swept"},
                "dangerous grids: the thesis's cell at the arrival step, or every moment of a move")
        .integer("dijkstra.danger_radius_cells", &DijkstraParams::danger_radius_cells, "cells", 0,
                 100, "cell rule: cells this close to an intruder's predicted cell are blocked")
        .real("dijkstra.danger_clearance_m", &DijkstraParams::danger_clearance_m, "m", 0, 1e4,
              "swept rule: no move comes closer than this to an intruder's predicted position")
        .integer("dijkstra.edge_margin_cells", &DijkstraParams::edge_margin_cells, "cells", 0, 1000,
                 "cells this close to the field's edge are not searched (but the goal)")
        .integer("dijkstra.node_budget", &DijkstraParams::node_budget, "nodes", 1, 100000000,
                 "expanded nodes before the search gives up (fallback)")
        .integer("dijkstra.shot_every_steps", &DijkstraParams::shot_every_steps, "steps", 0, 1000,
                 "flyable form: from nodes at multiples of this step, try flying onto the "
                 "waypoint directly (0: never)")
        .integer("dijkstra.shot_after_nodes", &DijkstraParams::shot_after_nodes, "nodes", 0,
                 100000000,
                 "flyable form: the shot is tried only once the search expanded this many");
    return p;
  }();
  return table;
}

}  // namespace uavca
