// The rules of the air (14 CFR 91.113, SPEC 4) flown: two cooperative UAVs on a collision
// course, from 8 relative headings and at several speeds, for both A* heuristics. Who gives
// way is worked out here from the starting geometry alone: head-on, both turn right;
// converging, the UAV that has the other on its right gives way and turns right, behind it;
// overtaking (approaching from within 70 degrees of the other's tail), the overtaking UAV
// passes to the right. The UAV that stands on never turns left first. From the trace's samples:
// the least distance between the two (chord by chord, tick by tick), the first turn before it,
// and the heading's whole swing (no loops: never more than 270 degrees).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/angle.hpp"
#include "planners/registry.hpp"
#include "sim/simulator.hpp"
#include "study/study_spec.hpp"
#include "support/segment_distance.hpp"

namespace uavca {
namespace {

struct Geometry {
  double relative_heading_deg;  // the intruder's heading less the own's
  double own_speed_mps;
  double intruder_speed_mps;
};

struct Encounter {
  std::string heuristic;
  Geometry g;
};

void PrintTo(const Encounter& e, std::ostream* os) {
  *os << e.heuristic << " h" << e.g.relative_heading_deg << " " << e.g.own_speed_mps << "/"
      << e.g.intruder_speed_mps;
}

constexpr double kMeetInS = 24.0;
const Vec2 kMeet{250.0, 250.0};

UavMission on_course(std::string id, double heading_deg, double speed_mps) {
  UavMission m;
  m.id = std::move(id);
  const Vec2 u = heading_unit(deg_to_rad(heading_deg));
  m.start = kMeet - u * (speed_mps * kMeetInS);
  m.heading_rad = deg_to_rad(heading_deg);
  m.spec.speed_mps = speed_mps;
  m.waypoints = {kMeet + u * 200.0};
  return m;
}

double degrees_between(double to_deg, double from_deg) {
  return rad_to_deg(wrap_pi(deg_to_rad(to_deg - from_deg)));
}

enum class Role { kGiveWay, kStandOn };

// SPEC 4's reading of 91.113, from each UAV's start: its heading, the other's bearing.
Role role_of(const UavMission& self, const UavMission& other) {
  const double own = rad_to_deg(*self.heading_rad);
  const double theirs = rad_to_deg(*other.heading_rad);
  if (std::abs(degrees_between(theirs, own + 180.0)) <= 20.0) return Role::kGiveWay;  // head-on
  // Within 70 degrees of the other's tail, and closing on it: overtaking.
  const double self_from_other =
      degrees_between(rad_to_deg(heading_of(self.start - other.start)), theirs);
  if (std::abs(self_from_other) >= 110.0) {
    return self.spec.speed_mps > other.spec.speed_mps ? Role::kGiveWay : Role::kStandOn;
  }
  const double other_from_self =
      degrees_between(rad_to_deg(heading_of(other.start - self.start)), own);
  if (std::abs(other_from_self) >= 110.0) return Role::kStandOn;   // being overtaken
  return other_from_self > 0.0 ? Role::kGiveWay : Role::kStandOn;  // the other on its right
}

struct Flown {
  // Signed (clockwise positive) heading change first past 10 deg, before the closest approach:
  // the turn of the encounter (later turns fly the UAV back onto its waypoint).
  double first_turn_deg = 0.0;
  double swing_deg = 0.0;  // max - min of the unwrapped heading, over the whole flight
};

Flown flown_of(const std::vector<TraceSample>& samples, std::size_t closest_tick) {
  Flown f;
  double unwrapped = 0.0, low = 0.0, high = 0.0;
  for (std::size_t k = 1; k < samples.size(); ++k) {
    unwrapped += rad_to_deg(wrap_pi(samples[k].heading_rad - samples[k - 1].heading_rad));
    low = std::min(low, unwrapped);
    high = std::max(high, unwrapped);
    if (k <= closest_tick && f.first_turn_deg == 0.0 && std::abs(unwrapped) > 10.0) {
      f.first_turn_deg = unwrapped;
    }
  }
  f.swing_deg = high - low;
  return f;
}

struct Closest {
  double distance_m;
  std::size_t tick;  // the tick whose chord holds it
};

// Least distance of two sampled tracks, each tick's motion a straight chord at constant speed.
Closest closest_approach(const std::vector<TraceSample>& a, const std::vector<TraceSample>& b) {
  Closest c{distance(a[0].position_m, b[0].position_m), 0};
  const std::size_t n = std::min(a.size(), b.size());
  for (std::size_t k = 1; k < n; ++k) {
    const double d = testing_support::chord_least_distance(a[k - 1].position_m, a[k].position_m,
                                                           b[k - 1].position_m, b[k].position_m);
    if (d < c.distance_m) c = {d, k};
  }
  return c;
}

class RulesOfTheAir : public testing::TestWithParam<Encounter> {};

TEST_P(RulesOfTheAir, GiveWayToTheRightAndNoLoops) {
  const Encounter& e = GetParam();
  const UavMission own = on_course("own", 90.0, e.g.own_speed_mps);
  const UavMission intruder =
      on_course("intruder", 90.0 + e.g.relative_heading_deg, e.g.intruder_speed_mps);
  const Scenario s{{500.0, 5.0}, {own, intruder}};
  const Preset preset = preset_by_name("thesis");
  const std::string planner = "astar-" + e.heuristic;
  // The form every comparison flies: flyable moves, swept dangerous grids.
  const std::vector<ParamOverride> flyable = {
      {"motion", "flyable"}, {"danger_model", "swept"}, {"rules_of_the_air", "on"}};
  const RunOutput out =
      simulate(s, preset, find_planner(planner)->configure(flyable), {planner, true});
  ASSERT_TRUE(out.trace);
  const auto& samples = out.trace->samples;
  const Closest closest = closest_approach(samples[0], samples[1]);
  EXPECT_GT(closest.distance_m, preset.sim.crash_distance_m);
  EXPECT_EQ(out.metrics.crashes, 0);
  EXPECT_EQ(out.metrics.missions_completed, 2);
  const UavMission* uavs[2] = {&own, &intruder};
  for (int i = 0; i < 2; ++i) {
    const Role role = role_of(*uavs[i], *uavs[1 - i]);
    const Flown f = flown_of(samples[i], closest.tick);
    const std::string who =
        uavs[i]->id + (role == Role::kGiveWay ? " (gives way)" : " (stands on)");
    if (role == Role::kGiveWay) {
      EXPECT_GT(f.first_turn_deg, 0.0) << who << " turned left first, or not at all";
    } else {
      EXPECT_GE(f.first_turn_deg, 0.0) << who << " turned left first";
    }
    EXPECT_LE(f.swing_deg, 270.0) << who << " looped";
  }
}

std::vector<Encounter> encounters() {
  const Geometry geometries[] = {
      {180, 5, 5}, {45, 5, 5},  {90, 5, 5},  {135, 5, 5}, {225, 5, 5},
      {270, 5, 5}, {315, 5, 5}, {0, 7, 5},   {0, 5, 7},   {90, 7, 5},
      {270, 5, 7}, {135, 7, 5}, {225, 5, 7}, {160, 5, 5}, {200, 5, 5},
  };
  std::vector<Encounter> out;
  for (const char* h : {"conservative", "aggressive"}) {
    for (const Geometry& g : geometries) out.push_back({h, g});
  }
  return out;
}

INSTANTIATE_TEST_SUITE_P(BothHeuristics, RulesOfTheAir, testing::ValuesIn(encounters()),
                         [](const testing::TestParamInfo<Encounter>& info) {
                           const Geometry& g = info.param.g;
                           return info.param.heuristic + "_h" +
                                  std::to_string(int(g.relative_heading_deg)) + "_" +
                                  std::to_string(int(g.own_speed_mps)) + "_" +
                                  std::to_string(int(g.intruder_speed_mps));
                         });

// Two UAVs of the comparison's own draw (500 m, 2 UAVs; the study seed 1's scenarios 2 and 6)
// that meet while one of them turns onto its next leg: with the rules on both gave their duty
// its due and still collided, when a UAV standing on kept only 5 m from the other's
// constant-velocity prediction, which its own turn left behind.
struct StudyEncounter {
  std::string heuristic;
  int scenario;
};

void PrintTo(const StudyEncounter& e, std::ostream* os) {
  *os << e.heuristic << ", scenario " << e.scenario;
}

class RulesOfTheAirOnTheStudysDraw : public testing::TestWithParam<StudyEncounter> {};

TEST_P(RulesOfTheAirOnTheStudysDraw, AStandOnUavTurningOntoItsNextLegIsKeptClearOf) {
  const StudyEncounter& e = GetParam();
  const Preset preset = preset_by_name("compare");
  const Scenario s = study_scenario(preset, 500.0, 2, scenario_seed(1, e.scenario));
  const std::string planner = "astar-" + e.heuristic;
  const PlannerEntry& entry = *find_planner(planner);
  std::vector<ParamOverride> form;  // the preset's defaults for this planner
  for (const auto& d : preset.planner_defaults) {
    if (entry.accepts(d.key)) form.push_back(d);
  }
  form.push_back({"rules_of_the_air", "on"});
  const RunOutput out = simulate(s, preset, entry.configure(form), {planner, true});
  ASSERT_TRUE(out.trace);
  const Closest closest = closest_approach(out.trace->samples[0], out.trace->samples[1]);
  EXPECT_GT(closest.distance_m, preset.sim.crash_distance_m);
  EXPECT_EQ(out.metrics.crashes, 0);
}

INSTANTIATE_TEST_SUITE_P(TheCrashesThatWere, RulesOfTheAirOnTheStudysDraw,
                         testing::Values(StudyEncounter{"conservative", 2},
                                         StudyEncounter{"aggressive", 6}),
                         [](const testing::TestParamInfo<StudyEncounter>& info) {
                           return info.param.heuristic + "_scenario" +
                                  std::to_string(info.param.scenario);
                         });

}  // namespace
}  // namespace uavca
