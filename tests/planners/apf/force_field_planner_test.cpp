// The `force-field` planner: the field's shape (stronger ahead of an intruder than behind it),
// its range, own field's growth near the waypoint, the head-on tie-break and its parameters.
#include "planners/apf/force_field_planner.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "core/angle.hpp"
#include "core/error.hpp"
#include "sim/guidance.hpp"

namespace uavca {
namespace {

PolicyRequest north_bound(Vec2 own_m, const std::vector<Track>& intruders) {
  PolicyRequest r;
  r.own = {own_m, 0.0};
  r.own_velocity_mps = {0.0, 5.0};
  r.goal_m = own_m + Vec2{0.0, 200.0};  // beyond the growth range: own field at base size
  r.intruders = intruders;
  return r;
}

TEST(ForceField, RepulsionIsStrongerAheadOfAnIntruderThanBehindIt) {
  // An intruder flying east; own UAV, heading north, 40 m ahead of it or 40 m behind it. Own
  // field sees the intruder abeam either way, so only the intruder's field differs.
  const std::vector<Track> intruder{{{250.0, 250.0}, {5.0, 0.0}}};
  const ForceFieldParams params;
  const Vec2 ahead = force_field_repulsion(north_bound({290.0, 250.0}, intruder), params);
  const Vec2 behind = force_field_repulsion(north_bound({210.0, 250.0}, intruder), params);
  EXPECT_GT(norm(ahead), norm(behind));
  EXPECT_GT(norm(ahead), 0.0);
  EXPECT_GT(ahead.x, 0.0);  // away from the intruder
  const EllipticalField field = intruder_field(intruder[0], params);
  EXPECT_LT(field.elliptical_distance({290.0, 250.0}), field.elliptical_distance({210.0, 250.0}));
}

TEST(ForceField, VanishesOutsideBothFields) {
  const ForceFieldParams params;
  // 100 m abeam of an intruder flying alongside: outside its field and own (59 m abeam).
  const std::vector<Track> alongside{{{350.0, 250.0}, {0.0, 5.0}}};
  const PolicyRequest r = north_bound({250.0, 250.0}, alongside);
  EXPECT_EQ(force_field_repulsion(r, params), Vec2{});
  const Vec2 f = force_field_resultant(r, params);
  EXPECT_NEAR(f.x, 0.0, 1e-12);
  EXPECT_NEAR(f.y, 1.0, 1e-12);
  EXPECT_EQ(field_magnitude(1.0, 1.0), 0.0);
  EXPECT_GT(field_magnitude(0.9, 1.0), 0.0);
}

TEST(ForceField, OwnFieldGrowsAsTheWaypointNears) {
  ForceFieldParams params;
  params.goal_growth = 0.5;
  params.growth_range_m = 50.0;
  EXPECT_DOUBLE_EQ(goal_growth_scale(80.0, params), 1.0);
  EXPECT_DOUBLE_EQ(goal_growth_scale(50.0, params), 1.0);
  EXPECT_DOUBLE_EQ(goal_growth_scale(25.0, params), 1.25);
  EXPECT_DOUBLE_EQ(goal_growth_scale(0.0, params), 1.5);
  PolicyRequest far = north_bound({250.0, 250.0}, {});
  PolicyRequest near = far;
  near.goal_m = {250.0, 260.0};
  const double far_reach = own_field(far, params).reach_m({0.0, 1.0});
  EXPECT_NEAR(far_reach, params.radius_m + params.ahead_s * 5.0, 1e-9);
  EXPECT_GT(own_field(near, params).reach_m({0.0, 1.0}), far_reach);
  // An intruder just outside own base field ahead is inside it near the waypoint.
  const std::vector<Track> ahead{{{250.0, 250.0 + far_reach + 5.0}, {5.0, 0.0}}};
  far.intruders = ahead;
  near.intruders = ahead;
  EXPECT_EQ(force_field_repulsion(far, params), Vec2{});
  EXPECT_GT(norm(force_field_repulsion(near, params)), 0.0);
}

TEST(ForceFieldPlanner, HeadOnOnTheLineTurnsRight) {
  const std::vector<Track> head_on{{{250.0, 300.0}, {0.0, -5.0}}};
  ForceFieldPlanner planner{ForceFieldParams{}};
  const PolicyRequest r = north_bound({250.0, 250.0}, head_on);
  const PolicyResult out = planner.command(r);
  ASSERT_EQ(out.command.kind, VelocityCommand::Kind::kHeading);
  EXPECT_EQ(out.work, 1u);  // one force term per intruder
  const std::vector<Vec2> path =
      command_path(out.command, r.own, r.spec.speed_mps, r.step_s, r.goal_m);
  ASSERT_EQ(path.size(), 3u);
  EXPECT_EQ(path.back(), r.goal_m);
  EXPECT_GT(path[0].x, 250.0);  // east of north: to the right
  const double turn = wrap_pi(heading_of(path[0] - r.own.position) - r.own.heading_rad);
  EXPECT_LE(turn, r.spec.max_turn_rate_rad_s * r.step_s + 1e-9);
}

TEST(ForceFieldParams, OutOfRangeValuesAreRejected) {
  const auto& t = ForceFieldParams::table();
  ForceFieldParams p;
  EXPECT_THROW(t.set(p, "force-field.radius_m", "0"), InputError);
  EXPECT_THROW(t.set(p, "force-field.ahead_s", "-1"), InputError);
  EXPECT_THROW(t.set(p, "force-field.gain", "inf"), InputError);
  EXPECT_THROW(t.set(p, "force-field.goal_growth", "-0.1"), InputError);
  EXPECT_THROW(t.set(p, "force-field.growth_range_m", "0"), InputError);
  EXPECT_THROW(t.set(p, "force-field.size", "1"), InputError);
  t.set(p, "force-field.goal_growth", "0");
  EXPECT_EQ(p.goal_growth, 0.0);
  for (const ParamInfo& info : t.describe(ForceFieldParams{})) {
    EXPECT_EQ(info.name.rfind("force-field.", 0), 0u) << info.name;
    EXPECT_FALSE(info.doc.empty()) << info.name;
  }
  ForceFieldParams bad;
  bad.radius_m = 0.0;
  EXPECT_THROW(ForceFieldPlanner{bad}, InputError);
  EXPECT_NO_THROW(ForceFieldPlanner{ForceFieldParams{}});
}

}  // namespace
}  // namespace uavca
