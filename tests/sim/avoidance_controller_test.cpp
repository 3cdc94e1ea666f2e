// The decide phase alone, with a driver that records what it is told and planners that record
// what they are asked: the hold, the re-plan cadence, a refused pilot, shared intent and its
// refresh within a step, worked out by hand from thesis 3.3 and SPEC 3; and a velocity policy,
// asked at every decision step while the hold is on and never otherwise, its command handed to
// the driver as the path that flies it, with its work.
#include "sim/avoidance_controller.hpp"

#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/angle.hpp"
#include "sim/guidance.hpp"

namespace uavca {
namespace {

// Records every request; answers with a one-point path (or keeps the route).
class RecordingPlanner : public PathPlanner {
 public:
  explicit RecordingPlanner(bool reads_paths, bool independent = false)
      : reads_paths_(reads_paths), independent_(independent) {}
  PlanResult plan(const PlanRequest& r) override {
    Asked a;
    a.now_s = r.now_s;
    a.intruder_ids.assign(r.intruder_ids.begin(), r.intruder_ids.end());
    for (const Intent& i : r.intruder_intents) {
      a.intruder_cooperative.push_back(i.cooperative());
      a.intruder_path_points.push_back(i.path_m.size());
    }
    a.own_intent_points = r.own_intent.path_m.size();
    a.goal_m = r.goal_m;
    a.density_per_km2 = r.traffic_density_per_km2;
    asked.push_back(a);
    PlanResult out;
    out.status = PlanStatus::kPlanned;
    out.path_m = {r.goal_m};
    return out;
  }
  bool reads_claimed_paths() const override { return reads_paths_; }
  bool plans_independently() const override { return independent_; }

  struct Asked {
    double now_s = 0.0;
    std::vector<std::uint64_t> intruder_ids;
    std::vector<bool> intruder_cooperative;
    std::vector<std::size_t> intruder_path_points;
    std::size_t own_intent_points = 0;
    Vec2 goal_m;
    double density_per_km2 = 0.0;
  };
  std::vector<Asked> asked;

