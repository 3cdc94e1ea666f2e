// The `cooperative` planner on its own: it keeps the claim that stands while that claim is clear
// of every other (kKeepPlan, no search), plans around a claimed path keeping separation_m from
// it at every moment (the claim, not the intruder's current velocity, is what counts), treats a
// non-cooperative intruder, or one that shares no path, by its constant-velocity prediction, and
// rejects bad parameters.
#include "planners/cooperative/cooperative_planner.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <limits>
#include <vector>

#include "core/angle.hpp"
#include "core/error.hpp"
#include "support/thesis_field.hpp"

namespace uavca {
namespace {

using testing_support::kThesisField;
constexpr double kSpeed_mps = 5.0;

// A straight claim from `from` along `velocity`, sampled every second for `seconds`, as the
// simulator makes one (sim/simulator.cpp claimed_path).
Intent straight_claim(Vec2 from, Vec2 velocity, int seconds = 40) {
  Intent i;
  i.speed_mps = norm(velocity);
  for (int k = 0; k <= seconds; ++k) i.path_m.push_back(from + velocity * double(k));
  return i;
}

struct World {
  std::vector<Track> intruders;
  std::vector<Intent> intents;
  Intent own_intent;
  PlanRequest request;
};

// The UAV at (100, 250) flying east to (400, 250), its own claim the straight line.
World east_bound() {
  World w;
  w.request.field = &kThesisField;
  w.request.own = {{100.0, 250.0}, deg_to_rad(90.0)};
  w.request.own_velocity_mps = {kSpeed_mps, 0.0};
  w.request.goal_m = {400.0, 250.0};
  w.own_intent = straight_claim({100.0, 250.0}, {kSpeed_mps, 0.0});
  return w;
}

PlanRequest& wire(World& w) {
  w.request.intruders = w.intruders;
  w.request.intruder_intents = w.intents;
  w.request.own_intent = w.own_intent;
  return w.request;
}

// Least distance of the plan, flown from the UAV's position through its points at its speed,
// from `other(t)` over [0, until_s].
template <class Other>
double least_distance(const PlanRequest& r, const PlanResult& plan, double until_s, Other other) {
  std::vector<Vec2> points{r.own.position};
  points.insert(points.end(), plan.path_m.begin(), plan.path_m.end());
  double least = std::numeric_limits<double>::infinity();
  double t = 0.0;
  for (std::size_t i = 1; i < points.size() && t < until_s; ++i) {
    const double leg_s = distance(points[i - 1], points[i]) / r.spec.speed_mps;
    for (double s = 0.0; s < leg_s && t + s <= until_s; s += 0.01) {
      const Vec2 own = points[i - 1] + (points[i] - points[i - 1]) * (s / leg_s);
      least = std::min(least, distance(own, other(t + s)));
    }
    t += leg_s;
  }
  return least;
}

// Flown along the lattice poses' chords the clock runs a little ahead of the arcs'.
constexpr double kChordTolerance_m = 0.5;

TEST(CooperativePlanner, ReadsClaimedPaths) {
  CooperativePlanner planner{CooperativeParams{}};
  EXPECT_TRUE(planner.reads_claimed_paths());
}

TEST(CooperativePlanner, KeepsItsClaimWhenClear) {
  World w = east_bound();
  // Heading north well clear of the line, and claiming to go on north.
  w.intruders = {{{250.0, 300.0}, {0.0, kSpeed_mps}}};
  w.intents = {straight_claim({250.0, 300.0}, {0.0, kSpeed_mps})};
  CooperativePlanner planner{CooperativeParams{}};
  const PlanResult r = planner.plan(wire(w));
  EXPECT_EQ(r.status, PlanStatus::kKeepPlan);
  EXPECT_TRUE(r.path_m.empty());
  EXPECT_EQ(r.nodes_expanded, 0u);
}

TEST(CooperativePlanner, PlansWithoutAClaimOfItsOwn) {
  World w = east_bound();
  w.own_intent = {};
  CooperativePlanner planner{CooperativeParams{}};
  const PlanResult r = planner.plan(wire(w));
  EXPECT_EQ(r.status, PlanStatus::kPlanned);
  ASSERT_FALSE(r.path_m.empty());
  EXPECT_EQ(r.path_m.back(), w.request.goal_m);
}

TEST(CooperativePlanner, PlansAroundAClaimedPath) {
  const CooperativeParams params;
  int planned = 0;
  double least = std::numeric_limits<double>::infinity();
  for (const double meet_x : {175.0, 200.0, 250.0}) {  // met 15, 20 and 30 s ahead
    for (const double angle_deg : {0.0, 45.0, 135.0, 180.0, 225.0, 270.0, 315.0}) {
      World w = east_bound();
      // A claim through (meet_x, 250) at the moment the UAV is there. Its track says it stands
      // still: only the claim tells where it goes.
      const double t_meet = (meet_x - 100.0) / kSpeed_mps;
      const Vec2 v = heading_unit(deg_to_rad(angle_deg)) * kSpeed_mps;
      const Vec2 from = Vec2{meet_x, 250.0} - v * t_meet;
      w.intruders = {{from, {0.0, 0.0}}};
      w.intents = {straight_claim(from, v, 60)};
      CooperativePlanner planner{params};
      const PlanRequest& r = wire(w);
      const PlanResult p = planner.plan(r);
      ASSERT_NE(p.status, PlanStatus::kKeepPlan) << "its own claim meets the other";
      if (p.status != PlanStatus::kPlanned) continue;
      ++planned;
      const Intent& claim = w.intents[0];
      const double d =
          least_distance(r, p, params.horizon_s, [&](double t) { return claim.position_at(t); });
      EXPECT_GE(d, params.separation_m - kChordTolerance_m) << meet_x << " " << angle_deg;
      least = std::min(least, d);
    }
  }
  EXPECT_GE(planned, 18);
  std::printf("[ cooperative ] %d of 21 claims planned around, least distance to a claim %.3f m\n",
              planned, least);
}

TEST(CooperativePlanner, ClaimTrumpsTheTrack) {
  // An intruder heading straight for the UAV's line, but claiming to turn away north first:
  // the claim is what it will fly, so the UAV's own claim stands.
  World w = east_bound();
  const Vec2 from{250.0, 200.0};
  w.intruders = {{from, {0.0, kSpeed_mps}}};  // due to cross the line at t = 10 s, as UAV nears
  Intent away;
  away.speed_mps = kSpeed_mps;
  for (int k = 0; k <= 40; ++k) away.path_m.push_back(from + Vec2{-kSpeed_mps * k, 0.0});
  w.intents = {away};
  CooperativePlanner planner{CooperativeParams{}};
  EXPECT_EQ(planner.plan(wire(w)).status, PlanStatus::kKeepPlan);
}

class Uncooperative : public testing::TestWithParam<bool> {};

// The same intruder, non-cooperative (param true) or sharing no path (false): it is predicted at
// constant velocity with the non-cooperative disc, whatever it claims.
TEST_P(Uncooperative, PredictedAtConstantVelocity) {
  const bool marked_noncooperative = GetParam();
  const CooperativeParams params;
  int planned = 0;
  for (const double angle_deg : {0.0, 45.0, 180.0, 225.0, 270.0, 315.0}) {
    World w = east_bound();
    const double t_meet = 20.0;
    const Vec2 v = heading_unit(deg_to_rad(angle_deg)) * kSpeed_mps;
    const Vec2 from = Vec2{200.0, 250.0} - v * t_meet;
    w.intruders = {{from, v}};
    Intent i;
    if (marked_noncooperative) {
      i.is_cooperative = false;
      // Even a path left in a non-cooperative intent is not believed.
      i.path_m = {from, from + Vec2{0.0, -200.0}};
      i.speed_mps = kSpeed_mps;
    }
    w.intents = {i};
    CooperativePlanner planner{params};
    const PlanRequest& r = wire(w);
    const PlanResult p = planner.plan(r);
    EXPECT_NE(p.status, PlanStatus::kKeepPlan) << angle_deg;
    if (p.status != PlanStatus::kPlanned) continue;
    ++planned;
    const Track k = w.intruders[0];
    const double d = least_distance(r, p, params.horizon_s,
                                    [&](double t) { return k.position_m + k.velocity_mps * t; });
    EXPECT_GE(d, params.noncooperative_separation_m - kChordTolerance_m) << angle_deg;
  }
  EXPECT_GE(planned, 5);
}

INSTANTIATE_TEST_SUITE_P(Both, Uncooperative, testing::Values(true, false),
                         [](const testing::TestParamInfo<bool>& info) {
                           return info.param ? "noncooperative" : "no_path_shared";
                         });

TEST(CooperativePlanner, NoIntentsAtAllMeansPredictions) {
  // As in unit tests of other planners: no intents, every intruder predicted.
  World w = east_bound();
  w.intruders = {{{300.0, 250.0}, {-kSpeed_mps, 0.0}}};
  CooperativePlanner planner{CooperativeParams{}};
  PlanRequest& r = wire(w);
  r.intruder_intents = {};
  const PlanResult p = planner.plan(r);
  ASSERT_EQ(p.status, PlanStatus::kPlanned);
  const Track k = w.intruders[0];
  EXPECT_GE(least_distance(r, p, 35.0, [&](double t) { return k.position_m + k.velocity_mps * t; }),
            CooperativeParams{}.noncooperative_separation_m - kChordTolerance_m);
}

TEST(CooperativePlanner, Deterministic) {
  World w = east_bound();
  w.intruders = {{{250.0, 100.0}, {0.0, kSpeed_mps}}, {{350.0, 250.0}, {-kSpeed_mps, 0.0}}};
  w.intents = {straight_claim({250.0, 100.0}, {0.0, kSpeed_mps}), Intent{false, {}, 0.0}};
  CooperativePlanner a{CooperativeParams{}};
  CooperativePlanner b{CooperativeParams{}};
  const PlanResult first = a.plan(wire(w));
  const PlanResult again = a.plan(wire(w));
  const PlanResult other = b.plan(wire(w));
  EXPECT_EQ(first.status, PlanStatus::kPlanned);
  EXPECT_EQ(first.path_m, again.path_m);
  EXPECT_EQ(first.path_m, other.path_m);
}

TEST(CooperativePlanner, RejectsBadParameters) {
  CooperativeParams p;
  p.separation_m = 0.0;
  EXPECT_THROW(CooperativePlanner{p}, InputError);
  p = {};
  p.noncooperative_separation_m = -1.0;
  EXPECT_THROW(CooperativePlanner{p}, InputError);
  p = {};
  p.node_limit = 0;
  EXPECT_THROW(CooperativePlanner{p}, InputError);
  EXPECT_NO_THROW(CooperativePlanner{CooperativeParams{}});
}

}  // namespace
}  // namespace uavca
