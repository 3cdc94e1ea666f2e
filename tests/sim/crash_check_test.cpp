// Crashes between samples: the least distance of two linear motions over one tick.
#include "sim/crash_check.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace uavca {
namespace {

TEST(MinDistanceOverTick, Table) {
  struct Case {
    const char* name;
    Vec2 a0, a1, b0, b1;
    double expected;
  };
  const Case cases[] = {
      // Head-on through each other: 5 m apart at both ends, 0 in the middle.
      {"pass_through", {0, 0}, {5, 0}, {5, 0}, {0, 0}, 0.0},
      {"pass_through_offset", {0, 0}, {10, 0}, {10, 4}, {0, 4}, 4.0},
      {"parallel_same_motion", {0, 0}, {1, 0}, {0, 3}, {1, 3}, 3.0},
      {"both_still", {1, 1}, {1, 1}, {4, 5}, {4, 5}, 5.0},
      {"closest_at_the_end", {0, 0}, {0, 0}, {10, 0}, {6, 0}, 6.0},
      {"closest_at_the_start", {0, 0}, {0, 0}, {6, 0}, {10, 0}, 6.0},
      // 90 degree crossing through the same point at the same moment.
      {"crossing", {0, 0}, {10, 0}, {5, -5}, {5, 5}, 0.0},
      // Crossing, one half a tick late: the relative motion is (-10, 10) from (5, -2.5).
      // s = -(r0.dr)/(dr.dr) = (50 + 25) / 200 = 0.375: r = (1.25, 1.25).
      {"crossing_late", {0, 0}, {10, 0}, {5, -2.5}, {5, 7.5}, std::sqrt(2.0 * 1.25 * 1.25)},
  };
  for (const auto& c : cases) {
    EXPECT_NEAR(min_distance_over_tick(c.a0, c.a1, c.b0, c.b1), c.expected, 1e-12) << c.name;
    EXPECT_NEAR(min_distance_over_tick(c.b0, c.b1, c.a0, c.a1), c.expected, 1e-12)
        << c.name << " (swapped)";
  }
}

TEST(MinDistanceOverTick, NeverMoreThanTheEndDistances) {
  // A property over a grid of motions: the minimum is at most both end distances.
  for (int i = 0; i < 20; ++i) {
    const Vec2 a0{double(i), 0.0}, a1{double(i) + 1.0, 0.5};
    const Vec2 b0{10.0 - i, 3.0}, b1{9.0 - i, 2.0};
    const double d = min_distance_over_tick(a0, a1, b0, b1);
    EXPECT_LE(d, distance(a0, b0) + 1e-12);
    EXPECT_LE(d, distance(a1, b1) + 1e-12);
    EXPECT_GE(d, 0.0);
  }
}

}  // namespace
}  // namespace uavca
