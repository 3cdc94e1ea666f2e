// The thesis generator (SPEC 2): seeded, nested, legs of leg_m, inside the margin, starts apart.
#include "world/generator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>
#include <string>

#include "core/error.hpp"

namespace uavca {
namespace {

void expect_same_uav(const UavMission& a, const UavMission& b) {
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.start, b.start);
  EXPECT_EQ(a.heading_rad, b.heading_rad);
  EXPECT_EQ(a.spec.speed_mps, b.spec.speed_mps);
  EXPECT_EQ(a.spec.max_turn_rate_rad_s, b.spec.max_turn_rate_rad_s);
  ASSERT_EQ(a.waypoints.size(), b.waypoints.size());
  for (std::size_t w = 0; w < a.waypoints.size(); ++w) EXPECT_EQ(a.waypoints[w], b.waypoints[w]);
}

TEST(Generator, SameSeedSameScenario) {
  const GeneratorParams params;
  for (const double size : {500.0, 1000.0}) {
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      const Scenario a = generate_scenario({size, 5.0}, UavSpec{}, 16, seed, params);
      const Scenario b = generate_scenario({size, 5.0}, UavSpec{}, 16, seed, params);
      ASSERT_EQ(a.uavs.size(), 16u);
      ASSERT_EQ(b.uavs.size(), 16u);
      EXPECT_EQ(a.field.size_m, size);
      for (std::size_t i = 0; i < a.uavs.size(); ++i) expect_same_uav(a.uavs[i], b.uavs[i]);
    }
  }
}

TEST(Generator, DifferentSeedsDiffer) {
  const GeneratorParams params;
  std::set<std::pair<double, double>> starts;
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    const Scenario s = generate_scenario({500.0, 5.0}, UavSpec{}, 1, seed, params);
    starts.insert({s.uavs[0].start.x, s.uavs[0].start.y});
  }
  EXPECT_EQ(starts.size(), 50u);
}

TEST(Generator, NestedTheNUavScenarioIsTheFirstNOfTheLargest) {
  const GeneratorParams params;
  for (const double size : {500.0, 1000.0}) {
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      const Scenario big = generate_scenario({size, 5.0}, UavSpec{}, 16, seed, params);
      for (const int n : {1, 2, 4, 8}) {
        SCOPED_TRACE(testing::Message() << "size " << size << " seed " << seed << " n " << n);
        const Scenario small = generate_scenario({size, 5.0}, UavSpec{}, n, seed, params);
        ASSERT_EQ(small.uavs.size(), std::size_t(n));
        for (int i = 0; i < n; ++i)
          expect_same_uav(small.uavs[std::size_t(i)], big.uavs[std::size_t(i)]);
      }
    }
  }
}

TEST(Generator, LegsAreLegLongExceptCentreFallbacks) {
  const GeneratorParams params;
  int legs = 0, fallbacks = 0;
  for (const double size : {500.0, 1000.0}) {
    const Vec2 centre{size / 2.0, size / 2.0};
    for (std::uint64_t seed = 1; seed <= 50; ++seed) {
      const Scenario s = generate_scenario({size, 5.0}, UavSpec{}, 16, seed, params);
      for (const auto& u : s.uavs) {
        ASSERT_EQ(u.waypoints.size(), 4u);
        Vec2 from = u.start;
        for (const Vec2 wp : u.waypoints) {
          const double leg = distance(from, wp);
          ++legs;
          // Points are kept to the millimetre: a leg is 50 m within a rounding of both ends.
          if (std::abs(leg - params.leg_m) > 2e-3) {
            EXPECT_EQ(wp, centre) << u.id << " seed " << seed << " leg " << leg;
            EXPECT_LT(leg, params.leg_m);
            ++fallbacks;
          }
          from = wp;
        }
      }
    }
  }
  EXPECT_EQ(legs, 2 * 50 * 16 * 4);
  EXPECT_LT(fallbacks, legs / 100);  // a fallback is rare with 7 tries
}

TEST(Generator, PointsInsideTheMarginAndKeptToTheMillimetre) {
  const GeneratorParams params;
  for (const double size : {500.0, 1000.0}) {
    const double lo = params.edge_margin_m, hi = size - params.edge_margin_m;
    for (std::uint64_t seed = 1; seed <= 50; ++seed) {
      const Scenario s = generate_scenario({size, 5.0}, UavSpec{}, 16, seed, params);
      for (const auto& u : s.uavs) {
        std::vector<Vec2> points{u.start};
        points.insert(points.end(), u.waypoints.begin(), u.waypoints.end());
        for (const Vec2 p : points) {
          EXPECT_GE(p.x, lo);
          EXPECT_LE(p.x, hi);
          EXPECT_GE(p.y, lo);
          EXPECT_LE(p.y, hi);
          EXPECT_EQ(std::round(p.x * 1000.0) / 1000.0, p.x);
          EXPECT_EQ(std::round(p.y * 1000.0) / 1000.0, p.y);
        }
      }
    }
  }
}

