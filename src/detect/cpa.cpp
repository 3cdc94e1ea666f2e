#include "detect/cpa.hpp"

namespace uavca {

ClosestApproach closest_approach(const Track& own, const Track& intruder) {
  const Vec2 r = intruder.position_m - own.position_m;      // relative position
  const Vec2 c = intruder.velocity_mps - own.velocity_mps;  // relative velocity, Eq. 2.2
  const double cc = dot(c, c);
  ClosestApproach out;
  out.range_m = norm(r);
  out.tau_s = cc > 0.0 ? -dot(r, c) / cc : 0.0;
  out.miss_m = r + c * out.tau_s;
  out.miss_distance_m = norm(out.miss_m);
  return out;
}

}  // namespace uavca
