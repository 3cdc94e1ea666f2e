// The decide phase alone, with a driver that records what it is told and planners that record
// what they are asked: the hold, the re-plan cadence, a refused pilot, shared intent and its
// refresh within a step, worked out by hand from thesis 3.3 and SPEC 3.
#include "sim/avoidance_controller.hpp"

#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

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
  bool apply(const Pilot& p, PlanResult& r, double elapsed_ms) override {
    EXPECT_GE(elapsed_ms, 0.0);
    EXPECT_EQ(r.status, PlanStatus::kPlanned);
    ++plans_applied[p.track];
    return true;
  }
  std::map<std::size_t, int> claims_made, cruised, plans_applied;
  std::map<std::size_t, bool> refuse;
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

struct Fixture {
  explicit Fixture(bool reads_paths, double replan_period_s = 1.0)
      : controller([&] {
          ControllerSettings s;
          s.detect.replan_period_s = replan_period_s;
          return s;
        }()) {
    for (int i = 0; i < 3; ++i) planners.push_back(std::make_unique<RecordingPlanner>(reads_paths));
    states.resize(3);
  }
  void step(double now_s, const AirPicture& picture) {
    std::vector<Pilot> pilots;
    for (std::size_t t = 0; t < 3; ++t) {
      pilots.push_back({t,
                        planners[t].get(),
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
  std::vector<std::unique_ptr<RecordingPlanner>> planners;
  std::vector<AvoidanceState> states;
  RecordingDriver driver;
};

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
