#include "planners/pca/pca_planner.hpp"

#include "core/angle.hpp"
#include "planners/pca/flyable_command.hpp"
#include "planners/pca/miss_vector_resolution.hpp"

namespace uavca {
namespace {

// Twice the speed is the most a constant-speed UAV's velocity can change (a reversal); a larger
// change would only outweigh the other conflicts in the sum without turning the UAV further.
constexpr double kMaxChangeSpeeds = 2.0;
// Halvings of the turn back to the route when the whole of it would lose the separation: 5
// leave a step's 22 degrees to within 0.7 degree.
constexpr int kReturnHalvings = 5;
// Decision steps the commanded heading is held before the UAV turns to the goal: with three
// steps' travel the simulator's 10 m pure-pursuit look-ahead stays on it for the whole decision
// step (5 m flown plus 10 m ahead at the thesis's 5 m/s).
constexpr double kHoldSteps = 3.0;

}  // namespace

double own_share(const PolicyRequest& request, std::size_t i, const PcaParams& params) {
  const auto& intents = request.intruder_intents;
  const bool cooperative = i >= intents.size() || intents[i].cooperative();
  return cooperative ? params.cooperative_share : 1.0;
}

PcaResolution combined_resolution(const PolicyRequest& request, const PcaParams& params) {
  const Track own{request.own.position, request.own_velocity_mps};
  const double max_change_mps = kMaxChangeSpeeds * request.spec.speed_mps;
  PcaResolution out;
  for (std::size_t i = 0; i < request.intruders.size(); ++i) {
    const double share = own_share(request, i, params);
    const MissResolution m =
        resolve_miss(own, request.intruders[i], params.criteria(share), share, max_change_mps);
    if (!m.conflict) continue;
    ++out.conflicts;
    out.change_mps += m.change_mps;
  }
  return out;
}

bool keeps_separation(const PolicyRequest& request, const PcaParams& params, double heading_rad) {
  const Track own{request.own.position, heading_unit(heading_rad) * request.spec.speed_mps};
  for (std::size_t i = 0; i < request.intruders.size(); ++i) {
    const ConflictCriteria criteria = params.criteria(own_share(request, i, params));
    if (criteria.holds(closest_approach(own, request.intruders[i]))) return false;
  }
  return true;
}

PcaPlanner::PcaPlanner(const PcaParams& params) : params_(params) {
  PcaParams::table().check(params_);
}

PcaPlanner::Return PcaPlanner::return_turn(const PolicyRequest& request,
                                           double max_turn_rad) const {
  const double heading = request.own.heading_rad;
  const double full = flyable_turn(heading, request.goal_m - request.own.position, max_turn_rad);
  if (full == 0.0) return {0.0, 0};
  if (keeps_separation(request, params_, heading + full)) return {full, 1};
  // The largest part of the turn found to keep the separation; none of it holds the heading,
  // which the last step's resolution left out of conflict.
  double kept = 0.0, lost = 1.0;
  for (int i = 0; i < kReturnHalvings; ++i) {
    const double mid = 0.5 * (kept + lost);
    if (keeps_separation(request, params_, heading + mid * full)) {
      kept = mid;
    } else {
      lost = mid;
    }
  }
  return {kept * full, 1 + kReturnHalvings};
}

PolicyResult PcaPlanner::command(const PolicyRequest& request) {
  const double heading = request.own.heading_rad;
  const double max_turn_rad = request.spec.max_turn_rate_rad_s * request.step_s;
  const PcaResolution resolution = combined_resolution(request, params_);
  const Return decided =
      resolution.conflicts > 0
          ? Return{flyable_turn(heading, request.own_velocity_mps + resolution.change_mps,
                                max_turn_rad),
                   0}
          : return_turn(request, max_turn_rad);

  PolicyResult out;
  out.command = VelocityCommand::heading(wrap_two_pi(heading + decided.turn_rad),
                                         kHoldSteps * request.step_s);
  // Closest approaches computed: one per intruder, and one per intruder for each heading
  // checked on the way back.
  out.work = request.intruders.size() * std::size_t(1 + decided.checks);
  return out;
}

}  // namespace uavca
