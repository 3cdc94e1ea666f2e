// The dangerous grids' two rules. The swept rule is checked against dense sampling of the
// distance along each move (no closest-approach algebra), and against the pass-through that the
// thesis's cell rule cannot see: two tracks crossing inside a 2 x 2 block of cells.
#include "planners/astar/danger_grid.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/rng.hpp"
#include "support/sampled_distance.hpp"
#include "support/thesis_field.hpp"

namespace uavca {
namespace {

using testing_support::kThesisField;
using testing_support::sampled_least_distance;

constexpr double kClearance_m = 8.0;

DangerGrid swept_grid(const std::vector<Track>& intruders) {
  return DangerGrid(kThesisField, intruders, 1.0, {DangerModel::kSwept, 0, kClearance_m});
}

TEST(SweptDangerRule, AgreesWithDenseSamplingOverRandomMoves) {
  Rng rng(16);
  constexpr int kSamples = 4001;
  int blocked = 0;
  int clear = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    // A move of up to two cells' diagonal, starting up to 40 s into the plan, and an intruder
    // placed so that the pair passes within about 20 m.
    const Vec2 from{rng.uniform(200, 300), rng.uniform(200, 300)};
    const Vec2 to = from + Vec2{rng.uniform(-10, 10), rng.uniform(-10, 10)};
    const double t0 = rng.uniform(0, 40);
    const double t1 = t0 + rng.uniform(0.5, 3.0);
    const Vec2 v{rng.uniform(-8, 8), rng.uniform(-8, 8)};
    const Vec2 meet = from + Vec2{rng.uniform(-12, 12), rng.uniform(-12, 12)};
    const double meet_s = rng.uniform(t0 - 1, t1 + 1);
    const Track intruder{meet - v * meet_s, v};

    const double least = sampled_least_distance(from, t0, to, t1, intruder, kSamples);
    // Between two samples the distance changes by at most the relative speed times half the
    // sampling interval: a verdict is owed only beyond that margin.
    const double speed = norm((to - from) / (t1 - t0) - v);
    const double margin = speed * (t1 - t0) / (kSamples - 1) + 1e-9;
    const bool verdict = swept_grid({intruder}).sweep_blocked(from, t0, to, t1);
    if (least < kClearance_m - margin) {
      EXPECT_TRUE(verdict) << "trial " << trial << ": passes " << least << " m";
      ++blocked;
    } else if (least > kClearance_m + margin) {
      EXPECT_FALSE(verdict) << "trial " << trial << ": passes " << least << " m";
      ++clear;
    }
  }
  // The draw exercises both verdicts, many times each.
  EXPECT_GT(blocked, 500);
  EXPECT_GT(clear, 500);
}

TEST(SweptDangerRule, AnyIntruderOfSeveralBlocks) {
  const Track far{{400.0, 400.0}, {0.0, 0.0}};
  const Track near{{110.0, 103.0}, {0.0, 0.0}};  // 3 m off the move's middle
  const Vec2 from{105.0, 100.0}, to{115.0, 100.0};
  EXPECT_FALSE(swept_grid({far}).sweep_blocked(from, 0.0, to, 2.0));
  EXPECT_TRUE(swept_grid({far, near}).sweep_blocked(from, 0.0, to, 2.0));
  EXPECT_TRUE(swept_grid({near, far}).sweep_blocked(from, 0.0, to, 2.0));
  EXPECT_FALSE(swept_grid({}).sweep_blocked(from, 0.0, to, 2.0));
}

// Own UAV moves diagonally from cell (10, 10) to (11, 11) in 1.41 s; the intruder moves the
// other diagonal, from (11, 10) to (10, 11), over the same time: the two tracks meet at the
// corner the four cells share. The cell rule sees the arrival cells only, (11, 11) and
// (10, 11), and no swap; the swept rule sees the meeting.
TEST(DangerRules, TracksCrossingInsideABlockOfFourCells) {
  const Vec2 own_from = kThesisField.center_of({10, 10});
  const Vec2 own_to = kThesisField.center_of({11, 11});
  const double move_s = std::sqrt(2.0) * kThesisField.cell_m / 5.0;
  const Vec2 intruder_from = kThesisField.center_of({11, 10});
  const Vec2 intruder_to = kThesisField.center_of({10, 11});
  const Track intruder{intruder_from, (intruder_to - intruder_from) / move_s};
  ASSERT_NEAR(sampled_least_distance(own_from, 0.0, own_to, move_s, intruder, 1001), 0.0, 1e-9);

  const DangerGrid cell(kThesisField, std::vector<Track>{intruder}, 1.0,
                        {DangerModel::kCell, 0, kClearance_m});
  EXPECT_FALSE(cell.move_blocked({10, 10}, 0, {11, 11}, int(std::lround(move_s))));
  EXPECT_TRUE(swept_grid({intruder}).sweep_blocked(own_from, 0.0, own_to, move_s));
}

// A diagonal move from 0.6 s to 2.0 s arrives at step 2; the intruder sits on the move's
// middle at 1.3 s only (it flies across the move): the cell rule checks step 2, where the
// intruder has gone.
TEST(DangerRules, TheMomentBetweenTwoStepsCounts) {
  const Vec2 from{102.5, 102.5}, to{107.5, 107.5};
  const Vec2 middle = (from + to) * 0.5;
  const Vec2 v{0.0, -10.0};
  const Track intruder{middle - v * 1.3, v};
  const DangerGrid cell(kThesisField, std::vector<Track>{intruder}, 1.0,
                        {DangerModel::kCell, 0, kClearance_m});
  EXPECT_FALSE(cell.move_blocked(kThesisField.cell_of(from), 1, kThesisField.cell_of(to), 2));
  EXPECT_TRUE(swept_grid({intruder}).sweep_blocked(from, 0.6, to, 2.0));
  // Three seconds later the same move passes 20 m behind it.
  EXPECT_FALSE(swept_grid({intruder}).sweep_blocked(from, 3.6, to, 5.0));
}

TEST(DangerRules, SweptBlockedCellsAreThoseWithinTheClearanceOfThePrediction) {
  const Track intruder{{252.5, 252.5}, {5.0, 0.0}};
  const DangerGrid grid = swept_grid({intruder});
  for (int step : {0, 3}) {
    const Vec2 p = intruder.position_m + intruder.velocity_mps * double(step);
    const std::vector<Cell> cells = grid.blocked_cells(step);
    // Every cell of the field whose centre is within the clearance, and no other.
    std::vector<Cell> expected;
    for (int ix = 0; ix < kThesisField.cells_per_side(); ++ix) {
      for (int iy = 0; iy < kThesisField.cells_per_side(); ++iy) {
        if (distance(kThesisField.center_of({ix, iy}), p) < kClearance_m) {
          expected.push_back({ix, iy});
        }
      }
    }
    const auto less = [](Cell a, Cell b) { return std::pair(a.ix, a.iy) < std::pair(b.ix, b.iy); };
    std::vector<Cell> sorted = cells;
    std::sort(sorted.begin(), sorted.end(), less);
    std::sort(expected.begin(), expected.end(), less);
    ASSERT_EQ(sorted.size(), expected.size()) << "step " << step;
    for (std::size_t i = 0; i < sorted.size(); ++i) EXPECT_EQ(sorted[i], expected[i]);
  }
}

}  // namespace
}  // namespace uavca