 private:
  bool reads_paths_;
  bool independent_;
};

class RecordingDriver : public PilotDriver {
 public:
  Intent claimed_path(std::size_t track) override {
    ++claims_made[track];
    // A claim of (1 + times this UAV re-planned) points: a fresh claim is told apart.
    return {true, std::vector<Vec2>(1 + plans_applied[track], Vec2{}), 5.0};
  }
  void cruise(const Pilot& p) override { ++cruised[p.track]; }
  bool may_plan(const Pilot& p) override { return !refuse.contains(p.track); }
  bool apply(const Pilot& p, Decision& d, double elapsed_ms) override {
    EXPECT_GE(elapsed_ms, 0.0);
    EXPECT_EQ(d.plan.status, PlanStatus::kPlanned);
    ++plans_applied[p.track];
    last[p.track] = d;
    return true;
  }
  std::map<std::size_t, int> claims_made, cruised, plans_applied;
  std::map<std::size_t, bool> refuse;
  std::map<std::size_t, Decision> last;  // the last decision applied, by track
};

// Two UAVs head on 200 m apart, closing at 10 m/s: a conflict 20 s ahead, inside the 175 m
// alert range once they are closer; a third far away, not in anyone's alert range.
AirPicture head_on_picture(double gap_m, bool third_cooperative = true) {
  AirPicture p;
  p.add({{250 - gap_m / 2, 250}, {5, 0}}, 11, true);
  p.add({{250 + gap_m / 2, 250}, {-5, 0}}, 22, true);
  p.add({{1900, 1900}, {0, 5}}, 33, third_cooperative);
  p.see(DetectParams{});
  return p;
}

// Counts its calls; commands a heading 10 degrees right of north for two steps, counting 7.
class CountingPolicy : public VelocityPolicy {
 public:
  PolicyResult command(const PolicyRequest& r) override {
    ++calls;
    intruders.push_back(r.intruders.size());
    return {VelocityCommand::heading(deg_to_rad(10.0), 2.0 * r.step_s), 7};
  }
  std::string_view work_unit() const override { return "things"; }
  int calls = 0;
  std::vector<std::size_t> intruders;  // how many it saw, call by call
};

// Three pilots, with recording path planners or counting velocity policies.
template <class P>
struct BasicFixture {
  template <class... Args>
  explicit BasicFixture(double replan_period_s, Args... args)
      : controller([&] {
          ControllerSettings s;
          s.detect.replan_period_s = replan_period_s;
          return s;
        }()) {
    for (int i = 0; i < 3; ++i) {
      auto p = std::make_unique<P>(args...);
      planners.push_back(p.get());
      held.emplace_back(std::move(p));
    }
    states.resize(3);
  }
  void step(double now_s, const AirPicture& picture) {
    std::vector<Pilot> pilots;
    for (std::size_t t = 0; t < 3; ++t) {
      pilots.push_back({t,
                        &held[t],
                        &states[t],
                        {picture.tracks[t].position_m, 0.0},
                        UavSpec{},
                        {t * 100.0, 0.0},
                        {}});
    }
    controller.decide(now_s, picture, pilots, field, driver);
  }
  AvoidanceController controller;
  Field field{2000.0, 5.0};
  std::vector<P*> planners;
  std::vector<Planner> held;
  std::vector<AvoidanceState> states;
  RecordingDriver driver;
};

struct Fixture : BasicFixture<RecordingPlanner> {
  explicit Fixture(bool reads_paths, double replan_period_s = 1.0)
      : BasicFixture(replan_period_s, reads_paths) {}
};
using PolicyFixture = BasicFixture<CountingPolicy>;

TEST(AvoidanceController, OnlyThoseInConflictAvoidAndEachIsAskedAtOnce) {
  Fixture f(false);
  f.step(0.0, head_on_picture(100));
  ASSERT_EQ(f.planners[0]->asked.size(), 1u);
  ASSERT_EQ(f.planners[1]->asked.size(), 1u);
  EXPECT_TRUE(f.planners[2]->asked.empty());
  EXPECT_EQ(f.driver.cruised[2], 1);
  EXPECT_EQ(f.driver.cruised.count(0), 0u);
  // Each sees the other, by the picture's identity, as a cooperative UAV with no path (its
  // planner reads none), and the field's traffic: 3 UAVs in 4 km^2.
  EXPECT_EQ(f.planners[0]->asked[0].intruder_ids, std::vector<std::uint64_t>{22});
  EXPECT_EQ(f.planners[1]->asked[0].intruder_ids, std::vector<std::uint64_t>{11});
  EXPECT_EQ(f.planners[0]->asked[0].intruder_path_points, std::vector<std::size_t>{0});
  EXPECT_TRUE(f.driver.claims_made.empty());
  EXPECT_DOUBLE_EQ(f.planners[0]->asked[0].density_per_km2, 0.75);
  EXPECT_EQ(f.planners[1]->asked[0].goal_m, (Vec2{100, 0}));
}

TEST(AvoidanceController, AnAvoidingUavReplansAtItsCadence) {
  // A 3 s re-plan period on 1 s steps: asked at 0, 3, 6 while the conflict lasts.
  Fixture f(false, 3.0);
  for (int k = 0; k < 8; ++k) f.step(double(k), head_on_picture(100));
  std::vector<double> times;
  for (const auto& a : f.planners[0]->asked) times.push_back(a.now_s);
  EXPECT_EQ(times, (std::vector<double>{0.0, 3.0, 6.0}));
}

TEST(AvoidanceController, ARefusedPilotIsAskedAtTheNextStep) {
  Fixture f(false, 3.0);
  f.driver.refuse[0] = true;
  f.step(0.0, head_on_picture(100));
  f.step(1.0, head_on_picture(100));
  EXPECT_TRUE(f.planners[0]->asked.empty());
  f.driver.refuse.clear();
  f.step(2.0, head_on_picture(100));
  f.step(3.0, head_on_picture(100));
  // Asked at once when allowed, and its cadence counts from there (next at 5, not 3).
  ASSERT_EQ(f.planners[0]->asked.size(), 1u);
  EXPECT_EQ(f.planners[0]->asked[0].now_s, 2.0);
}

TEST(AvoidanceController, AClaimMadeEarlierInTheStepIsMadeAgainAfterItsUavReplans) {
  Fixture f(true);
  f.step(0.0, head_on_picture(100));
  // UAV 0 plans first and sees 1's claim before 1 has planned (1 point); 1 then sees 0's claim
  // made again after 0's plan (2 points), and its own claim as 0 saw it (made once).
  const auto& first = f.planners[0]->asked.at(0);
  const auto& second = f.planners[1]->asked.at(0);
  EXPECT_EQ(first.intruder_path_points, std::vector<std::size_t>{1});
  EXPECT_EQ(first.own_intent_points, 1u);
  EXPECT_EQ(second.intruder_path_points, std::vector<std::size_t>{2});
  EXPECT_EQ(second.own_intent_points, 1u);
  EXPECT_EQ(f.driver.claims_made[0], 2);
  EXPECT_EQ(f.driver.claims_made[1], 1);
}

TEST(AvoidanceController, ANonCooperativeIntruderSharesNoIntent) {
  Fixture f(true);
  AirPicture p;
  p.add({{200, 250}, {5, 0}}, 11, true);
  p.add({{300, 250}, {-5, 0}}, 22, false);
  p.add({{1900, 1900}, {0, 5}}, 33, true);
  p.see(DetectParams{});
  f.step(0.0, p);
  const auto& asked = f.planners[0]->asked.at(0);
  EXPECT_EQ(asked.intruder_cooperative, std::vector<bool>{false});
  EXPECT_EQ(asked.intruder_path_points, std::vector<std::size_t>{0});
  EXPECT_EQ(f.driver.claims_made.count(1), 0u);
}

TEST(AvoidanceController, TheHoldOutlastsTheConflict) {
  // Avoiding from the conflict at 0 s; the picture then clears (the two far apart), and the
  // 35 s hold keeps UAV 0 avoiding (re-planning every step) until it ends.
  Fixture f(false);
  f.step(0.0, head_on_picture(100));
  for (int k = 1; k <= 40; ++k) f.step(double(k), head_on_picture(1500));
  EXPECT_EQ(f.driver.cruised[0], 6) << "from 35 s on";
  EXPECT_FALSE(f.states[0].avoiding());
  EXPECT_EQ(f.planners[0]->asked.size(), 35u);
  EXPECT_EQ(f.planners[0]->asked.back().now_s, 34.0);
}

}  // namespace
}  // namespace uavca

