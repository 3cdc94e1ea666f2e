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

// The generator keeps its promises or refuses with the reason (issue 20, point 2).
std::string refusal_of(const Field& field, int uavs, const GeneratorParams& params) {
  try {
    (void)generate_scenario(field, UavSpec{}, uavs, 1, params);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Generator, RefusesAFieldWhereNoLegFits) {
  // A 20 m field keeps 5 m margins: from its centre no 50 m leg stays inside (it used to put
  // every waypoint on the centre).
  const std::string why = refusal_of({20.0, 5.0}, 3, GeneratorParams{});
  EXPECT_NE(why.find("legs of 50 m do not fit in a 20 m field"), std::string::npos) << why;
  EXPECT_NE(why.find("lower leg_m or enlarge the field"), std::string::npos) << why;
  // 40 m leaves a 20 m square: half its diagonal, 14 m, is still short of a leg.
  EXPECT_FALSE(refusal_of({40.0, 5.0}, 3, GeneratorParams{}).empty());
  // The shortest field that fits the thesis's 50 m legs: margin 15 m, square side 50 * sqrt(2).
  EXPECT_EQ(refusal_of({30.0 + 50.0 * std::sqrt(2.0) + 0.01, 5.0}, 3, GeneratorParams{}), "");
}

TEST(Generator, RefusesAFieldSmallerThanAGridCell) {
  // It used to write a file that simulate then refused (cell_m larger than the field).
  GeneratorParams params;
  params.leg_m = 0.2;
  const std::string why = refusal_of({1.0, 5.0}, 1, params);
  EXPECT_NE(why.find("a 1 m field is smaller than one grid cell (cell_m 5 m)"), std::string::npos)
      << why;
}

TEST(Generator, RefusesStartsTooCrowdedForTheirSeparation) {
  // 200 discs of 15 m radius by random sequential addition jam near 190 in 470 m (a packing
  // density of about 0.55); the generator used to keep the last draw, 6.8 m from another.
  const std::string why = refusal_of({500.0, 5.0}, 200, GeneratorParams{});
  EXPECT_NE(why.find("cannot place 200 starts 30 m apart in a 500 m field"), std::string::npos)
      << why;
  EXPECT_NE(why.find("lower min_start_separation_m or enlarge the field"), std::string::npos);
  GeneratorParams bare;
  bare.min_start_separation_m = 0.0;
  EXPECT_EQ(refusal_of({500.0, 5.0}, 300, bare), "");
}

TEST(Generator, CrowdedButPossibleStartsAllKeepTheirSeparation) {
  // Checked pair by pair, not through the generator's buckets.
  const GeneratorParams params;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const Scenario s = generate_scenario({500.0, 5.0}, UavSpec{}, 120, seed, params);
    double closest = 1e9;
    for (std::size_t i = 0; i < s.uavs.size(); ++i) {
      for (std::size_t j = i + 1; j < s.uavs.size(); ++j) {
        closest = std::min(closest, distance(s.uavs[i].start, s.uavs[j].start));
      }
    }
    EXPECT_GE(closest, 30.0) << "seed " << seed;
  }
}

TEST(Generator, EveryLegIsAtLeastLegMWhereLegsBarelyFit) {
  // 2 km legs in a 2.5 km field (the airspace preset at 64 UAVs per km2): random directions
  // often leave the field, and the fallback toward the centre used to give legs of 0 m.
  GeneratorParams params;
  params.leg_m = 500.0;
  params.leg_max_m = 2000.0;
  const Field field{2500.0, 5.0};
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const Scenario s = generate_scenario(field, UavSpec{}, 400, seed, params);
    for (const auto& u : s.uavs) {
      Vec2 from = u.start;
      for (const Vec2 w : u.waypoints) {
        EXPECT_GE(distance(from, w), 500.0 - 2e-3) << u.id;
        EXPECT_LE(distance(from, w), 2000.0 + 2e-3) << u.id;
        EXPECT_GE(std::min(w.x, w.y), 15.0 - 1e-3) << u.id;
        EXPECT_LE(std::max(w.x, w.y), 2485.0 + 1e-3) << u.id;
        from = w;
      }
    }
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
