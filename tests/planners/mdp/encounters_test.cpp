// The mdp planner through the real simulator (thesis preset): a head-on pair, a right-angle
// crossing, four UAVs meeting in the middle and a ring of eight all survive and complete their
// missions; the symmetric head-on is settled by the rules of the air (both turn right).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "core/angle.hpp"
#include "mdp_test_support.hpp"
#include "planners/mdp/mdp_planner.hpp"
#include "sim/simulator.hpp"

namespace uavca {
namespace {

UavMission uav(std::string id, Vec2 start, Vec2 waypoint) {
  UavMission m;
  m.id = std::move(id);
  m.start = start;
  m.waypoints = {waypoint};
  return m;
}

PlannerFactory factory() {
  auto policy = std::make_shared<const Policy>(mdp_test::default_policy());
  return [policy] { return std::make_unique<MdpPlanner>(MdpParams{}, policy); };
}

std::vector<UavMission> ring_of(int n) {
  std::vector<UavMission> ring;
  const Vec2 centre{250, 250};
  for (int i = 0; i < n; ++i) {
    const Vec2 d = heading_unit(2 * kPi * i / n) * 200.0;
    ring.push_back(uav("r" + std::to_string(i), centre + d, centre - d));
  }
  return ring;
}

struct Encounter {
  std::string name;
  std::vector<UavMission> uavs;
  double min_separation_m;  // required
  double deviation_max;     // allowed
};

// Without this, gtest prints the value's bytes, padding and string buffers included, which
// reads uninitialised memory (valgrind's memcheck reports it).
void PrintTo(const Encounter& e, std::ostream* os) { *os << e.name; }

class MdpEncounter : public testing::TestWithParam<Encounter> {};

TEST_P(MdpEncounter, NoCrashAndEveryMissionCompleted) {
  const Encounter& e = GetParam();
  const Scenario s{{500.0, 5.0}, e.uavs};
  const RunMetrics m = simulate(s, preset_by_name("thesis"), factory(), {"mdp", false}).metrics;
  EXPECT_EQ(m.crashes, 0);
  EXPECT_EQ(m.missions_completed, int(e.uavs.size()));
  EXPECT_GT(m.planner_calls, 0);
  EXPECT_EQ(m.fallbacks, 0);
  EXPECT_GT(m.min_separation_m, e.min_separation_m);
  ASSERT_TRUE(m.deviation_ratio_max.has_value());
  EXPECT_LT(*m.deviation_ratio_max, e.deviation_max);
}

// Measured with the defaults: head-on 30.0 m apart at worst, deviation 1.02; crossing 23 m,
// 2.17 (the pair flies side by side a while before one gives way: the pairwise model sees an
// intruder flying beside it as a risk to turn toward; the one that gave way then flies back to
// its waypoint and meets the other again: before waypoints were bounded by the pass bound, it
// counted its waypoint 66 m to the side and left, 35 m and 1.84); four-way 38 m, 1.05; ring
// 39 m, 1.08. The crossing is held to half the conflict distance, not to what it flew.
INSTANTIATE_TEST_SUITE_P(
    Thesis, MdpEncounter,
    testing::Values(Encounter{"head_on",
                              {uav("a", {100, 250}, {400, 250}), uav("b", {400, 250}, {100, 250})},
                              25.0,
                              1.1},
                    Encounter{"crossing",
                              {uav("a", {100, 250}, {400, 250}), uav("c", {250, 100}, {250, 400})},
                              15.0,
                              2.5},
                    Encounter{"four_way",
                              {uav("a", {100, 250}, {400, 250}), uav("b", {400, 250}, {100, 250}),
                               uav("c", {250, 100}, {250, 400}), uav("d", {250, 400}, {250, 100})},
                              30.0,
                              1.2},
                    Encounter{"ring_of_8", ring_of(8), 30.0, 1.2}),
    [](const testing::TestParamInfo<Encounter>& info) { return info.param.name; });

TEST(MdpHeadOn, BothTurnRight) {
  const Scenario s{{500.0, 5.0},
                   {uav("a", {100, 250}, {400, 250}), uav("b", {400, 250}, {100, 250})}};
  const RunOutput out = simulate(s, preset_by_name("thesis"), factory(), {"mdp", true});
  ASSERT_TRUE(out.trace.has_value());
  double east_bound_lowest = 250.0, west_bound_highest = 250.0;
  for (const auto& q : out.trace->samples[0]) {
    east_bound_lowest = std::min(east_bound_lowest, q.position_m.y);
  }
  for (const auto& q : out.trace->samples[1]) {
    west_bound_highest = std::max(west_bound_highest, q.position_m.y);
  }
  EXPECT_LT(east_bound_lowest, 250.0 - 10.0);
  EXPECT_GT(west_bound_highest, 250.0 + 10.0);
}

}  // namespace
}  // namespace uavca
