#include "planners/astar/astar_planner.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/angle.hpp"
#include "plan/best_first_search.hpp"
#include "plan/thread_scratch.hpp"
#include "planners/astar/danger_grid.hpp"
#include "planners/astar/heuristics.hpp"

namespace uavca {

const ParamTable<AstarParams>& AstarParams::table(HeuristicKind kind) {
  static const auto make = [](HeuristicKind k) {
    ParamTable<AstarParams> p;
    if (k == HeuristicKind::kConservative) {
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
                "extra factor when crossing ahead with the intruder on the right");
    } else {
      p.real("aggressive_k", &AstarParams::aggressive_k, "", 0, 1e6,
             "Eq. 3.5 weight of the intruder-distance sum against the goal distance")
          .real("aggressive_weight", &AstarParams::aggressive_weight, "", 0, 1e6,
                "weight of the whole Eq. 3.5 heuristic against the flown length G")
          .real("aggressive_reach_cells", &AstarParams::aggressive_reach_cells, "cells", 0, 1e6,
                "cap on each intruder's distance in the Eq. 3.5 sum")
          .real("aggressive_tie_break", &AstarParams::aggressive_tie_break, "", 0, 1e6,
                "added per intruder ahead on the right: breaks mirror-image ties");
    }
    p.choice("danger_model", &AstarParams::danger_model, {"cell", "swept"},
             "dangerous grids: the thesis's cell at the arrival step, or every moment of a move")
        .integer("danger_radius_cells", &AstarParams::danger_radius_cells, "cells", 0, 100,
                 "cell rule: cells this close to an intruder's predicted cell are blocked")
        .real("danger_clearance_m", &AstarParams::danger_clearance_m, "m", 0, 1e4,
              "swept rule: no move comes closer than this to an intruder's predicted position")
        .integer("edge_margin_cells", &AstarParams::edge_margin_cells, "cells", 0, 1000,
                 "cells this close to the field's edge are not searched (but the goal)")
        .integer("node_budget", &AstarParams::node_budget, "nodes", 1, 100000000,
                 "expanded nodes before the search gives up (fallback)");
    return p;
  };
  static const auto conservative = make(HeuristicKind::kConservative);
  static const auto aggressive = make(HeuristicKind::kAggressive);
  return kind == HeuristicKind::kConservative ? conservative : aggressive;
}

namespace {

constexpr int kHeadings = 8;

// A node of the search: a cell, the heading it was entered with, and the time since the plan
// began (continuous: a diagonal move takes sqrt 2 times a straight one at constant speed).
struct SpaceTimeState {
  Cell cell;
  int heading = 0;
  double elapsed_s = 0.0;
  int step = 0;  // elapsed_s rounded to the time step (SPEC 4), kept to save recomputing it
  // Where the UAV is at the node, for the swept rule: the cell's centre, but at the start (the
  // UAV's own position) and at the goal (the waypoint itself).
  Vec2 position_m;
};

class SpaceTimeGrid {
 public:
  using State = SpaceTimeState;

  SpaceTimeGrid(const Field& field, const DangerGrid& danger, Vec2 goal_m, double step_s,
                double speed_mps, HeuristicKind kind, const AstarParams& params)
      : field_(field),
        danger_(danger),
        goal_(field.cell_of(goal_m)),
        goal_m_(goal_m),
        step_s_(step_s),
        speed_mps_(speed_mps),
        kind_(kind),
        params_(params),
        cells_(field.cells_per_side()) {}

  // Time step used for the dangerous grids and the closed list (SPEC 4).
  [[nodiscard]] int step_of(double elapsed_s) const { return int(elapsed_s / step_s_ + 0.5); }

  [[nodiscard]] std::uint64_t key(const State& s) const {
    return (std::uint64_t(std::uint32_t(s.step)) << 35) |
           (std::uint64_t(std::uint32_t(s.cell.ix) & 0xFFFF) << 19) |
           (std::uint64_t(std::uint32_t(s.cell.iy) & 0xFFFF) << 3) | std::uint64_t(s.heading);
  }

  [[nodiscard]] bool is_goal(const State& s) const { return s.cell == goal_; }

  // Inside the edge margin only the goal, and moves that come no nearer the edge (a UAV
  // already in the margin must be able to leave it, never to go deeper).
  [[nodiscard]] bool searchable(Cell from, Cell to) const {
    if (to == goal_) return true;
    if (!field_.in_grid(to)) return false;
    const int depth = edge_depth(to);
    return depth >= params_.edge_margin_cells || depth >= edge_depth(from);
  }
  [[nodiscard]] int edge_depth(Cell c) const {
    return std::min({c.ix, c.iy, cells_ - 1 - c.ix, cells_ - 1 - c.iy});
  }

