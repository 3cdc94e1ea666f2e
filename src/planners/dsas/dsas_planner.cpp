#include "planners/dsas/dsas_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "plan/best_first_search.hpp"
#include "plan/thread_scratch.hpp"
#include "planners/dsas/sparse_space.hpp"

namespace uavca {
namespace {

// The turn cone a UAV can fly with legs of `leg_m` (see dsas_params.hpp): both arcs of a leg
// must fit on it, 2 R tan(theta / 2) <= L.
double flyable_turn_rad(const DsasParams& params, const UavSpec& spec) {
  const double wanted = deg_to_rad(params.max_turn_deg);
  const double radius_m = spec.turn_radius_m();
  if (!(radius_m > 0.0)) return wanted;
  return std::min(wanted, 2.0 * std::atan(params.min_leg_m / (2.0 * radius_m)));
}

// Turns spread evenly over [-max, +max], ordered straight first, then by size, right first.
std::vector<double> branch_turns(int branches, double max_turn_rad) {
  std::vector<double> turns;
  for (int k = 0; k < branches; ++k) {
    turns.push_back(-max_turn_rad + 2.0 * max_turn_rad * k / (branches - 1));
  }
  std::sort(turns.begin(), turns.end(), [](double a, double b) {
    const double size_a = std::abs(a), size_b = std::abs(b);
    if (std::abs(size_a - size_b) > 1e-12) return size_a < size_b;
    return a > b;
  });
  return turns;
}

// Headings a path can hold are the start's plus sums of branch turns: a lattice of the branch
// step (odd branch counts, which include straight) or half of it (even counts). One bin each.
int heading_bins(int branches, double max_turn_rad) {
  const double step = 2.0 * max_turn_rad / (branches - 1);
  const double lattice = branches % 2 == 1 ? step : step / 2.0;
  return std::max(4, int(std::lround(2.0 * kPi / lattice)));
}

// The search's memory, reused from one re-plan to the next by every DSAS planner on the thread.
struct DsasScratch {
  SearchWorkspace<SparseState> search;
  std::vector<double> clearance_m;
};

}  // namespace

DsasPlanner::DsasPlanner(const DsasParams& params) : params_(params) { params_.validate(); }

PlanResult DsasPlanner::plan(const PlanRequest& request) {
  const Field& field = *request.field;
  const double max_turn_rad = flyable_turn_rad(params_, request.spec);
  SparseGeometry geometry;
  geometry.goal_m = request.goal_m;
  geometry.leg_m = params_.min_leg_m;
  geometry.speed_mps = request.spec.speed_mps;
  geometry.turns_rad = branch_turns(params_.branches, max_turn_rad);
  geometry.max_turn_rad = max_turn_rad;
  // Up to two legs: what is left beyond that can be split into legs of the minimum length, so
  // a last leg shorter than one leg is left only when the goal is that close to a node.
  geometry.final_reach_m = 2.0 * params_.min_leg_m;
  geometry.goal_radius_m = params_.goal_radius_m;
  geometry.horizon_s = params_.horizon_s;
  geometry.turn_penalty_m_per_rad = params_.turn_penalty_m_per_rad;
  geometry.right_of_way_m = params_.right_of_way_m;
  geometry.closed_cell_m = params_.closed_cell_m;
  geometry.heading_bins = heading_bins(params_.branches, max_turn_rad);
  geometry.field_size_m = field.size_m;
  geometry.edge_margin_m = params_.edge_margin_m;

  // An intruder already inside the separation cannot be kept that far away; the path must then
  // come no closer than it is now (a leg turning away from it stays valid).
  constexpr double kCloserSlack_m = 0.01;
  DsasScratch& scratch = thread_scratch<DsasScratch>();
  auto& clearance = scratch.clearance_m;
  clearance.clear();
  for (const Track& t : request.intruders) {
    const double now_m = distance(t.position_m, request.own.position);
    clearance.push_back(std::min(params_.separation_m, std::max(0.0, now_m - kCloserSlack_m)));
  }

  const SparseSpace space(geometry, request.intruders, clearance);
  const SparseState start{request.own.position, wrap_two_pi(request.own.heading_rad), 0.0, false};
  const auto search =
      best_first_search(space, start, std::size_t(params_.node_budget), scratch.search);

  PlanResult result;
  result.nodes_expanded = search.nodes_expanded;
  result.status = to_plan_status(search.outcome);
  // Leg end points after the UAV's own position; a found path's last is the goal itself.
  for (std::size_t i = 1; i < search.path.size(); ++i) {
    result.path_m.push_back(search.path[i].position_m);
  }
  if (!result.path_m.empty() || result.status == PlanStatus::kPlanned) return result;

  // No valid first leg at all: every heading in the cone closes on some intruder. Flying the
  // last plan (made from older tracks) would be no safer, so fly the leg of the cone that keeps
  // the intruders farthest, inside the field if any leg is.
  double best_m = -std::numeric_limits<double>::infinity();
  bool best_inside = false;
  for (const double turn : geometry.turns_rad) {
    const SparseState end = space.leg_end(start, turn);
    const bool inside = space.inside_field(start.position_m, end.position_m);
    const double closest_m = space.closest_intruder_m(start, end);
    if ((inside && !best_inside) || (inside == best_inside && closest_m > best_m)) {
      best_m = closest_m;
      best_inside = inside;
      result.path_m.assign(1, field.clamp(end.position_m));
    }
  }
  return result;
}

}  // namespace uavca
