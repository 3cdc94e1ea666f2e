// Closest point of approach (Eq. 2.1-2.5) against hand-computed cases.
#include "detect/cpa.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace uavca {
namespace {

struct CpaCase {
  const char* name;
  Track own, intruder;
  double tau_s, miss_m, range_m;
  Vec2 miss_vector;
};

// Without this, gtest prints the value's bytes, padding and string buffers included, which
// reads uninitialised memory (valgrind's memcheck reports it).
void PrintTo(const CpaCase& c, std::ostream* os) { *os << c.name; }

class ClosestApproachTable : public testing::TestWithParam<CpaCase> {};

TEST_P(ClosestApproachTable, MatchesHandArithmetic) {
  const CpaCase& c = GetParam();
  const ClosestApproach a = closest_approach(c.own, c.intruder);
  EXPECT_NEAR(a.tau_s, c.tau_s, 1e-12);
  EXPECT_NEAR(a.miss_distance_m, c.miss_m, 1e-9);
  EXPECT_NEAR(a.range_m, c.range_m, 1e-9);
  EXPECT_NEAR(a.miss_m.x, c.miss_vector.x, 1e-9);
  EXPECT_NEAR(a.miss_m.y, c.miss_vector.y, 1e-9);
  // Seen from the intruder: the same time and distance, the miss vector reversed.
  const ClosestApproach b = closest_approach(c.intruder, c.own);
  EXPECT_NEAR(b.tau_s, a.tau_s, 1e-12);
  EXPECT_NEAR(b.miss_distance_m, a.miss_distance_m, 1e-9);
  EXPECT_NEAR(b.miss_m.x, -a.miss_m.x, 1e-9);
  EXPECT_NEAR(b.miss_m.y, -a.miss_m.y, 1e-9);
}

// r = intruder - own, c = v_intruder - v_own, tau = -(r.c)/(c.c), r_m = r + c tau.
INSTANTIATE_TEST_SUITE_P(
    HandComputed, ClosestApproachTable,
    testing::Values(
        // r = (100, 0), c = (-10, 0): tau = 1000 / 100 = 10, r_m = 0.
        CpaCase{"head_on", {{0, 0}, {5, 0}}, {{100, 0}, {-5, 0}}, 10.0, 0.0, 100.0, {0, 0}},
        // Both reach (50, 0) at t = 10: r = (50, -50), c = (-5, 5): r.c = -500, c.c = 50.
        CpaCase{"crossing_90",
                {{0, 0}, {5, 0}},
                {{50, -50}, {0, 5}},
                10.0,
                0.0,
                std::sqrt(5000.0),
                {0, 0}},
        // r = (50, -40), c = (-5, 5): r.c = -450, tau = 9, r_m = (5, 5).
        CpaCase{"crossing_90_offset",
                {{0, 0}, {5, 0}},
                {{50, -40}, {0, 5}},
                9.0,
                std::sqrt(50.0),
                std::sqrt(4100.0),
                {5, 5}},
        // Same velocity: c = 0, the range never changes; tau 0 and the miss is the range.
        CpaCase{"parallel_same_velocity",
                {{0, 0}, {5, 0}},
                {{0, 20}, {5, 0}},
                0.0,
                20.0,
                20.0,
                {0, 20}},
        // Diverging: r = (40, 0), c = (10, 0): tau = -4, r_m = 0 in the past.
        CpaCase{"diverging", {{0, 0}, {-5, 0}}, {{40, 0}, {5, 0}}, -4.0, 0.0, 40.0, {0, 0}},
        // A general case: r = (30, -30), c = (-4, 2): r.c = -180, c.c = 20, tau = 9,
        // r_m = (30 - 36, -30 + 18) = (-6, -12).
        CpaCase{"general",
                {{10, 20}, {1, 2}},
                {{40, -10}, {-3, 4}},
                9.0,
                std::sqrt(180.0),
                std::sqrt(1800.0),
                {-6, -12}},
        // Overtaking from behind on a parallel line 10 m off: r = (-50, 10), c = (2, 0).
        CpaCase{"overtaking",
                {{0, 0}, {5, 0}},
                {{-50, 10}, {7, 0}},
                25.0,
                10.0,
                std::sqrt(2600.0),
                {0, 10}}),
    [](const testing::TestParamInfo<CpaCase>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace uavca
