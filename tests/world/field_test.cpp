// The field and its cells: south-west corner at (0, 0), x east, y north.
#include "world/field.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/angle.hpp"
#include "world/uav.hpp"

namespace uavca {
namespace {

TEST(Field, CellsPerSide) {
  EXPECT_EQ((Field{500.0, 5.0}).cells_per_side(), 100);
  EXPECT_EQ((Field{1000.0, 5.0}).cells_per_side(), 200);
  EXPECT_EQ((Field{502.0, 5.0}).cells_per_side(), 101);  // a partial cell at the edge counts
}

TEST(Field, ContainsIsInclusiveOfTheEdges) {
  const Field f{500.0, 5.0};
  EXPECT_TRUE(f.contains({0.0, 0.0}));
  EXPECT_TRUE(f.contains({500.0, 500.0}));
  EXPECT_TRUE(f.contains({250.0, 0.0}));
  EXPECT_FALSE(f.contains({-1e-9, 250.0}));
  EXPECT_FALSE(f.contains({250.0, 500.0001}));
}

TEST(Field, CellOfAndCentreOf) {
  const Field f{500.0, 5.0};
  EXPECT_EQ(f.cell_of({0.0, 0.0}), (Cell{0, 0}));
  EXPECT_EQ(f.cell_of({4.999, 5.0}), (Cell{0, 1}));
  EXPECT_EQ(f.cell_of({102.5, 252.5}), (Cell{20, 50}));
  EXPECT_EQ(f.cell_of({500.0, 500.0}), (Cell{99, 99}));  // the far edge belongs to the last cell
  EXPECT_EQ(f.cell_of({-20.0, 600.0}), (Cell{0, 99}));   // outside: the nearest edge cell
  EXPECT_EQ(f.center_of({0, 0}), (Vec2{2.5, 2.5}));
  EXPECT_EQ(f.center_of({20, 50}), (Vec2{102.5, 252.5}));
  EXPECT_TRUE(f.in_grid({99, 0}));
  EXPECT_FALSE(f.in_grid({100, 0}));
  EXPECT_FALSE(f.in_grid({0, -1}));
}

TEST(Field, ClampKeepsPointsInside) {
  const Field f{500.0, 5.0};
  EXPECT_EQ(f.clamp({-3.0, 600.0}), (Vec2{0.0, 500.0}));
  EXPECT_EQ(f.clamp({10.0, 20.0}), (Vec2{10.0, 20.0}));
}

TEST(UavSpec, TurnRadiusOfTheThesisUav) {
  const UavSpec spec;
  EXPECT_EQ(spec.speed_mps, 5.0);
  EXPECT_NEAR(spec.max_turn_rate_rad_s, deg_to_rad(22.0), 1e-15);
  EXPECT_NEAR(spec.turn_radius_m(), 13.02, 0.01);  // SPEC 1: 13.0 m
}

}  // namespace
}  // namespace uavca
