#include "planners/apf/steering.hpp"

#include <algorithm>
#include <cmath>

#include "core/angle.hpp"

namespace uavca {
namespace {

// A force this much smaller than the unit attraction has no direction worth following.
constexpr double kVanishingForce = 1e-9;
// Within this of straight back, left and right are the same turn; the right one is taken.
constexpr double kStraightBack_rad = deg_to_rad(5.0);
// Decision steps the steered heading is held before the UAV turns to the goal.
constexpr double kHoldSteps = 2.0;

}  // namespace

double steered_heading(const PolicyRequest& request, Vec2 force) {
  const double heading = request.own.heading_rad;
  if (norm(force) < kVanishingForce) return heading;
  double turn = wrap_pi(heading_of(force) - heading);
  if (std::abs(turn) > kPi - kStraightBack_rad) turn = std::abs(turn);
  const double max_turn = request.spec.max_turn_rate_rad_s * request.step_s;
  return wrap_two_pi(heading + std::clamp(turn, -max_turn, max_turn));
}

VelocityCommand steered_command(const PolicyRequest& request, double heading_rad) {
  return VelocityCommand::heading(heading_rad, kHoldSteps * request.step_s);
}

}  // namespace uavca