namespace uavca {
namespace {

// UAVs 0 and 1 150 m apart and flying apart: each in the other's alert range, no conflict.
AirPicture diverging_picture() {
  AirPicture p;
  p.add({{175, 250}, {-5, 0}}, 11, true);
  p.add({{325, 250}, {5, 0}}, 22, true);
  p.add({{1900, 1900}, {0, 5}}, 33, true);
  p.see(DetectParams{});
  return p;
}

// By hand, from the hold's rules (thesis 3.3; AvoidanceHold): the conflict at 0 s starts UAV 0's
// 35 s hold, so it avoids at 0 to 34 s whatever it sees (35 calls); at 35 and 36 s the hold is
// over but UAV 1 is inside its alert range, so it goes on (2); at 37 to 39 s nobody is, so it
// cruises (0); the conflict at 40 s starts a new hold, so it avoids at 40 to 42 s (3): 40
// calls. UAV 2, never within 175 m of anyone, is never asked.
TEST(AvoidanceControllerPolicy, AskedEveryDecisionStepWhileTheHoldIsOnAndNeverOtherwise) {
  PolicyFixture f(1.0);
  std::vector<int> asked_at;  // the steps at which UAV 0's policy was asked
  const auto step = [&](int k, const AirPicture& p) {
    const int before = f.planners[0]->calls;
    f.step(double(k), p);
    if (f.planners[0]->calls > before) asked_at.push_back(k);
    EXPECT_LE(f.planners[0]->calls - before, 1) << "once a step at most, at " << k;
  };
  step(0, head_on_picture(100));
  for (int k = 1; k <= 34; ++k) step(k, head_on_picture(1500));
  for (int k = 35; k <= 36; ++k) step(k, diverging_picture());
  for (int k = 37; k <= 39; ++k) step(k, head_on_picture(1500));
  step(40, head_on_picture(100));
  for (int k = 41; k <= 42; ++k) step(k, head_on_picture(1500));

  std::vector<int> expected;
  for (int k = 0; k <= 36; ++k) expected.push_back(k);
  for (int k = 40; k <= 42; ++k) expected.push_back(k);
  EXPECT_EQ(asked_at, expected);
  EXPECT_EQ(f.planners[0]->calls, 40);
  EXPECT_EQ(f.planners[1]->calls, 40);
  EXPECT_EQ(f.planners[2]->calls, 0);
  EXPECT_EQ(f.driver.cruised[0], 3);
  EXPECT_EQ(f.driver.cruised[2], 43);
  EXPECT_EQ(f.driver.plans_applied[0], 40);
  // It sees its intruder only while one is inside its alert range: at 0, 35, 36 and 40 s.
  std::size_t saw = 0;
  for (const std::size_t n : f.planners[0]->intruders) saw += n;
  EXPECT_EQ(saw, 4u);
}

// Its command reaches the driver as the path that flies it, and its count as policy work, not
// as nodes expanded: a heading of 10 degrees for two 1 s steps at 5 m/s from (200, 250) is the
// points 5 and 10 m along it, then the goal.
TEST(AvoidanceControllerPolicy, TheDriverGetsTheCommandsPathAndItsWork) {
  PolicyFixture f(1.0);
  f.step(0.0, head_on_picture(100));
  ASSERT_EQ(f.driver.last.count(0), 1u);
  const Decision& d = f.driver.last.at(0);
  ASSERT_TRUE(d.policy_work.has_value());
  EXPECT_EQ(*d.policy_work, 7u);
  EXPECT_EQ(d.plan.nodes_expanded, 0u);
  const Vec2 along{std::sin(deg_to_rad(10.0)), std::cos(deg_to_rad(10.0))};
  ASSERT_EQ(d.plan.path_m.size(), 3u);
  EXPECT_NEAR(distance(d.plan.path_m[0], Vec2{200, 250} + along * 5.0), 0.0, 1e-12);
  EXPECT_NEAR(distance(d.plan.path_m[1], Vec2{200, 250} + along * 10.0), 0.0, 1e-12);
  EXPECT_EQ(d.plan.path_m[2], (Vec2{0, 0}));  // UAV 0's goal
  // A path planner's decision carries no policy work.
  Fixture g(false);
  g.step(0.0, head_on_picture(100));
  EXPECT_FALSE(g.driver.last.at(0).policy_work.has_value());
}

}  // namespace
}  // namespace uavca
