#include "core/angle.hpp"

#include <cmath>

namespace uavca {

double degrees_as_given(double rad) { return std::round(rad_to_deg(rad) * 1e9) / 1e9; }

double wrap_pi(double rad) {
  double r = std::remainder(rad, 2.0 * kPi);  // in [-pi, pi]
  if (r <= -kPi) r += 2.0 * kPi;
  return r;
}

double wrap_two_pi(double rad) {
  double r = std::fmod(rad, 2.0 * kPi);
  if (r < 0.0) r += 2.0 * kPi;
  if (r >= 2.0 * kPi) r = 0.0;
  return r;
}

Vec2 heading_unit(double heading_rad) { return {std::sin(heading_rad), std::cos(heading_rad)}; }

double heading_of(Vec2 d) {
  if (d.x == 0.0 && d.y == 0.0) return 0.0;
  return wrap_two_pi(std::atan2(d.x, d.y));
}

}  // namespace uavca
