#pragma once
// Parameters of the thesis planner (SPEC 4). Defaults are the thesis's where it gives numbers
// (alpha:beta about 5:1 for the conservative heuristic, about 1:1 for the aggressive one,
// thesis ch. 5); the sign-test gains and lambda are ours, written down here.
#include <cstddef>
#include <string_view>

#include "core/params.hpp"

namespace uavca {

// The thesis's two heuristics, and none: with kZero the search is Dijkstra's algorithm on the
// same space-time grid (thesis 2.5.1), the baseline that shows what a heuristic buys.
enum class HeuristicKind { kConservative, kAggressive, kZero };
// How the search moves (astar.motion), which dangerous grids it keeps (astar.danger_model,
// planners/astar/danger_grid.hpp), and whether the flyable form keeps the rules of the air.
enum class Motion { kGrid, kFlyable };
enum class DangerModel { kCell, kSwept };
enum class RulesOfTheAir { kOff, kOn };

// The A* planners' keys are `astar.alpha`, `astar.node_budget`, ...; the registry keeps the
// bare names of earlier versions (`alpha`) working as aliases.
inline constexpr std::string_view kAstarPrefix = "astar.";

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
  // The flyable form's rules of the air: a UAV standing on for an intruder treats a heading
  // more than this left of its start, and left of its waypoint's bearing, as a left turn (half
  // a move's turn at 22 deg/s).
  double stand_on_left_rad = 0.19;
  // Within this of a boundary between the rules' sectors a UAV gives way rather than stand on
  // (planners/astar/right_of_way.hpp): 10 degrees.
  double duty_margin_rad = 0.1745;
  // A duty is held while the intruder stays in this UAV's requests; one missing from them for
  // longer than this starts a new encounter.
  double duty_memory_s = 5.0;
  // The rules of the air apply toward an intruder whose closest approach, both flying on as
  // they are, misses by less than this (the thesis's conflict distance).
  double rules_miss_m = 30.0;
  // The price of breaking the rules (planners/astar/astar_planner.cpp, rules_cost): a metre
  // flown the wrong way round an intruder costs as much as this many cells of flight (10: 50 m
  // of flight), within rules_range_m of it (the whole of the thesis's 500 m field).
  double rules_cells_per_m = 10.0;
  double rules_range_m = 1000.0;
  // The same price with the aggressive heuristic, whose H falls by one per cell flown toward
  // the goal where the conservative one's falls by alpha per intruder: at 10 it dwarfs H; among 16
  // UAVs in 500 m a UAV giving way to several at once detoured 3 times its route (deviation ratio
  // 3.97, against 2.30 at 1 and 1.33 with the rules off). At 1 the conservative heuristic
  // loses 4 of the 15 two-UAV geometries of the rules' test (it loops, or turns left).
  double aggressive_rules_cells_per_m = 1.0;
  // Aggressive heuristic, Eq. 3.5 as SPEC 4 corrects it: weight of the danger sum against the
  // goal distance ("about 1:1", thesis ch. 5).
  double aggressive_k = 1.0;
  // Weight of the whole aggressive heuristic against the flown length G (1: F = G + H as the
  // thesis's Eq. 3.3).
  double aggressive_weight = 1.0;
  // Not a rule of the air (the aggressive heuristic has none, thesis 4.4) but a tie-break: a
  // node ahead of an intruder with it on the right costs this much more, so that two UAVs whose
  // searches tie break the tie the same way in their own frames instead of mirroring each other
  // (which, in a head-on encounter, has both turn the same way in the world frame).
  double aggressive_tie_break = 0.05;
  // Each intruder's distance in the danger sum is capped here. Uncapped, an intruder flying
  // away makes H fall with time alone, and a space-time search then prefers flying loops to
  // reaching the goal. 12 cells = 60 m, twice the conflict distance: "only the minimum
  // requirement of safety" (thesis 3.3.3).
  double aggressive_reach_cells = 12.0;
  // The flyable form's rules of the air in Eq. 3.5 (see aggressive_heuristic): as much as the
  // whole reach, so that passing on the wrong side never buys more distance than it costs.
  double aggressive_right_of_way_cells = 12.0;
  // How the search moves (planners/astar/astar_planner.cpp): `grid`, the thesis's (from the
  // UAV's cell, 8 headings, one cell a move, a 45 degree turn at most); `flyable`, from the
  // UAV's own position and heading, each move one decision step of flight, straight or turning
  // at the turn-rate limit: what the UAV's kinematics fly, so a plan is flyable as planned.
  Motion motion = Motion::kGrid;
  // The flyable form's rules of the air (planners/astar/right_of_way.hpp): off, every intruder
  // only kept clear of by the thesis's factors; or on. Off until their effect on the
  // aggressive search in dense traffic is understood: among 16 UAVs in 500 m its deviation
  // ratio rises from 1.33 to 3.97 under them (the conservative one's falls, 2.42 to 1.97).
  RulesOfTheAir rules_of_the_air = RulesOfTheAir::kOff;
  // Which dangerous grids (planners/astar/danger_grid.hpp): `cell`, the thesis's (the predicted
  // cell at the arrival step, and swaps); `swept`, every moment of every move.
  DangerModel danger_model = DangerModel::kCell;
  // The cell rule: cells within this Chebyshev distance of an intruder's predicted cell are
  // blocked (0 = the intruder's own cell, as the thesis).
  int danger_radius_cells = 0;
  // The swept rule: no planned move comes closer than this to an intruder's predicted position.
  // 8 m is the crash distance (4.11 m, three wingspans) plus half a 5 m cell's diagonal
  // (3.54 m): a path through cell centres stands for a UAV anywhere in its cells.
  double danger_clearance_m = 8.0;
  // Cells this close to the field's edge are left out of the search (but for the goal's): a
  // path along the edge cannot be flown without leaving the field (turn radius 13 m).
  int edge_margin_cells = 3;
  // Expanded nodes before the search gives up and the UAV falls back to the most promising
  // partial path. 1500 nodes is about 1 ms of the grid form's search on the 2-core reference
  // machine, the real-time bound of a 1 s decision step with 16 UAVs deciding (the flyable
  // form's moves cost more: BM_DecisionFlyable); over the thesis scenarios a larger budget
  // (5000) changed no survival rate beyond noise.
  int node_budget = 1500;
  // The flyable form's analytic expansion (hybrid A*'s shot at the goal): from every node at a
  // decision step that is a multiple of this, the UAV's own guidance flown onto the waypoint is
  // tried as one more successor. 0: never.
  int shot_every_steps = 4;
  int shot_after_nodes = 750;

  // The keys of `kind`'s search, each prefixed with kAstarPrefix: its heuristic's weights, the
  // search's (search_table) and the rules of the air.
  [[nodiscard]] static const ParamTable<AstarParams>& table(HeuristicKind kind);
  // How the space-time search moves, which dangerous grids it keeps and its budget, unprefixed:
  // what every planner built on this search takes, under its own prefix (`dijkstra.`).
  [[nodiscard]] static const ParamTable<AstarParams>& search_table();
};

}  // namespace uavca
