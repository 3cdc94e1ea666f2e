// Presets: `thesis` is the defaults; every parameter can be changed by name, checked.
#include "sim/preset.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "core/error.hpp"

namespace uavca {
namespace {

TEST(Preset, ThesisIsTheDefault) {
  const Preset p = preset_by_name("thesis");
  EXPECT_EQ(p.name, "thesis");
  EXPECT_EQ(p.world.field_size_m, 500.0);
  EXPECT_EQ(p.world.cell_m, 5.0);
  EXPECT_EQ(p.world.speed_mps, 5.0);
  EXPECT_EQ(p.world.max_turn_rate_dps, 22.0);
  EXPECT_EQ(p.sim.tick_s, 0.1);
  EXPECT_EQ(p.sim.step_s, 1.0);
  EXPECT_EQ(p.sim.acceptance_radius_m, 10.0);
  EXPECT_NEAR(p.sim.crash_distance_m, 3 * 1.37, 1e-12);
  EXPECT_EQ(p.sim.crash_rule, CrashRule::kDistance);
  EXPECT_EQ(p.detect.lookahead_s, 35.0);
  EXPECT_EQ(p.generator.leg_m, 50.0);
  EXPECT_EQ(p.generator.waypoints_per_uav, 4);
  EXPECT_EQ(p.generator.direction_tries, 7);
  EXPECT_EQ(preset_names(), (std::vector<std::string>{"thesis", "compare", "auburn", "airspace"}));
  EXPECT_THROW((void)preset_by_name("thesis2"), InputError);
}

// The large airspaces fly the thesis's world; only their legs are longer (500 m to 2 km).
TEST(Preset, AirspaceIsTheThesisWorldWithLongLegs) {
  const Preset p = preset_by_name("airspace");
  EXPECT_EQ(p.name, "airspace");
  EXPECT_EQ(p.generator.leg_m, 500.0);
  EXPECT_EQ(p.generator.leg_max_m, 2000.0);
  const auto a = p.describe(), b = preset_by_name("thesis").describe();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].name == "leg_m" || a[i].name == "leg_max_m") continue;
    EXPECT_EQ(a[i].value, b[i].value) << a[i].name;
  }
}

TEST(Preset, CompareFliesTheThesisWorld) {
  const Preset p = preset_by_name("compare");
  EXPECT_EQ(p.name, "compare");
  const Preset thesis = preset_by_name("thesis");
  const auto a = p.describe(), b = thesis.describe();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].name, b[i].name);
    EXPECT_EQ(a[i].value, b[i].value) << a[i].name;
  }
}

TEST(Preset, ApplyRoutesEachKeyToItsStruct) {
  Preset p;
  EXPECT_TRUE(p.apply({"lookahead_s", "20"}));
  EXPECT_EQ(p.detect.lookahead_s, 20.0);
  EXPECT_TRUE(p.apply({"tick_s", "0.05"}));
  EXPECT_EQ(p.sim.tick_s, 0.05);
  EXPECT_TRUE(p.apply({"speed_mps", "7"}));
  EXPECT_EQ(p.world.speed_mps, 7.0);
  EXPECT_TRUE(p.apply({"leg_m", "40"}));
  EXPECT_EQ(p.generator.leg_m, 40.0);
  EXPECT_TRUE(p.apply({"crash_rule", "cell"}));
  EXPECT_EQ(p.sim.crash_rule, CrashRule::kCell);
  EXPECT_FALSE(p.apply({"alpha", "3"}));  // a planner's parameter, not the preset's
  EXPECT_FALSE(p.apply({"no_such_key", "3"}));
}

TEST(Preset, ApplyRejectsBadValuesNamingTheKey) {
  Preset p;
  for (const auto& [key, value] :
       std::vector<std::pair<std::string, std::string>>{{"lookahead_s", "-1"},
                                                        {"tick_s", "0"},
                                                        {"crash_rule", "sphere"},
                                                        {"speed_mps", "0"},
                                                        {"max_turn_rate_dps", "nan"},
                                                        {"waypoints_per_uav", "1.5"}}) {
    try {
      (void)p.apply({key, value});
      ADD_FAILURE() << key << "=" << value << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(p.detect.lookahead_s, 35.0);
}

TEST(Preset, DescribeListsEveryParameterOnce) {
  const auto infos = Preset{}.describe();
  std::set<std::string> names;
  for (const auto& i : infos) {
    EXPECT_TRUE(names.insert(i.name).second) << "listed twice: " << i.name;
    EXPECT_FALSE(i.value.empty()) << i.name;
    EXPECT_FALSE(i.range.empty()) << i.name;
  }
  for (const char* n : {"field_size_m", "cell_m", "speed_mps", "max_turn_rate_dps", "lookahead_s",
                        "conflict_distance_m", "alert_range_m", "hold_s", "replan_period_s",
                        "tick_s", "step_s", "acceptance_radius_m", "crash_distance_m", "crash_rule",
                        "max_time_s", "leg_m", "waypoints_per_uav", "min_start_separation_m"}) {
    EXPECT_TRUE(names.count(n)) << n;
  }
}

}  // namespace
}  // namespace uavca

namespace uavca {
namespace {

// AU_UAV_ROS's simulator and evaluator (issue 7), value by value.
TEST(Preset, AuburnIsTheTestBedsRules) {
  const Preset p = preset_by_name("auburn");
  EXPECT_EQ(p.name, "auburn");
  EXPECT_EQ(p.world.speed_mps, 11.176);  // 25 mph
  EXPECT_EQ(p.world.max_turn_rate_dps, 22.5);
  EXPECT_EQ(p.sim.tick_s, 1.0);  // 1 Hz updates
  EXPECT_EQ(p.sim.step_s, 1.0);
  EXPECT_EQ(p.sim.kinematics, TickKinematics::kTestbed);  // its own update, in lat/lon
  EXPECT_EQ(p.sim.separation, Separation::kHaversine);
  EXPECT_TRUE(p.sim.reach_all);
  EXPECT_TRUE(p.sim.testbed_int_abs);
  EXPECT_TRUE(p.sim.testbed_literal_step);
  EXPECT_TRUE(p.sim.start_north);
  EXPECT_EQ(p.sim.acceptance_radius_m, 12.0);
  EXPECT_TRUE(p.sim.radius_only_reach);
  EXPECT_EQ(p.detect.conflict_distance_m, 24.0);
  EXPECT_EQ(p.sim.crash_distance_m, 12.0);
  EXPECT_EQ(p.sim.crash_rule, CrashRule::kSampled);
  EXPECT_EQ(p.sim.max_time_s, 600.0);
  EXPECT_GT(p.sim.path_lookahead_m, p.world.speed_mps * p.sim.tick_s);
}

}  // namespace
}  // namespace uavca