  [[nodiscard]] double heuristic(const State& s) const {
    const auto intruders = danger_.at(s.step);
    return kind_ == HeuristicKind::kConservative
               ? conservative_heuristic(s.cell, s.heading, goal_, intruders, params_)
               : aggressive_heuristic(s.cell, s.heading, goal_, intruders, cells_, params_);
  }

  // Straight first, then the right turn, then the left: a fixed order, and one that settles
  // ties the same way in every UAV's own frame (so two UAVs meeting head-on both go right).
  template <class Visit>
  void for_each_successor(const State& s, Visit&& visit) const {
    const int from_step = s.step;
    for (const int turn : {0, 1, -1}) {
      const int heading = (s.heading + turn + kHeadings) % kHeadings;
      const Cell off = heading_offset(heading);
      const Cell next{s.cell.ix + off.ix, s.cell.iy + off.iy};
      if (!searchable(s.cell, next)) continue;
      const double length_cells = (off.ix != 0 && off.iy != 0) ? std::numbers::sqrt2 : 1.0;
      if (danger_.rule().model == DangerModel::kSwept) {
        // The move as flown: from where the UAV is to the next cell's centre (or the waypoint),
        // taking as long as that distance does.
        const Vec2 to_m = next == goal_ ? goal_m_ : field_.center_of(next);
        const double elapsed = s.elapsed_s + distance(s.position_m, to_m) / speed_mps_;
        if (danger_.sweep_blocked(s.position_m, s.elapsed_s, to_m, elapsed)) continue;
        visit(State{next, heading, elapsed, step_of(elapsed), to_m}, length_cells);
        continue;
      }
      const double elapsed = s.elapsed_s + length_cells * field_.cell_m / speed_mps_;
      const State n{next, heading, elapsed, step_of(elapsed), {}};
      if (danger_.move_blocked(s.cell, from_step, next, n.step)) continue;
      visit(n, length_cells);
    }
  }

 private:
  const Field& field_;
  const DangerGrid& danger_;
  Cell goal_;
  Vec2 goal_m_;
  double step_s_;
  double speed_mps_;
  HeuristicKind kind_;
  const AstarParams& params_;
  int cells_;
};

int nearest_heading_index(double heading_rad) {
  return int(std::lround(wrap_two_pi(heading_rad) / (kPi / 4.0))) % kHeadings;
}

// The search's memory, reused from one re-plan to the next by every A* planner on the thread.
struct AstarScratch {
  SearchWorkspace<SpaceTimeState> search;
};

}  // namespace

AstarPlanner::AstarPlanner(HeuristicKind kind, const AstarParams& params)
    : kind_(kind), params_(params) {}

PlanResult AstarPlanner::plan(const PlanRequest& request) {
  const Field& field = *request.field;
  const DangerRule rule{DangerModel(params_.danger_model), params_.danger_radius_cells,
                        params_.danger_clearance_m};
  const DangerGrid danger(field, request.intruders, request.step_s, rule);
  const SpaceTimeGrid space(field, danger, request.goal_m, request.step_s, request.spec.speed_mps,
                            kind_, params_);
  const SpaceTimeState start{field.cell_of(request.own.position),
                             nearest_heading_index(request.own.heading_rad), 0.0, 0,
                             request.own.position};
  const auto search = best_first_search(space, start, std::size_t(params_.node_budget),
                                        thread_scratch<AstarScratch>().search);

  PlanResult result;
  result.nodes_expanded = search.nodes_expanded;
  result.status = to_plan_status(search.outcome);
  // The UAV's own cell is where it is now. A found path ends at the waypoint itself; a partial
  // one (fallback) at the most promising cell the search reached.
  const std::size_t last = search.path.size() - (result.status == PlanStatus::kPlanned ? 1 : 0);
  for (std::size_t i = 1; i < last; ++i) {
    result.path_m.push_back(field.center_of(search.path[i].cell));
  }
  if (result.status == PlanStatus::kPlanned) result.path_m.push_back(request.goal_m);
  if (request.explain_steps > 0 && !search.path.empty()) {
    const int last_step = std::min(search.path.back().step, request.explain_steps - 1);
    for (int k = 0; k <= last_step; ++k) {
      result.dangerous_cells_by_step.add_step(danger.blocked_cells(k));
    }
  }
  return result;
}

}  // namespace uavca
