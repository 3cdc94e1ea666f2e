// Angles: headings clockwise from north, wrapping to the documented intervals.
#include "core/angle.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/rng.hpp"

namespace uavca {
namespace {

constexpr double kEps = 1e-12;

TEST(WrapPi, TableOfValues) {
  struct Case {
    double in, out;
  };
  const Case cases[] = {
      {0.0, 0.0},
      {0.1, 0.1},
      {-0.1, -0.1},
      {kPi, kPi},   // the interval is (-pi, pi]: pi stays
      {-kPi, kPi},  // and -pi maps to pi
      {1.5 * kPi, -0.5 * kPi},
      {-1.5 * kPi, 0.5 * kPi},
      {2.0 * kPi + 0.1, 0.1},
      {-2.0 * kPi - 0.1, -0.1},
      {7.0 * kPi, kPi},
  };
  for (const auto& c : cases) {
    EXPECT_NEAR(wrap_pi(c.in), c.out, kEps) << "wrap_pi(" << c.in << ")";
  }
}

TEST(WrapTwoPi, TableOfValues) {
  struct Case {
    double in, out;
  };
  const Case cases[] = {
      {0.0, 0.0},
      {0.1, 0.1},
      {-0.1, 2.0 * kPi - 0.1},
      {2.0 * kPi, 0.0},
      {3.5 * kPi, 1.5 * kPi},
      {-0.5 * kPi, 1.5 * kPi},
      {-1e-20, 0.0},  // would round to 2 pi itself, which is outside [0, 2 pi)
  };
  for (const auto& c : cases) {
    EXPECT_NEAR(wrap_two_pi(c.in), c.out, kEps) << "wrap_two_pi(" << c.in << ")";
  }
}

TEST(Wrap, PropertyIntervalsAndEquivalenceOverRandomAngles) {
  Rng rng(12345);
  for (int i = 0; i < 10000; ++i) {
    const double a = rng.uniform(-100.0, 100.0);
    const double p = wrap_pi(a);
    const double t = wrap_two_pi(a);
    EXPECT_GT(p, -kPi);
    EXPECT_LE(p, kPi);
    EXPECT_GE(t, 0.0);
    EXPECT_LT(t, 2.0 * kPi);
    // Same direction as the input: the difference is a whole number of turns.
    const double turns_p = (a - p) / (2.0 * kPi);
    const double turns_t = (a - t) / (2.0 * kPi);
    EXPECT_NEAR(turns_p, std::round(turns_p), 1e-9);
    EXPECT_NEAR(turns_t, std::round(turns_t), 1e-9);
  }
}

TEST(HeadingUnit, NorthEastSouthWestClockwise) {
  struct Case {
    double heading_rad;
    Vec2 unit;
  };
  const double s = std::sqrt(0.5);
  const Case cases[] = {
      {0.0, {0.0, 1.0}},         // north
      {0.25 * kPi, {s, s}},      // north-east
      {0.5 * kPi, {1.0, 0.0}},   // east: clockwise from north
      {kPi, {0.0, -1.0}},        // south
      {1.5 * kPi, {-1.0, 0.0}},  // west
      {deg_to_rad(30.0), {0.5, std::sqrt(3.0) / 2.0}},
  };
  for (const auto& c : cases) {
    const Vec2 u = heading_unit(c.heading_rad);
    EXPECT_NEAR(u.x, c.unit.x, kEps) << c.heading_rad;
    EXPECT_NEAR(u.y, c.unit.y, kEps) << c.heading_rad;
  }
}

TEST(HeadingOf, CardinalDirectionsAndZeroVector) {
  EXPECT_NEAR(heading_of({0.0, 1.0}), 0.0, kEps);
  EXPECT_NEAR(heading_of({3.0, 0.0}), 0.5 * kPi, kEps);
  EXPECT_NEAR(heading_of({0.0, -2.0}), kPi, kEps);
  EXPECT_NEAR(heading_of({-1.0, 0.0}), 1.5 * kPi, kEps);
  EXPECT_NEAR(heading_of({1.0, 1.0}), 0.25 * kPi, kEps);
  EXPECT_NEAR(heading_of({-1.0, 1.0}), 1.75 * kPi, kEps);  // north-west, in [0, 2 pi)
  EXPECT_EQ(heading_of({0.0, 0.0}), 0.0);                  // documented: north
}

TEST(HeadingOf, InvertsHeadingUnit) {
  Rng rng(7);
  for (int i = 0; i < 1000; ++i) {
    const double h = rng.uniform(0.0, 2.0 * kPi);
    EXPECT_NEAR(wrap_pi(heading_of(heading_unit(h) * 3.7) - h), 0.0, 1e-12);
  }
}

TEST(Degrees, Conversion) {
  EXPECT_NEAR(deg_to_rad(180.0), kPi, kEps);
  EXPECT_NEAR(rad_to_deg(0.5 * kPi), 90.0, kEps);
  EXPECT_NEAR(rad_to_deg(deg_to_rad(22.0)), 22.0, kEps);
}

}  // namespace
}  // namespace uavca
