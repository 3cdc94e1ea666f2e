// `orca` through the real simulator (thesis preset): the classic encounters (head-on, crossing,
// overtaking, four UAVs meeting in the middle, a ring of eight swapping sides) and a head-on
// with a non-cooperative intruder are all flown without a crash, every mission completed, with
// separation to spare, by UAVs that only fly what their turn rate allows.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "core/angle.hpp"
#include "planners/orca/orca_planner.hpp"
#include "sim/simulator.hpp"
#include "world/generator.hpp"

namespace uavca {
namespace {

UavMission uav(std::string id, Vec2 start, Vec2 waypoint, double speed_mps = 5.0) {
  UavMission m;
  m.id = std::move(id);
  m.start = start;
  m.waypoints = {waypoint};
  m.spec.speed_mps = speed_mps;
  m.spec.max_turn_rate_rad_s = deg_to_rad(22.0);
  return m;
}

const PlannerFactory kOrca = [] { return std::make_unique<OrcaPlanner>(OrcaParams{}); };

std::vector<UavMission> ring(int count, double radius_m) {
  std::vector<UavMission> out;
  const Vec2 centre{250.0, 250.0};
  for (int i = 0; i < count; ++i) {
    const Vec2 dir = heading_unit(2.0 * kPi * i / count);
    out.push_back(uav("r" + std::to_string(i), centre + dir * radius_m, centre - dir * radius_m));
  }
  return out;
}

struct Encounter {
  std::string name;
  std::vector<UavMission> uavs;
  double min_separation_m;  // what the encounter must keep at least
};

// Without this, gtest prints the value's bytes, padding and string buffers included, which
// reads uninitialised memory (valgrind's memcheck reports it).
void PrintTo(const Encounter& e, std::ostream* os) { *os << e.name; }

// A pair on a collision course keeps at least the combined radius less what a fixed-wing UAV
// cannot turn away in time; crowds (four-way, ring) are allowed less, still far from a crash.
const double kPairSeparation_m = 1.5 * OrcaParams{}.radius_m;
const double kCrowdSeparation_m = 1.0 * OrcaParams{}.radius_m;

std::vector<Encounter> encounters() {
  return {
      {"head_on",
       {uav("a", {100, 250}, {400, 250}), uav("b", {400, 250}, {100, 250})},
       kPairSeparation_m},
      {"head_on_offset",
       {uav("a", {100, 250}, {400, 250}), uav("b", {400, 255}, {100, 255})},
       kPairSeparation_m},
      {"crossing",
       {uav("a", {100, 250}, {400, 250}), uav("c", {250, 100}, {250, 400})},
       kPairSeparation_m},
      {"oblique",
       {uav("a", {100, 250}, {400, 250}), uav("c", {350, 100}, {150, 400})},
       kPairSeparation_m},
      // A faster UAV (8 m/s) catching up with a slower one on the same line.
      {"overtaking",
       {uav("slow", {120, 250}, {400, 250}), uav("fast", {40, 250}, {470, 250}, 8.0)},
       kPairSeparation_m},
      {"four_way",
       {uav("a", {100, 250}, {400, 250}), uav("b", {400, 250}, {100, 250}),
        uav("c", {250, 100}, {250, 400}), uav("d", {250, 400}, {250, 100})},
       kCrowdSeparation_m},
      {"ring_of_8", ring(8, 150.0), kCrowdSeparation_m},
  };
}

class OrcaEncounter : public testing::TestWithParam<Encounter> {};

TEST_P(OrcaEncounter, NoCrashEveryMissionCompletedWithSeparation) {
  const Encounter& e = GetParam();
  const Scenario s{{500.0, 5.0}, e.uavs};
  const RunMetrics m = simulate(s, preset_by_name("thesis"), kOrca, {"orca", false}).metrics;
  EXPECT_EQ(m.crashes, 0);
  EXPECT_EQ(m.missions_completed, int(e.uavs.size()));
  EXPECT_GT(m.planner_calls, 0);  // the encounter was avoided, not missed
  EXPECT_EQ(m.fallbacks, 0);
  EXPECT_GT(m.min_separation_m, e.min_separation_m);
  EXPECT_EQ(m.boundary_clamps, 0);
  ASSERT_TRUE(m.deviation_ratio_max.has_value());
  EXPECT_LT(*m.deviation_ratio_max, 1.5);  // a detour, not a tour of the field
}

INSTANTIATE_TEST_SUITE_P(Encounters, OrcaEncounter, testing::ValuesIn(encounters()),
                         [](const testing::TestParamInfo<Encounter>& info) {
                           return info.param.name;
                         });

TEST(OrcaEncounterNonCooperative, OwnTakesTheWholeAvoidance) {
  // b flies its mission whatever comes and shares no intent: a takes the whole manoeuvre.
  std::vector<UavMission> uavs{uav("a", {100, 250}, {400, 250}), uav("b", {400, 250}, {100, 250})};
  uavs[1].cooperative = false;
  const Scenario s{{500.0, 5.0}, uavs};
  const RunOutput out = simulate(s, preset_by_name("thesis"), kOrca, {"orca", true});
  EXPECT_EQ(out.metrics.crashes, 0);
  EXPECT_EQ(out.metrics.missions_completed, 2);
  EXPECT_GT(out.metrics.min_separation_m, kPairSeparation_m);
  ASSERT_TRUE(out.trace.has_value());
  for (const auto& q : out.trace->samples[1]) EXPECT_NEAR(q.position_m.y, 250.0, 1e-6);
}

TEST(OrcaEncounterHeadOn, BothTurnRight) {
  const Scenario s{{500.0, 5.0},
                   {uav("a", {100, 250}, {400, 250}), uav("b", {400, 250}, {100, 250})}};
  const RunOutput out = simulate(s, preset_by_name("thesis"), kOrca, {"orca", true});
  ASSERT_TRUE(out.trace.has_value());
  double east_bound_lowest = 250.0, west_bound_highest = 250.0;
  for (const auto& q : out.trace->samples[0]) {
    east_bound_lowest = std::min(east_bound_lowest, q.position_m.y);
  }
  for (const auto& q : out.trace->samples[1]) {
    west_bound_highest = std::max(west_bound_highest, q.position_m.y);
  }
  EXPECT_LT(east_bound_lowest, 250.0 - 5.0);
  EXPECT_GT(west_bound_highest, 250.0 + 5.0);
}

// The thesis's generated scenarios in the dense 500 m field: ORCA keeps nearly every UAV alive
// and does not freeze the crowd (missions still get done within the run's 600 s).
TEST(OrcaDenseField, SurvivesAndCompletesOverSeeds) {
  const Preset preset = preset_by_name("thesis");
  int alive = 0, completed = 0, total = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const Scenario s =
        generate_scenario({500.0, 5.0}, {5.0, deg_to_rad(22.0)}, 32, seed, preset.generator);
    const RunMetrics m = simulate(s, preset, kOrca, {"orca", false}).metrics;
    alive += m.uav_count - m.crashed_uavs;
    completed += m.missions_completed;
    total += m.uav_count;
  }
  EXPECT_GE(double(alive) / total, 0.99);
  EXPECT_GE(double(completed) / total, 0.98);
}

}  // namespace
}  // namespace uavca
