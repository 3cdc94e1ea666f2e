#pragma once
// The distance from a point to a segment, and to a polyline: how far a flown position is from
// a planned path, for the tests that compare the two.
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

}  // namespace uavca::testing_support
