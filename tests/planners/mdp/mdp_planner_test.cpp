// The online decision: the route when no intruder is near, away from a head-on intruder to
// the right (the command flown as the guidance flies it), the utility-fusion rule over several
// intruders, its work (value backups), and planners made by the factory sharing one policy.
#include "planners/mdp/mdp_planner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/angle.hpp"
#include "core/error.hpp"
#include "mdp_test_support.hpp"
#include "planners/mdp/policy_file.hpp"
#include "sim/guidance.hpp"

namespace uavca {
namespace {

using mdp_test::kEast;

PolicyRequest request_at(Pose own, Vec2 goal, const std::vector<Track>& intruders) {
  PolicyRequest r;
  r.own = own;
  r.own_velocity_mps = heading_unit(own.heading_rad) * r.spec.speed_mps;
  r.goal_m = goal;
  r.intruders = intruders;
  return r;
}

// The path the guidance flies for the command.
std::vector<Vec2> flown(const PolicyResult& out, const PolicyRequest& r) {
  return command_path(out.command, r.own, r.spec.speed_mps, r.step_s, r.goal_m);
}

TEST(FuseSafety, SumOrMinPerManoeuvre) {
  const std::vector<ManoeuvreValues> v{{-1.0, -2.0, -3.0, -4.0}, {-5.0, 0.0, -1.0, -1.0}};
  EXPECT_EQ(fuse_safety(v, FusionRule::kSum), (ManoeuvreValues{-6.0, -2.0, -4.0, -5.0}));
  EXPECT_EQ(fuse_safety(v, FusionRule::kMin), (ManoeuvreValues{-5.0, -2.0, -3.0, -4.0}));
  EXPECT_EQ(fuse_safety({}, FusionRule::kMin), (ManoeuvreValues{}));
}

TEST(RouteValue, ZeroOnTheRouteAndWorseFartherOff) {
  const MdpParams p;
  const double turn = deg_to_rad(22.0);
  EXPECT_EQ(route_value(0.0, turn, p), 0.0);
  double last = 0.0;
  for (const double deg : {5.0, 22.0, 45.0, 90.0, 180.0}) {
    const double v = route_value(deg_to_rad(deg), turn, p);
    EXPECT_LT(v, last) << deg;
    EXPECT_DOUBLE_EQ(route_value(-deg_to_rad(deg), turn, p), v);
    last = v;
  }
}

TEST(MdpDecide, HeadsForTheGoalWithNoIntruderNear) {
  const Policy& policy = mdp_test::default_policy();
  const MdpParams p;
  const double max_turn = UavSpec{}.max_turn_rate_rad_s;
  for (const double bearing_deg : {0.0, 10.0, -10.0, 60.0, -120.0, 179.0}) {
    const Vec2 goal = Vec2{250, 250} + heading_unit(kEast + deg_to_rad(bearing_deg)) * 200.0;
    // One intruder far off the grid, one behind and going away.
    const std::vector<Track> intruders{{{250, 480}, {5, 0}}, {{180, 250}, {-5, 0}}};
    const MdpDecision d = mdp_decide(policy, p, request_at({{250, 250}, kEast}, goal, intruders));
    EXPECT_EQ(d.manoeuvre, MdpManoeuvre::kTowardGoal) << bearing_deg;
    EXPECT_NEAR(d.turn_rad, std::clamp(deg_to_rad(bearing_deg), -max_turn, max_turn), 1e-9);
  }
  // Within one step's turn the command is straight at the goal.
  MdpPlanner planner(p, std::make_shared<const Policy>(mdp_test::default_policy()));
  const PolicyRequest near_goal = request_at({{250, 250}, kEast}, {400, 260}, {});
  const PolicyResult plan = planner.command(near_goal);
  EXPECT_EQ(plan.command, VelocityCommand::to_goal());
  EXPECT_EQ(flown(plan, near_goal), (std::vector<Vec2>{{400, 260}}));
  EXPECT_EQ(plan.work, 0u);
}

TEST(MdpDecide, TurnsRightForAHeadOnIntruder) {
  const Policy& policy = mdp_test::default_policy();
  const std::vector<Track> head_on{{{310, 250}, {-5, 0}}};  // 60 m ahead, on the route
  const PolicyRequest r = request_at({{250, 250}, kEast}, {450, 250}, head_on);
  const MdpDecision d = mdp_decide(policy, MdpParams{}, r);
  EXPECT_EQ(d.manoeuvre, MdpManoeuvre::kRight);
  EXPECT_NEAR(d.turn_rad, UavSpec{}.max_turn_rate_rad_s, 1e-12);
  // The command is the right turn at the full rate for three steps, flown along the arc (south
  // of the eastbound track), then at the goal.
  MdpPlanner planner(MdpParams{}, std::make_shared<const Policy>(policy));
  const PolicyResult plan = planner.command(r);
  EXPECT_EQ(plan.command, VelocityCommand::turn(r.spec.max_turn_rate_rad_s, 3.0 * r.step_s));
  const std::vector<Vec2> path = flown(plan, r);
  ASSERT_GE(path.size(), 3u);
  EXPECT_LT(path[path.size() - 2].y, 250.0 - 5.0);
  EXPECT_EQ(path.back(), r.goal_m);
  EXPECT_NEAR(distance(path[0], r.own.position), 2.5, 0.01);  // half a step along the arc
}

// The fused score is the rule written out: each intruder's safety value, weighted by its side,
// summed (or the least taken), plus the turn cost and the route after the manoeuvre.
TEST(MdpDecide, FusesIntrudersByTheDocumentedRule) {
  const Policy& policy = mdp_test::default_policy();
  const EncounterModel& model = policy.model();
  const std::vector<Track> intruders{{{320, 265}, {-5, 0}},
                                     {{290, 200}, {0, 5}},
                                     {{250, 480}, {0, -5}}};  // the last one is off the grid
  const PolicyRequest r = request_at({{250, 250}, kEast}, {450, 300}, intruders);
  for (const FusionRule rule : {FusionRule::kSum, FusionRule::kMin}) {
    MdpParams p;
    p.fusion = rule;
    const MdpDecision d = mdp_decide(policy, p, r);
    EXPECT_EQ(d.intruders_on_grid, 2);
    const double model_turn = model.action_turn_rad(MdpAction::kRight);
    const double bearing = wrap_pi(heading_of(r.goal_m - r.own.position) - kEast);
    const double goal_turn = std::clamp(bearing, -model_turn, model_turn);
    const std::array<double, 4> turns{0.0, -model_turn, model_turn, goal_turn};
    for (int m = 0; m < kMdpManoeuvreCount; ++m) {
      std::vector<double> s;
      for (std::size_t i = 0; i < 2; ++i) {
        const RelativeState rel = relative_state(r.own, intruders[i]);
        const double w = 1.0 + p.right_of_way * rel.x_m / std::hypot(rel.x_m, rel.y_m);
        s.push_back(w * model.safety_value(policy.values(), rel, turns[m]));
      }
      const double fused = rule == FusionRule::kSum ? s[0] + s[1] : std::min(s[0], s[1]);
      const double expected = fused - p.turn_cost * std::abs(turns[m]) / model_turn +
                              p.discount * route_value(bearing - turns[m], model_turn, p);
      EXPECT_NEAR(d.score[m], expected, 1e-9) << m;
    }
    // The manoeuvre flown is the best scored one.
    const double best = *std::max_element(d.score.begin(), d.score.end());
    EXPECT_GE(d.score[int(d.manoeuvre)], best - p.right_margin);
  }
}

TEST(MdpDecide, SumAndMinDifferWhenThreatsAddUp) {
  // Two intruders, each mildly worse for a right turn; one much worse for a left turn. The
  // sum weighs both mild threats, the min only the worst: scores differ as the rule says.
  const std::vector<ManoeuvreValues> v{
      {-1.0, -10.0, -4.0, -1.0}, {-1.0, 0.0, -4.0, -1.0}, {-1.0, 0.0, -4.0, -1.0}};
  const ManoeuvreValues sum = fuse_safety(v, FusionRule::kSum);
  const ManoeuvreValues min = fuse_safety(v, FusionRule::kMin);
  EXPECT_LT(sum[int(MdpManoeuvre::kRight)], sum[int(MdpManoeuvre::kLeft)]);  // sum: left better
  EXPECT_GT(min[int(MdpManoeuvre::kRight)], min[int(MdpManoeuvre::kLeft)]);  // min: right better
}

TEST(MdpPlanner, RejectsAPolicyOfOtherModelParameters) {
  MdpParams other;
  other.discount = 0.9;
  try {
    MdpPlanner planner(other, std::make_shared<const Policy>(mdp_test::default_policy()));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("mdp.discount"), std::string::npos) << e.what();
  }
  MdpParams bad;
  bad.heading_bins = 3;
  EXPECT_THROW((void)make_mdp_factory(bad, std::nullopt), InputError);
}

TEST(MdpPlanner, FactoryPlannersShareOnePolicyFromTheCache) {
  const mdp_test::TempFolder folder("factory");
  const auto dir = folder.path();
  const MdpParams p = mdp_test::coarse_params();
  const PlannerFactory factory = make_mdp_factory(p, dir);
  EXPECT_TRUE(std::filesystem::exists(dir / policy_cache_name(p)));
  const auto a = factory();
  const auto b = factory();
  const auto* ma = dynamic_cast<const MdpPlanner*>(a.velocity_policy());
  const auto* mb = dynamic_cast<const MdpPlanner*>(b.velocity_policy());
  ASSERT_TRUE(ma != nullptr && mb != nullptr);
  EXPECT_EQ(ma->policy().get(), mb->policy().get());
  // A second factory reads the same cache.
  const auto direct = make_mdp_factory(p, dir)();
  EXPECT_EQ(encode_policy(*dynamic_cast<const MdpPlanner&>(*direct.velocity_policy()).policy()),
            encode_policy(*ma->policy()));
}

// Every intruder is weighed, each against the one policy. How long a decision among 31 takes is
// BM_Decision/mdp/uavs:32's (bench/planning_bench.cpp), not a test's.
TEST(MdpPlanner, ThirtyOneIntrudersAreEachWeighed) {
  MdpPlanner planner(MdpParams{}, std::make_shared<const Policy>(mdp_test::default_policy()));
  std::vector<Track> intruders;
  for (int i = 0; i < 31; ++i) {
    const double a = 2 * kPi * i / 31;
    intruders.push_back(
        {Vec2{250, 250} + heading_unit(a) * (40.0 + 4.0 * i), heading_unit(a + kPi) * 5.0});
  }
  const PolicyRequest r = request_at({{250, 250}, kEast}, {450, 250}, intruders);
  const PolicyResult first = planner.command(r);
  EXPECT_EQ(first.work, 31u * 4u);  // a backup for each of the four manoeuvres
  EXPECT_EQ(planner.command(r).command, first.command);
}

}  // namespace
}  // namespace uavca
