// The `pca` planner: the own's share (half against a cooperative intruder, all of it against a
// non-cooperative one), several conflicts summed, the flyable projection (constant speed, one
// step's turn at most, over fixed seeds), the return to the route once no conflict is left
// (only as far as keeps the separation), its work (closest approaches computed), and its
// parameters' ranges. The heading it commands is checked as the guidance flies it.
#include "planners/pca/pca_planner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "core/angle.hpp"
#include "core/error.hpp"
#include "core/rng.hpp"
#include "planners/pca/flyable_command.hpp"
#include "planners/pca/miss_vector_resolution.hpp"
#include "sim/guidance.hpp"

namespace uavca {
namespace {

constexpr double kEast = 0.5 * kPi;

PolicyRequest east_bound(const std::vector<Track>& intruders, Vec2 goal = {450.0, 250.0}) {
  PolicyRequest r;
  r.own = {{250.0, 250.0}, kEast};
  r.own_velocity_mps = {5.0, 0.0};
  r.goal_m = goal;
  r.intruders = intruders;
  return r;
}

// The path the guidance flies for the command.
std::vector<Vec2> flown(const PolicyResult& out, const PolicyRequest& r) {
  return command_path(out.command, r.own, r.spec.speed_mps, r.step_s, r.goal_m);
}

// The signed turn from the UAV's heading to the flown path's first leg.
double planned_turn(const PolicyRequest& r, const PolicyResult& out) {
  return wrap_pi(heading_of(flown(out, r).front() - r.own.position) - r.own.heading_rad);
}

Intent cooperative_intent() { return Intent{}; }
Intent non_cooperative_intent() {
  Intent i;
  i.is_cooperative = false;
  return i;
}

TEST(PcaShare, HalfForACooperativeIntruderAllForANonCooperativeOne) {
  // Head-on, 10 m either side of the line, meeting in 7 s.
  const std::vector<Track> two{{{320.0, 260.0}, {-5.0, 0.0}}, {{320.0, 240.0}, {-5.0, 0.0}}};
  PolicyRequest r = east_bound(two);
  const PcaParams params;
  // No intents shared (unit tests, or a simulator that shares none): all cooperative.
  EXPECT_EQ(own_share(r, 0, params), params.cooperative_share);
  EXPECT_EQ(own_share(r, 1, params), params.cooperative_share);
  const std::vector<Intent> intents{cooperative_intent(), non_cooperative_intent()};
  r.intruder_intents = intents;
  EXPECT_EQ(own_share(r, 0, params), params.cooperative_share);
  EXPECT_EQ(own_share(r, 1, params), 1.0);

  // Against one non-cooperative intruder the own flies twice the cooperative change.
  const std::vector<Track> one{two[0]};
  PolicyRequest coop = east_bound(one);
  const std::vector<Intent> coop_intent{cooperative_intent()};
  coop.intruder_intents = coop_intent;
  PolicyRequest rogue = east_bound(one);
  const std::vector<Intent> rogue_intent{non_cooperative_intent()};
  rogue.intruder_intents = rogue_intent;
  const Vec2 half = combined_resolution(coop, params).change_mps;
  const Vec2 full = combined_resolution(rogue, params).change_mps;
  EXPECT_GT(norm(half), 0.0);
  EXPECT_NEAR(full.x, 2.0 * half.x, 1e-12);
  EXPECT_NEAR(full.y, 2.0 * half.y, 1e-12);
  // ... which alone makes the pair miss by the separation.
  const Track resolved{r.own.position, r.own_velocity_mps + full};
  EXPECT_NEAR(closest_approach(resolved, one[0]).miss_distance_m, params.separation_m, 1e-6);
}

TEST(PcaShare, ANonCooperativeIntruderIsResolvedTwiceAsEarly) {
  // Head-on, 5 m off the line, meeting in 12 s: beyond the 8 s lookahead, within 16 s.
  const std::vector<Track> one{{{370.0, 255.0}, {-5.0, 0.0}}};
  const PcaParams params;
  PolicyRequest coop = east_bound(one);
  EXPECT_EQ(combined_resolution(coop, params).conflicts, 0u);
  PolicyRequest rogue = east_bound(one);
  const std::vector<Intent> rogue_intent{non_cooperative_intent()};
  rogue.intruder_intents = rogue_intent;
  EXPECT_EQ(combined_resolution(rogue, params).conflicts, 1u);
  EXPECT_DOUBLE_EQ(params.criteria(1.0).lookahead_s, 2.0 * params.lookahead_s);
  EXPECT_DOUBLE_EQ(params.criteria(params.cooperative_share).lookahead_s, params.lookahead_s);
}

TEST(PcaCombination, ConflictsAreSummedAndTheOthersIgnored) {
  const std::vector<Track> intruders{
      {{320.0, 260.0}, {-5.0, 0.0}},  // head-on, 10 m north of the line: conflict
      {{280.0, 220.0}, {0.0, 5.0}},   // crossing from the south, meeting in 6 s: conflict
      {{150.0, 250.0}, {-5.0, 0.0}},  // behind, diverging: none
      {{450.0, 400.0}, {-5.0, 0.0}},  // head-on 150 m north: none
  };
  const PolicyRequest r = east_bound(intruders);
  const PcaParams params;
  const PcaResolution sum = combined_resolution(r, params);
  EXPECT_EQ(sum.conflicts, 2u);
  Vec2 expected;
  const Track own{r.own.position, r.own_velocity_mps};
  for (const Track& t : intruders) {
    expected += resolve_miss(own, t, params.criteria(params.cooperative_share),
                             params.cooperative_share, 2.0 * r.spec.speed_mps)
                    .change_mps;
  }
  EXPECT_NEAR(sum.change_mps.x, expected.x, 1e-12);
  EXPECT_NEAR(sum.change_mps.y, expected.y, 1e-12);
  EXPECT_LT(sum.change_mps.y, 0.0);  // both push south
}

TEST(PcaCombination, TwoConflictsOnOneSideAreBothResolvedBySummingAlone) {
  // Two head-on intruders north of the line, meeting in 7 and 8 s: their changes add.
  const std::vector<Track> intruders{{{320.0, 252.0}, {-5.0, 0.0}}, {{330.0, 262.0}, {-5.0, 0.0}}};
  PolicyRequest r = east_bound(intruders);
  const std::vector<Intent> rogues{non_cooperative_intent(), non_cooperative_intent()};
  r.intruder_intents = rogues;
  const PcaParams params;
  const PcaResolution sum = combined_resolution(r, params);
  ASSERT_EQ(sum.conflicts, 2u);
  const Track resolved{r.own.position, r.own_velocity_mps + sum.change_mps};
  for (const Track& t : intruders) {
    EXPECT_GE(closest_approach(resolved, t).miss_distance_m, params.separation_m - 1e-9);
  }
}

TEST(PcaPlanner, HeadOnOnTheLineTurnsRightAsFarAsItCan) {
  const std::vector<Track> head_on{{{320.0, 250.0}, {-5.0, 0.0}}};
  PcaPlanner planner{PcaParams{}};
  const PolicyRequest r = east_bound(head_on);
  const PolicyResult out = planner.command(r);
  ASSERT_EQ(out.command.kind, VelocityCommand::Kind::kHeading);
  EXPECT_EQ(out.command.hold_s, 3.0 * r.step_s);
  const std::vector<Vec2> path = flown(out, r);
  ASSERT_EQ(path.size(), 4u);
  EXPECT_EQ(path.back(), r.goal_m);
  const double turn = planned_turn(r, out);
  EXPECT_GT(turn, 0.0);  // clockwise: to the right, south of east
  EXPECT_LE(turn, r.spec.max_turn_rate_rad_s * r.step_s + 1e-9);
  EXPECT_EQ(out.work, 1u);
}

TEST(PcaPlanner, TheRoundAboutOfARingAllTurnRight) {
  // Seven intruders of a ring of eight, 40 m out, all meeting at its centre 8 s from now; the
  // own is the one in the west. All miss vectors are zero: every side is the rules of the air's.
  const Vec2 centre{250.0, 250.0};
  std::vector<Track> ring;
  for (int k = 1; k < 8; ++k) {
    const double angle = kPi + k * kPi / 4.0;  // anticlockwise from east
    const Vec2 out{std::cos(angle), std::sin(angle)};
    ring.push_back({centre + out * 40.0, out * -5.0});
  }
  PolicyRequest r = east_bound(ring);
  r.own.position = centre - Vec2{40.0, 0.0};
  PcaPlanner planner{PcaParams{}};
  const PolicyResult out = planner.command(r);
  EXPECT_GT(planned_turn(r, out), 0.0);
}

// Over fixed seeds of random encounters: the plan is flown at the UAV's speed and turns no more
// than the UAV can in one step, and it always ends at the goal.
TEST(PcaPlanner, PlansAreFlyableOverSeeds) {
  PcaPlanner planner{PcaParams{}};
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    Rng rng(seed);
    std::vector<Track> intruders;
    const int n = 1 + int(rng.uniform(0.0, 12.0));
    for (int i = 0; i < n; ++i) {
      const Vec2 p{rng.uniform(80.0, 420.0), rng.uniform(80.0, 420.0)};
      intruders.push_back({p, heading_unit(rng.uniform(0.0, 2.0 * kPi)) * 5.0});
    }
    PolicyRequest r = east_bound(intruders, {rng.uniform(0.0, 500.0), rng.uniform(0.0, 500.0)});
    r.own.heading_rad = rng.uniform(0.0, 2.0 * kPi);
    r.own_velocity_mps = heading_unit(r.own.heading_rad) * r.spec.speed_mps;
    const PolicyResult out = planner.command(r);
    ASSERT_EQ(out.command.kind, VelocityCommand::Kind::kHeading) << "seed " << seed;
    const std::vector<Vec2> path = flown(out, r);
    ASSERT_EQ(path.size(), 4u);
    EXPECT_EQ(path.back(), r.goal_m);
    EXPECT_NEAR(distance(path[0], r.own.position), r.spec.speed_mps * r.step_s, 1e-9)
        << "seed " << seed;
    EXPECT_LE(std::abs(planned_turn(r, out)), r.spec.max_turn_rate_rad_s * r.step_s + 1e-9)
        << "seed " << seed;
    // The first three points lie on one heading.
    const double h0 = heading_of(path[0] - r.own.position);
    EXPECT_NEAR(wrap_pi(heading_of(path[2] - path[1]) - h0), 0.0, 1e-9);
  }
}

TEST(PcaFlyable, TurnIsBoundedAndStraightBackIsTurnedIntoOnTheRight) {
  const double max_turn = deg_to_rad(22.0);
  EXPECT_NEAR(flyable_turn(kEast, {1.0, -0.1}, max_turn), std::atan(0.1), 1e-12);
  EXPECT_NEAR(flyable_turn(kEast, {0.0, -1.0}, max_turn), max_turn, 1e-12);   // right: south
  EXPECT_NEAR(flyable_turn(kEast, {0.0, 1.0}, max_turn), -max_turn, 1e-12);   // left: north
  EXPECT_NEAR(flyable_turn(kEast, {-1.0, 0.01}, max_turn), max_turn, 1e-12);  // back: right
  EXPECT_EQ(flyable_turn(kEast, {}, max_turn), 0.0);  // no command: hold the heading
}

TEST(PcaReturn, WithNoConflictItFliesBackTowardTheGoal) {
  PcaPlanner planner{PcaParams{}};
  // No intruder, goal ahead: straight on.
  const PolicyRequest ahead = east_bound({});
  const std::vector<Vec2> path = flown(planner.command(ahead), ahead);
  EXPECT_NEAR(path[0].x, 255.0, 1e-9);
  EXPECT_NEAR(path[0].y, 250.0, 1e-9);
  // Goal to the north (after an avoidance took the UAV east): a full step's turn left.
  const PolicyRequest north = east_bound({}, {250.0, 450.0});
  EXPECT_NEAR(planned_turn(north, planner.command(north)), -north.spec.max_turn_rate_rad_s, 1e-9);
  // An intruder missed by more than the separation does not hold the UAV back.
  const std::vector<Track> passing{{{450.0, 350.0}, {-5.0, 0.0}}};
  const PolicyRequest clear = east_bound(passing, {250.0, 100.0});
  EXPECT_NEAR(planned_turn(clear, planner.command(clear)), clear.spec.max_turn_rate_rad_s, 1e-9);
}

TEST(PcaReturn, OnlyAsFarAsKeepsTheSeparation) {
  // Heading east the intruder, flying south, is missed by 49.5 m in 7 s; turning a full step toward
  // the goal in the north would bring the miss to 39 m, inside the separation.
  const std::vector<Track> south_bound{{{250.0, 320.0}, {0.0, -5.0}}};
  const PolicyRequest r = east_bound(south_bound, {250.0, 450.0});
  const PcaParams params;
  const double max_turn = r.spec.max_turn_rate_rad_s * r.step_s;
  ASSERT_TRUE(keeps_separation(r, params, kEast));
  ASSERT_FALSE(keeps_separation(r, params, kEast - max_turn));
  PcaPlanner planner{params};
  const PolicyResult out = planner.command(r);
  const double turn = planned_turn(r, out);
  EXPECT_LT(turn, 0.0);  // some of the way back
  EXPECT_GT(turn, -max_turn);
  EXPECT_TRUE(keeps_separation(r, params, r.own.heading_rad + turn));
  EXPECT_EQ(out.work, 7u);  // one resolution, the full turn and five halvings
}

TEST(PcaParams, OutOfRangeValuesAreRejected) {
  const auto& t = PcaParams::table();
  PcaParams p;
  EXPECT_THROW(t.set(p, "pca.separation_m", "0"), InputError);
  EXPECT_THROW(t.set(p, "pca.lookahead_s", "-1"), InputError);
  EXPECT_THROW(t.set(p, "pca.near_range_m", "-1"), InputError);
  EXPECT_THROW(t.set(p, "pca.cooperative_share", "0"), InputError);
  EXPECT_THROW(t.set(p, "pca.cooperative_share", "1.5"), InputError);
  EXPECT_THROW(t.set(p, "pca.separation_m", "nan"), InputError);
  EXPECT_THROW(t.set(p, "separation_m", "50"), InputError);  // the prefix is part of the name
  t.set(p, "pca.cooperative_share", "1");
  EXPECT_EQ(p.cooperative_share, 1.0);
  for (const ParamInfo& info : t.describe(PcaParams{})) {
    EXPECT_EQ(info.name.rfind("pca.", 0), 0u) << info.name;
    EXPECT_FALSE(info.doc.empty()) << info.name;
  }
  // The default separation is above the detector's conflict distance.
  EXPECT_GT(PcaParams{}.separation_m, 30.0);

  PcaParams bad;
  bad.separation_m = -5.0;
  EXPECT_THROW(PcaPlanner{bad}, InputError);
  PcaParams bad_share;
  bad_share.cooperative_share = 0.0;
  EXPECT_THROW(PcaPlanner{bad_share}, InputError);
  EXPECT_NO_THROW(PcaPlanner{PcaParams{}});
}

}  // namespace
}  // namespace uavca