TEST(Generator, StartsAtLeastTheMinimumSeparationApart) {
  const GeneratorParams params;
  ASSERT_EQ(params.min_start_separation_m, 30.0);
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    const Scenario s = generate_scenario({500.0, 5.0}, UavSpec{}, 16, seed, params);
    for (std::size_t i = 0; i < s.uavs.size(); ++i) {
      for (std::size_t j = i + 1; j < s.uavs.size(); ++j) {
        EXPECT_GE(distance(s.uavs[i].start, s.uavs[j].start), 30.0)
            << "seed " << seed << " " << s.uavs[i].id << "-" << s.uavs[j].id;
      }
    }
  }
}

TEST(Generator, BareDrawWithoutSeparationStillNested) {
  // min_start_separation_m = 0 is the bare draw of the thesis; nesting still holds.
  GeneratorParams params;
  params.min_start_separation_m = 0.0;
  const Scenario big = generate_scenario({500.0, 5.0}, UavSpec{}, 16, 11, params);
  const Scenario small = generate_scenario({500.0, 5.0}, UavSpec{}, 4, 11, params);
  for (int i = 0; i < 4; ++i) expect_same_uav(small.uavs[std::size_t(i)], big.uavs[std::size_t(i)]);
}

TEST(Generator, IdsSpecAndParameters) {
  GeneratorParams params;
  params.leg_m = 30.0;
  params.waypoints_per_uav = 6;
  UavSpec spec;
  spec.speed_mps = 7.0;
  const Scenario s = generate_scenario({1000.0, 5.0}, spec, 5, 3, params);
  std::set<std::string> ids;
  for (const auto& u : s.uavs) {
    ids.insert(u.id);
    EXPECT_EQ(u.spec.speed_mps, 7.0);
    EXPECT_FALSE(u.heading_rad.has_value());  // starts pointed at the first waypoint
    ASSERT_EQ(u.waypoints.size(), 6u);
    EXPECT_NEAR(distance(u.start, u.waypoints[0]), 30.0, 2e-3);
  }
  EXPECT_EQ(ids, (std::set<std::string>{"u0", "u1", "u2", "u3", "u4"}));
}

TEST(Generator, TinyFieldFallsBackToTheCentre) {
  // A 40 m field (margin shrinks to 10 m) cannot hold a 50 m leg: every waypoint is the centre.
  const Scenario s = generate_scenario({40.0, 5.0}, UavSpec{}, 3, 1, GeneratorParams{});
  for (const auto& u : s.uavs) {
    EXPECT_GE(u.start.x, 10.0);
    EXPECT_LE(u.start.x, 30.0);
    for (const Vec2 wp : u.waypoints) EXPECT_EQ(wp, (Vec2{20.0, 20.0}));
  }
}

// The large airspaces' generator (issue 8): legs of 500 m to 2 km across 20 km, still nested.
TEST(Generator, LargeAirspaceLegsSpanTheirRangeAndStayNested) {
  GeneratorParams params;
  params.leg_m = 500.0;
  params.leg_max_m = 2000.0;
  const Field field{20000.0, 5.0};
  const Scenario big = generate_scenario(field, UavSpec{}, 400, 7, params);
  const Scenario small = generate_scenario(field, UavSpec{}, 100, 7, params);
  for (std::size_t i = 0; i < small.uavs.size(); ++i) expect_same_uav(small.uavs[i], big.uavs[i]);
  double shortest = 1e9, longest = 0.0;
  for (const auto& u : big.uavs) {
    Vec2 from = u.start;
    for (const Vec2 w : u.waypoints) {
      const double leg = distance(from, w);
      EXPECT_TRUE(field.contains(w));
      // A millimetre either way: points are kept to the millimetre.
      EXPECT_GE(leg, 500.0 - 2e-3);
      EXPECT_LE(leg, 2000.0 + 2e-3);
      shortest = std::min(shortest, leg);
      longest = std::max(longest, leg);
      from = w;
    }
  }
  EXPECT_LT(shortest, 600.0);
  EXPECT_GT(longest, 1900.0);
  // At or below leg_m, leg_max_m changes nothing: the thesis's draw is the thesis's.
  GeneratorParams thesis;
  GeneratorParams same = thesis;
  same.leg_max_m = thesis.leg_m;
  const Scenario a = generate_scenario({500.0, 5.0}, UavSpec{}, 16, 3, thesis);
  const Scenario b = generate_scenario({500.0, 5.0}, UavSpec{}, 16, 3, same);
  for (std::size_t i = 0; i < a.uavs.size(); ++i) expect_same_uav(a.uavs[i], b.uavs[i]);
}

TEST(GeneratorParams, TableRejectsBadValues) {
  GeneratorParams p;
  const auto& t = GeneratorParams::table();
  t.set(p, "leg_m", "40");
  EXPECT_EQ(p.leg_m, 40.0);
  EXPECT_THROW(t.set(p, "leg_m", "0"), InputError);
  EXPECT_THROW(t.set(p, "waypoints_per_uav", "2.5"), InputError);
  EXPECT_THROW(t.set(p, "min_start_separation_m", "-1"), InputError);
  EXPECT_THROW(t.set(p, "legs", "3"), InputError);
}

}  // namespace
}  // namespace uavca
