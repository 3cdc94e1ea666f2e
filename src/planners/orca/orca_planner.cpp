#include "planners/orca/orca_planner.hpp"

#include <algorithm>

#include "core/angle.hpp"
#include "planners/orca/orca_half_plane.hpp"

namespace uavca {
namespace {

// ORCA's reciprocal share: each of a cooperative pair takes half the avoidance (the paper's
// 1/2); a UAV that does not avoid leaves all of it to the own UAV.
constexpr double kCooperativeShare = 0.5;
constexpr double kWholeShare = 1.0;
// Decision steps the chosen heading is held before the UAV turns to the goal: the 10 m
// pure-pursuit look-ahead then aims along the heading for the whole step.
constexpr double kHoldSteps = 3.0;

}  // namespace

OrcaPlanner::OrcaPlanner(const OrcaParams& params) : params_(params) {
  OrcaParams::table().check(params_);
}

PolicyResult OrcaPlanner::command(const PolicyRequest& request) {
  const Vec2 own_m = request.own.position;
  const double speed = request.spec.speed_mps;

  // 1) Neighbours.
  positions_m_.clear();
  for (const Track& t : request.intruders) positions_m_.push_back(t.position_m);
  index_.build(positions_m_);
  const auto neighbours =
      index_.nearest(own_m, std::size_t(params_.max_neighbors), params_.neighbor_distance_m);

  // 2) One half-plane each.
  planes_.clear();
  for (const std::size_t i : neighbours) {
    const Track& t = request.intruders[i];
    const bool cooperative =
        i >= request.intruder_intents.size() || request.intruder_intents[i].cooperative();
    const OrcaPair pair{t.position_m - own_m, request.own_velocity_mps, t.velocity_mps,
                        2.0 * params_.radius_m};
    planes_.push_back(orca_half_plane(pair, params_.time_horizon_s, request.step_s,
                                      cooperative ? kCooperativeShare : kWholeShare));
  }

  PolicyResult out;
  out.work = planes_.size();  // one half-plane per neighbour
  const Vec2 to_goal = request.goal_m - own_m;
  const double goal_distance = norm(to_goal);
  const Vec2 preferred = goal_distance > 0.0 ? to_goal * (speed / goal_distance)
                                             : heading_unit(request.own.heading_rad) * speed;
  const FlyableArc arc{speed, request.own.heading_rad,
                       request.spec.max_turn_rate_rad_s * request.step_s};
  // Unconstrained: the preferred velocity and the goal heading the UAV can reach are both
  // allowed, so the UAV flies to its goal as it would without intruders.
  const double goal_turn = std::clamp(wrap_pi(heading_of(preferred) - arc.heading_rad),
                                      -arc.max_turn_rad, arc.max_turn_rad);
  if (max_violation_mps(planes_, preferred) <= 0.0 &&
      max_violation_mps(planes_, heading_unit(arc.heading_rad + goal_turn) * speed) <= 0.0) {
    out.command = VelocityCommand::to_goal();
    return out;
  }

  // 3) The LP velocity, 4) what the UAV can fly of it.
  const LpSolution lp = lp_.solve(planes_, speed, preferred);
  const double heading = projection_.heading(planes_, arc, lp.velocity_mps);
  out.command = VelocityCommand::heading(heading, kHoldSteps * request.step_s);
  return out;
}

}  // namespace uavca
