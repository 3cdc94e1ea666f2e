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
  const double half_turn = 0.5 * omega * dt_s;
  // The arc flown at a constant rate is a chord of length v dt sin(x)/x (x = half the turn)
  // along the mean heading; this form stays exact as the turn rate goes to zero, where the
  // textbook r (cos h0 - cos h1) cancels to noise.
  const double sinc = std::abs(half_turn) < 1e-4 ? 1.0 - half_turn * half_turn / 6.0
                                                 : std::sin(half_turn) / half_turn;
  const Vec2 delta = heading_unit(h0 + half_turn) * (spec.speed_mps * dt_s * sinc);
  const double h1 = h0 + 2.0 * half_turn;
  return {{from.position + delta, wrap_two_pi(h1)}, omega};
}

}  // namespace uavca
