// The `apf` velocity policy: the force's direction, its range, the head-on tie-break, a flyable
// heading (flown as the guidance flies it, ending at the goal), its work (one force term per
// intruder), and its parameters' ranges.
#include "planners/apf/apf_planner.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "core/angle.hpp"
#include "core/error.hpp"
#include "sim/guidance.hpp"

namespace uavca {
namespace {

PolicyRequest east_bound(const std::vector<Track>& intruders) {
  PolicyRequest r;
  r.own = {{250.0, 250.0}, deg_to_rad(90.0)};
  r.own_velocity_mps = {5.0, 0.0};
  r.goal_m = {350.0, 250.0};
  r.intruders = intruders;
  return r;
}

// The path the guidance flies for the command.
std::vector<Vec2> flown(const PolicyResult& out, const PolicyRequest& r) {
  return command_path(out.command, r.own, r.spec.speed_mps, r.step_s, r.goal_m);
}

TEST(ApfForce, PointsAwayFromTheIntruderAndTowardTheGoal) {
  // An intruder 20 m south flying alongside: pushed north, pulled east.
  const std::vector<Track> alongside{{{250.0, 230.0}, {5.0, 0.0}}};
  const ApfParams params;
  const Vec2 rep = apf_repulsion(east_bound(alongside), params);
  EXPECT_NEAR(rep.x, 0.0, 1e-9);
  EXPECT_GT(rep.y, 0.0);
  const Vec2 f = apf_resultant(east_bound(alongside), params);
  EXPECT_GT(f.x, 0.0);
  EXPECT_GT(f.y, 0.0);
  // An intruder north-east, still, at present positions: pushed south and west.
  const std::vector<Track> north_east{{{270.0, 270.0}, {0.0, 0.0}}};
  ApfParams now = params;
  now.lead_s = 0.0;
  const Vec2 rep2 = apf_repulsion(east_bound(north_east), now);
  EXPECT_LT(rep2.y, 0.0);
  EXPECT_LT(rep2.x, 0.0);
}

TEST(ApfForce, VanishesBeyondTheInfluenceDistance) {
  ApfParams params;
  params.lead_s = 0.0;
  const std::vector<Track> far{{{250.0, 250.0 - params.influence_m - 1.0}, {5.0, 0.0}}};
  EXPECT_EQ(apf_repulsion(east_bound(far), params), Vec2{});
  EXPECT_EQ(apf_resultant(east_bound(far), params), (Vec2{1.0, 0.0}));
  const std::vector<Track> near{{{250.0, 250.0 - params.influence_m + 1.0}, {5.0, 0.0}}};
  EXPECT_GT(norm(apf_repulsion(east_bound(near), params)), 0.0);
}

TEST(ApfForce, LeadTimeReactsToWhereTheIntruderWillBe) {
  // Head-on, 140 m apart, 5 m off the line: present positions are beyond d0, the closest
  // approach within the lead is not.
  const std::vector<Track> head_on{{{390.0, 245.0}, {-5.0, 0.0}}};
  ApfParams now;
  now.lead_s = 0.0;
  EXPECT_EQ(apf_repulsion(east_bound(head_on), now), Vec2{});
  ApfParams ahead;
  ahead.lead_s = 10.0;
  // In 10 s the pair will be 40 m apart, the intruder ahead: pushed back (and, by the
  // tie-break, to the right).
  const Vec2 rep = apf_repulsion(east_bound(head_on), ahead);
  EXPECT_LT(rep.x, 0.0);
}

TEST(ApfPlanner, HeadOnOnTheLineTurnsRight) {
  // The classic symmetric case: repulsion straight back along the line to the goal.
  const std::vector<Track> head_on{{{300.0, 250.0}, {-5.0, 0.0}}};
  ApfPlanner planner{ApfParams{}};
  const PolicyRequest r = east_bound(head_on);
  const PolicyResult out = planner.command(r);
  ASSERT_EQ(out.command.kind, VelocityCommand::Kind::kHeading);
  EXPECT_EQ(out.command.hold_s, 2.0 * r.step_s);
  EXPECT_EQ(out.work, 1u);
  const std::vector<Vec2> path = flown(out, r);
  ASSERT_EQ(path.size(), 3u);
  EXPECT_EQ(path.back(), r.goal_m);
  const double turn = wrap_pi(heading_of(path[0] - r.own.position) - r.own.heading_rad);
  EXPECT_GT(turn, 0.0);  // clockwise: to the right, south of east
  EXPECT_LE(turn, r.spec.max_turn_rate_rad_s * r.step_s + 1e-9);
}

TEST(ApfPlanner, NoIntruderFliesToTheGoal) {
  ApfPlanner planner{ApfParams{}};
  const PolicyRequest r = east_bound({});
  const PolicyResult out = planner.command(r);
  const std::vector<Vec2> path = flown(out, r);
  EXPECT_NEAR(path[0].y, 250.0, 1e-9);
  EXPECT_NEAR(path[0].x, 255.0, 1e-9);
  EXPECT_EQ(path.back(), r.goal_m);
  EXPECT_EQ(out.work, 0u);
}

TEST(ApfPlanner, TurnsNoFasterThanTheUavCan) {
  // Goal straight behind, no intruder: one step's turn at most, on the right.
  PolicyRequest r = east_bound({});
  r.goal_m = {100.0, 250.0};
  ApfPlanner planner{ApfParams{}};
  const PolicyResult out = planner.command(r);
  const double turn = wrap_pi(heading_of(flown(out, r)[0] - r.own.position) - r.own.heading_rad);
  EXPECT_NEAR(turn, r.spec.max_turn_rate_rad_s * r.step_s, 1e-9);
}

TEST(ApfParams, OutOfRangeValuesAreRejected) {
  const auto& t = ApfParams::table();
  ApfParams p;
  EXPECT_THROW(t.set(p, "apf.influence_m", "0"), InputError);
  EXPECT_THROW(t.set(p, "apf.eta_m3", "-1"), InputError);
  EXPECT_THROW(t.set(p, "apf.lead_s", "100"), InputError);
  EXPECT_THROW(t.set(p, "apf.right_bias", "nan"), InputError);
  EXPECT_THROW(t.set(p, "apf.attraction", "quadratic"), InputError);
  EXPECT_THROW(t.set(p, "influence_m", "50"), InputError);  // the prefix is part of the name
  t.set(p, "apf.attraction", "linear");
  EXPECT_EQ(p.attraction, AttractionKind::kLinear);
  t.set(p, "apf.influence_m", "80");
  EXPECT_EQ(p.influence_m, 80.0);
  for (const ParamInfo& info : t.describe(ApfParams{})) {
    EXPECT_EQ(info.name.rfind("apf.", 0), 0u) << info.name;
    EXPECT_FALSE(info.doc.empty()) << info.name;
  }

  ApfParams bad;
  bad.influence_m = -5.0;
  EXPECT_THROW(ApfPlanner{bad}, InputError);
  ApfParams bad_choice;
  bad_choice.attraction = AttractionKind(7);  // no such enumerator
  EXPECT_THROW(ApfPlanner{bad_choice}, InputError);
  EXPECT_NO_THROW(ApfPlanner{ApfParams{}});
}

}  // namespace
}  // namespace uavca
