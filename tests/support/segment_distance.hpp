#pragma once
// The distance from a point to a segment, and to a polyline: how far a flown position is from
// a planned path, for the tests that compare the two; and the least distance of two UAVs each
// flying a chord over the same tick, for the tests that measure separations from samples.
#include <algorithm>
#include <limits>
#include <vector>

#include "core/vec2.hpp"

namespace uavca::testing_support {

inline double segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len2 = norm2(ab);
  const double f = len2 > 0.0 ? std::clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return distance(p, a + ab * f);
}

inline double polyline_distance(Vec2 p, const std::vector<Vec2>& line) {
  double least = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < line.size(); ++i) {
    least = std::min(least, segment_distance(p, line[i - 1], line[i]));
  }
  return least;
}

// Least distance between two UAVs flying the chords a0-a1 and b0-b1 over the same tick, at
// constant speed along each: the closest approach of their relative motion, worked out here.
inline double chord_least_distance(Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1) {
  const Vec2 r = b0 - a0;
  const Vec2 c = (b1 - b0) - (a1 - a0);
  const double cc = norm2(c);
  const double f = cc > 0.0 ? std::clamp(-dot(r, c) / cc, 0.0, 1.0) : 0.0;
  return norm(r + c * f);
}

}  // namespace uavca::testing_support
