#pragma once
// Shared by the ORCA tests: the thesis's speed, a half-plane written as a bound, and a vector
// comparison that names the component that differs.
#include <gtest/gtest.h>

#include "core/vec2.hpp"
#include "planners/orca/half_plane.hpp"

namespace uavca::orca_test {

inline constexpr double kSpeed = 5.0;

// The half-plane n . v <= offset, n a unit vector: its inward normal is -n.
inline HalfPlane at_most(Vec2 n, double offset) {
  const Vec2 unit = n / norm(n);
  return {unit * offset, {-unit.y, unit.x}};
}

inline void expect_near(Vec2 a, Vec2 b, double tol = 1e-9) {
  EXPECT_NEAR(a.x, b.x, tol) << "x";
  EXPECT_NEAR(a.y, b.y, tol) << "y";
}

}  // namespace uavca::orca_test
