#pragma once
// An oracle for clearance checks that shares no closest-approach algebra with the code it
// checks: the least distance between a straight move and an intruder, by sampling.
#include <algorithm>
#include <limits>

#include "detect/cpa.hpp"

namespace uavca::testing_support {

// The least distance between a UAV moving straight from `from` to `to` over [t0, t1] and an
// intruder flying straight on, from `samples` (at least 2) evenly spaced moments, both ends
// included.
inline double sampled_least_distance(Vec2 from, double t0, Vec2 to, double t1,
                                     const Track& intruder, int samples) {
  double least = std::numeric_limits<double>::infinity();
  for (int k = 0; k < samples; ++k) {
    const double f = double(k) / (samples - 1);
    const Vec2 own = from + (to - from) * f;
    const Vec2 other = intruder.position_m + intruder.velocity_mps * (t0 + f * (t1 - t0));
    least = std::min(least, distance(own, other));
  }
  return least;
}

}  // namespace uavca::testing_support
