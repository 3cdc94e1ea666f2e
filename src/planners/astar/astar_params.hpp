#pragma once
// Parameters of the thesis planner (SPEC 4). Defaults are the thesis's where it gives numbers
// (alpha:beta about 5:1 for the conservative heuristic, about 1:1 for the aggressive one,
// thesis ch. 5); the sign-test gains and lambda are ours, written down here.
#include <cstddef>

#include "core/params.hpp"

namespace uavca {

enum class HeuristicKind { kConservative, kAggressive };

struct AstarParams {
  // Conservative heuristic, Eq. 3.4.
  double alpha = 5.0;          // weight of the Manhattan goal distance, per intruder
  double beta = 1.0;           // weight of the intruder-proximity term, per intruder
  double lambda_cells = 50.0;  // proximity reference: ~ the Manhattan reach of the 175 m range
  double approach_gain = 2.0;  // intruder approaching and the move heads toward it: raised
  double retreat_gain = 0.5;   // intruder approaching, the move heads away from it: lowered
  double behind_gain = 0.5;    // the node is behind the intruder (it moves away): lowered
  // Rules of the air (thesis 3.3.3, 4.5): in a converging encounter a node that keeps the
  // intruder on its right (a left turn, crossing ahead) costs more than one keeping it left.
  double right_of_way_gain = 1.5;
  // Aggressive heuristic, Eq. 3.5 as SPEC 4 corrects it: weight of the danger sum.
  double aggressive_k = 1.0;
  // Dangerous grids: cells within this Chebyshev distance of an intruder's predicted cell are
  // blocked (0 = the intruder's own cell, as the thesis).
  int danger_radius_cells = 0;
  // Cells this close to the field's edge are left out of the search (but for the goal's): a
  // path along the edge cannot be flown without leaving the field (turn radius 13 m).
  int edge_margin_cells = 3;
  // Expanded nodes before the search gives up and the UAV falls back.
  int node_budget = 5000;

  [[nodiscard]] static const ParamTable<AstarParams>& table(HeuristicKind kind);
};

}  // namespace uavca
