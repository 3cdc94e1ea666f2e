// The obstacle index holds only the cells its segments touch; what it answers must be what a
// grid over the whole field answers: every segment whose grown box covers the point's cell
// (positions outside the field in its edge cells), in (obstacle, segment) order.
#include "planners/sipp/obstacle_index.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace uavca {
namespace {

constexpr double kCell_m = 25.0;  // the index's cell

int field_cell(double v, int cells) {
  return std::clamp(int(std::floor(v / kCell_m)), 0, cells - 1);
}

// The field-wide grid's answer, by testing every segment.
std::vector<SegmentRef> near_reference(const std::vector<MovingObstacle>& obstacles, double field_m,
                                       double reach_m, Vec2 p) {
  const int cells = std::max(1, int(std::ceil(field_m / kCell_m)));
  const int px = field_cell(p.x, cells);
  const int py = field_cell(p.y, cells);
  std::vector<SegmentRef> out;
  for (std::uint32_t o = 0; o < obstacles.size(); ++o) {
    for (std::uint32_t s = 0; s < obstacles[o].segments(); ++s) {
      Vec2 lo, hi;
      const double grow = obstacles[o].segment_box(s, lo, hi) + reach_m;
      if (px >= field_cell(lo.x - grow, cells) && px <= field_cell(hi.x + grow, cells) &&
          py >= field_cell(lo.y - grow, cells) && py <= field_cell(hi.y + grow, cells)) {
        out.push_back({o, s});
      }
    }
  }
  return out;
}

bool same(std::span<const SegmentRef> a, const std::vector<SegmentRef>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](SegmentRef x, SegmentRef y) {
    return x.obstacle == y.obstacle && x.segment == y.segment;
  });
}

TEST(ObstacleIndex, AnswersWhatAGridOverTheWholeFieldAnswers) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const double field_m : {500.0, 20000.0}) {
    // Claims near one corner of the field, some reaching past its edge, and one predicted
    // intruder in the middle: the rectangle held is far smaller than the field.
    std::vector<MovingObstacle> obstacles;
    for (int k = 0; k < 12; ++k) {
      Intent claim;
      claim.speed_mps = 5.0;
      Vec2 at{-40.0 + 300.0 * unit(rng), -40.0 + 300.0 * unit(rng)};
      for (int i = 0; i < 8; ++i) {
        claim.path_m.push_back(at);
        at = at + Vec2{10.0 * (unit(rng) - 0.5), 10.0 * (unit(rng) - 0.5)};
      }
      obstacles.push_back(MovingObstacle::claimed(claim, 15.0, 35.0));
    }
    obstacles.push_back(
        MovingObstacle::predicted({{field_m / 2, field_m / 2}, {3.0, -4.0}}, 12.0, 35.0, 0.5));

    ObstacleIndex index;
    index.build(obstacles, field_m, 11.0);
    int nonempty = 0;
    for (int i = 0; i < 4000; ++i) {
      // Points anywhere in the field and a little outside it.
      const Vec2 p{-100.0 + (field_m + 200.0) * unit(rng), -100.0 + (field_m + 200.0) * unit(rng)};
      const Vec2 q{-60.0 + 400.0 * unit(rng), -60.0 + 400.0 * unit(rng)};  // near the claims
      for (const Vec2 point : {p, q}) {
        const auto expected = near_reference(obstacles, field_m, 11.0, point);
        ASSERT_TRUE(same(index.near(point), expected))
            << "field " << field_m << " at (" << point.x << ", " << point.y << ")";
        nonempty += !expected.empty();
      }
    }
    EXPECT_GT(nonempty, 500);  // the points did find segments, not only empty cells
  }
}

TEST(ObstacleIndex, WithNoObstaclesNothingIsNear) {
  ObstacleIndex index;
  index.build({}, 1000.0, 10.0);
  EXPECT_TRUE(index.near({500.0, 500.0}).empty());
  EXPECT_TRUE(index.near({-5.0, 2000.0}).empty());
}

}  // namespace
}  // namespace uavca
