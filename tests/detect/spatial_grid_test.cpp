// The broad phase against brute force: on random point sets (seeded), with points on cell
// boundaries, outside any field, coincident, and radii from zero to beyond the points' spread,
// the grid's pairs are exactly the pairs within the radius, in the all-pairs loop's order.
#include "detect/spatial_grid.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <vector>

#include "core/rng.hpp"

namespace uavca {
namespace {

std::vector<IndexPair> brute_force(const std::vector<Vec2>& points, double radius_m) {
  std::vector<IndexPair> out;
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (std::size_t j = i + 1; j < points.size(); ++j) {
      if (norm(points[j] - points[i]) <= radius_m) out.push_back({i, j});
    }
  }
  return out;
}

void expect_brute_force(const std::vector<Vec2>& points, double radius_m, const char* what) {
  EXPECT_EQ(pairs_within(points, radius_m), brute_force(points, radius_m))
      << what << ", radius " << radius_m << ", " << points.size() << " points";
}

TEST(SpatialGrid, NoPairsWithFewerThanTwoPoints) {
  EXPECT_TRUE(pairs_within({}, 10.0).empty());
  const std::vector<Vec2> one{{3.0, 4.0}};
  EXPECT_TRUE(pairs_within(one, 10.0).empty());
}

TEST(SpatialGrid, RadiusIsInclusive) {
  const std::vector<Vec2> points{{0.0, 0.0}, {3.0, 4.0}, {10.0, 0.0}};
  EXPECT_EQ(pairs_within(points, 5.0), (std::vector<IndexPair>{{0, 1}}));
  EXPECT_EQ(pairs_within(points, 4.999), (std::vector<IndexPair>{}));
  EXPECT_EQ(pairs_within(points, 10.0), (std::vector<IndexPair>{{0, 1}, {0, 2}, {1, 2}}));
}

TEST(SpatialGrid, RandomPointSetsMatchBruteForce) {
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    Rng rng(seed);
    const double field_m = rng.uniform(10.0, 2000.0);
    const int count = int(rng.uniform(2.0, 400.0));
    std::vector<Vec2> points;
    for (int k = 0; k < count; ++k) {
      // A tenth of them outside the field, on either side.
      const double lo = -0.1 * field_m;
      const double hi = 1.1 * field_m;
      points.push_back({rng.uniform(lo, hi), rng.uniform(lo, hi)});
    }
    for (const double fraction : {0.0, 0.01, 0.05, 0.2, 1.0, 3.0}) {
      expect_brute_force(points, fraction * field_m, "random");
    }
  }
}

TEST(SpatialGrid, PointsOnCellBoundariesAndAtTheRadius) {
  // A lattice with the radius as its spacing: every point lies on a cell boundary and each
  // neighbour is exactly at the radius (or its diagonal just beyond).
  for (const double spacing_m : {1.0, 0.1, 4.11, 175.0, 30.0}) {
    std::vector<Vec2> points;
    for (int ix = -5; ix <= 5; ++ix) {
      for (int iy = -5; iy <= 5; ++iy) points.push_back({ix * spacing_m, iy * spacing_m});
    }
    for (const double k : {1.0, 1.0 - 1e-12, 1.0 + 1e-12, 1.4142135623730951, 2.0}) {
      expect_brute_force(points, k * spacing_m, "lattice");
    }
  }
}

TEST(SpatialGrid, CoincidentPoints) {
  Rng rng(7);
  std::vector<Vec2> points;
  for (int k = 0; k < 30; ++k) {
    const Vec2 p{rng.uniform(0.0, 50.0), rng.uniform(0.0, 50.0)};
    points.push_back(p);
    points.push_back(p);  // its twin
    if (k % 5 == 0) points.push_back(p);
  }
  for (int k = 0; k < 10; ++k) points.push_back({0.0, 0.0});
  for (const double radius_m : {0.0, 1e-9, 1.0, 10.0}) {
    expect_brute_force(points, radius_m, "coincident");
  }
  const std::vector<Vec2> origin(5, Vec2{0.0, 0.0});
  EXPECT_EQ(pairs_within(origin, 0.0).size(), 10u);
}

TEST(SpatialGrid, RadiusBeyondThePointsAndInfinite) {
  Rng rng(11);
  std::vector<Vec2> points;
  for (int k = 0; k < 60; ++k) points.push_back({rng.uniform(0.0, 500.0), rng.uniform(0.0, 500.0)});
  expect_brute_force(points, 1e4, "wide");
  expect_brute_force(points, 1e300, "huge");
  expect_brute_force(points, std::numeric_limits<double>::infinity(), "infinite");
  EXPECT_EQ(pairs_within(points, std::numeric_limits<double>::infinity()).size(), 60u * 59u / 2);
}

TEST(SpatialGrid, ManyPointsMatchBruteForce) {
  // Enough points for the radix sort of the cells (a comparison sort below 512), with
  // coincident points and far outliers among them.
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    Rng rng(seed);
    std::vector<Vec2> points;
    for (int k = 0; k < 2500; ++k) {
      points.push_back({rng.uniform(-500.0, 6000.0), rng.uniform(-500.0, 6000.0)});
    }
    for (int k = 0; k < 40; ++k) points.push_back(points[std::size_t(k * 17)]);
    for (const double radius_m : {0.0, 5.0, 30.0, 175.0, 2000.0}) {
      expect_brute_force(points, radius_m, "many");
    }
    points.push_back({-1e12, 3.0});
    points.push_back({1e12, -1e12});
    for (const double radius_m : {0.0, 5.0, 175.0})
      expect_brute_force(points, radius_m, "outlying");
  }
}

TEST(SpatialGrid, FarOutlyingPointsAndTinyRadius) {
  // Points far outside any field stretch the grid; a radius far below their spread too.
  std::vector<Vec2> points{{-1e12, 3.0}, {1e12, -1e12}, {0.0, 0.0},
                           {1e-7, 0.0},  {5.0, 5.0},    {-1e12, 3.0 + 1e-3}};
  for (const double radius_m : {0.0, 1e-7, 1e-3, 1.0, 1e12, 3e12}) {
    expect_brute_force(points, radius_m, "outlying");
  }
}

}  // namespace
}  // namespace uavca
