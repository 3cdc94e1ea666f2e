// Both potential-field planners through the real simulator: the encounters a reactive method is
// known to fail (a head-on on the line to the goal, a right-angle crossing) are resolved outside
// the conflict distance with a modest detour, and every UAV completes its mission.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "core/angle.hpp"
#include "planners/apf/apf_planner.hpp"
#include "planners/apf/force_field_planner.hpp"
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

PlannerFactory factory_of(const std::string& name) {
  if (name == "apf") return [] { return std::make_unique<ApfPlanner>(ApfParams{}); };
  return [] { return std::make_unique<ForceFieldPlanner>(ForceFieldParams{}); };
}

const std::vector<UavMission> kHeadOn{uav("a", {100, 250}, {400, 250}),
                                      uav("b", {400, 250}, {100, 250})};
const std::vector<UavMission> kCrossing{uav("a", {100, 250}, {400, 250}),
                                        uav("c", {250, 100}, {250, 400})};
// Both pairs at once: four UAVs meeting in the middle at the same moment.
const std::vector<UavMission> kFourWay{
    uav("a", {100, 250}, {400, 250}), uav("b", {400, 250}, {100, 250}),
    uav("c", {250, 100}, {250, 400}), uav("d", {250, 400}, {250, 100})};

struct Encounter {
  std::string planner;
  std::string name;
  const std::vector<UavMission>* uavs;
};

// Without this, gtest prints the value's bytes, padding and string buffers included, which
// reads uninitialised memory (valgrind's memcheck reports it).
void PrintTo(const Encounter& e, std::ostream* os) { *os << e.planner << ' ' << e.name; }

class PotentialFieldEncounter : public testing::TestWithParam<Encounter> {};

TEST_P(PotentialFieldEncounter, NoCrashAndEveryMissionCompleted) {
  const Encounter& e = GetParam();
  const Scenario s{{500.0, 5.0}, *e.uavs};
  const RunMetrics m = simulate(s, Preset{}, factory_of(e.planner), {e.planner, false}).metrics;
  EXPECT_EQ(m.crashes, 0);
  EXPECT_EQ(m.crashed_uavs, 0);
  EXPECT_EQ(m.missions_completed, int(e.uavs->size()));
  EXPECT_GT(m.planner_calls, 0);  // the encounter was avoided, not missed
  EXPECT_EQ(m.fallbacks, 0);
  EXPECT_GT(m.min_separation_m, Preset{}.detect.conflict_distance_m);
  // Avoided with a detour, not by flying side by side across the field.
  ASSERT_TRUE(m.deviation_ratio_max.has_value());
  EXPECT_LT(*m.deviation_ratio_max, 1.3);
}

// The symmetric head-on is settled by the rules of the air: each UAV turns right, so the
// eastbound one passes south of the line and the westbound one north of it.
class PotentialFieldHeadOn : public testing::TestWithParam<std::string> {};

TEST_P(PotentialFieldHeadOn, BothTurnRight) {
  const std::string planner = GetParam();
  const Scenario s{{500.0, 5.0}, kHeadOn};
  const RunOutput out = simulate(s, Preset{}, factory_of(planner), {planner, true});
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

INSTANTIATE_TEST_SUITE_P(Both, PotentialFieldEncounter,
                         testing::Values(Encounter{"apf", "head_on", &kHeadOn},
                                         Encounter{"apf", "crossing", &kCrossing},
                                         Encounter{"apf", "four_way", &kFourWay},
                                         Encounter{"force_field", "head_on", &kHeadOn},
                                         Encounter{"force_field", "crossing", &kCrossing},
                                         Encounter{"force_field", "four_way", &kFourWay}),
                         [](const testing::TestParamInfo<Encounter>& info) {
                           return info.param.planner + "_" + info.param.name;
                         });
INSTANTIATE_TEST_SUITE_P(Both, PotentialFieldHeadOn, testing::Values("apf", "force_field"));

}  // namespace
}  // namespace uavca
