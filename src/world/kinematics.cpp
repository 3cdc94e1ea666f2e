#include "world/kinematics.hpp"

#include <algorithm>
#include <cmath>

#include "core/angle.hpp"

namespace uavca {

FlownTick fly_tick(const Pose& from, const UavSpec& spec, double commanded_heading_rad,
                   double dt_s) {
  const double error = wrap_pi(commanded_heading_rad - from.heading_rad);
  const double omega =
      std::clamp(error / dt_s, -spec.max_turn_rate_rad_s, spec.max_turn_rate_rad_s);
  const double h0 = from.heading_rad;
  const double h1 = h0 + omega * dt_s;
  Vec2 delta;
  if (std::abs(omega) < 1e-12) {
    delta = heading_unit(h0) * (spec.speed_mps * dt_s);
  } else {
    // Integral of v (sin h, cos h) with h = h0 + omega t over the tick.
    const double r = spec.speed_mps / omega;
    delta = {r * (std::cos(h0) - std::cos(h1)), r * (std::sin(h1) - std::sin(h0))};
  }
  return {{from.position + delta, wrap_two_pi(h1)}, omega};
}

}  // namespace uavca
