// The scenario file (SPEC 8), read strictly: every bad input is an InputError whose message
// names the field and the UAV.
#include "io/scenario_json.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/angle.hpp"
#include "core/error.hpp"
#include "world/generator.hpp"

namespace uavca {
namespace {

Scenario parse(const std::string& text, const WorldDefaults& d = {}) {
  return parse_scenario(text, d, "test.json");
}

// The message of the InputError that parsing `text` throws; a test failure if it throws none.
std::string error_of(const std::string& text) {
  try {
    (void)parse(text);
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not an InputError: " << e.what();
    return e.what();
  }
  ADD_FAILURE() << "accepted: " << text;
  return {};
}

// A valid scenario with a second UAV "bravo" whose fields `bravo` replaces.
std::string with_bravo(const std::string& bravo, const std::string& top = "") {
  return "{" + top + R"("uavs": [{"id": "alpha", "start": [10, 10], "waypoints": [[20, 20]]}, )" +
         bravo + "]}";
}

constexpr const char* kSpecExample = R"({ "field": {"size_m": 500, "cell_m": 5},
  "uav":   {"speed_mps": 5, "max_turn_rate_dps": 22},
  "uavs":  [ {"id": "a", "start": [100, 250], "heading_deg": 90,
              "waypoints": [[400, 250], [400, 400]]} ] })";

// What the file states wins over the defaults, but for the keys given explicitly (--set): then
// the default wins, for the field and for every UAV, one that states its own speed included.
TEST(ParseScenario, AGivenDefaultWinsOverTheFile) {
  const std::string text = R"({ "field": {"size_m": 500, "cell_m": 5},
    "uav": {"speed_mps": 5, "max_turn_rate_dps": 22},
    "uavs": [{"id": "a", "start": [100, 250], "waypoints": [[400, 250]]},
             {"id": "b", "start": [400, 100], "speed_mps": 7, "max_turn_rate_dps": 30,
              "waypoints": [[100, 100]]}]})";
  WorldDefaults d;
  d.field_size_m = 800.0;
  d.cell_m = 10.0;
  d.speed_mps = 9.0;
  d.max_turn_rate_dps = 15.0;
  const Scenario file = parse_scenario(text, d, "t.json");
  EXPECT_EQ(file.field.size_m, 500.0);
  EXPECT_EQ(file.uavs[0].spec.speed_mps, 5.0);
  EXPECT_EQ(file.uavs[1].spec.speed_mps, 7.0);

  const std::vector<std::string> given{"speed_mps", "field_size_m"};
  const Scenario set = parse_scenario(text, d, "t.json", given);
  EXPECT_EQ(set.field.size_m, 800.0);
  EXPECT_EQ(set.field.cell_m, 5.0);  // not given: the file's
  EXPECT_EQ(set.uavs[0].spec.speed_mps, 9.0);
  EXPECT_EQ(set.uavs[1].spec.speed_mps, 9.0);
  EXPECT_NEAR(set.uavs[0].spec.max_turn_rate_rad_s, deg_to_rad(22.0), 1e-15);
  EXPECT_NEAR(set.uavs[1].spec.max_turn_rate_rad_s, deg_to_rad(30.0), 1e-15);

  // A given field too small for the file's points is refused, naming the point.
  d.field_size_m = 300.0;
  try {
    (void)parse_scenario(text, d, "t.json", given);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("uavs[0]"), std::string::npos) << e.what();
  }
}

TEST(ParseScenario, AcceptsTheSpecExample) {
  const Scenario s = parse(kSpecExample);
  EXPECT_EQ(s.field.size_m, 500.0);
  EXPECT_EQ(s.field.cell_m, 5.0);
  ASSERT_EQ(s.uavs.size(), 1u);
  const UavMission& a = s.uavs[0];
  EXPECT_EQ(a.id, "a");
  EXPECT_EQ(a.start, (Vec2{100, 250}));
  ASSERT_TRUE(a.heading_rad.has_value());
  EXPECT_NEAR(*a.heading_rad, 0.5 * kPi, 1e-12);  // degrees clockwise from north
  EXPECT_EQ(a.spec.speed_mps, 5.0);
  EXPECT_NEAR(a.spec.max_turn_rate_rad_s, deg_to_rad(22.0), 1e-15);
  ASSERT_EQ(a.waypoints.size(), 2u);
  EXPECT_EQ(a.waypoints[0], (Vec2{400, 250}));
  EXPECT_EQ(a.waypoints[1], (Vec2{400, 400}));
}

TEST(ParseScenario, DefaultsFillLeftOutFields) {
  const Scenario s =
      parse(R"({"uavs": [{"id": "a", "start": [100, 250], "waypoints": [[400, 250]]}]})");
  EXPECT_EQ(s.field.size_m, 500.0);
  EXPECT_EQ(s.field.cell_m, 5.0);
  EXPECT_EQ(s.uavs[0].spec.speed_mps, 5.0);
  EXPECT_NEAR(s.uavs[0].spec.max_turn_rate_rad_s, deg_to_rad(22.0), 1e-15);
  EXPECT_FALSE(s.uavs[0].heading_rad.has_value());

  // The defaults come from the preset.
  WorldDefaults d;
  d.field_size_m = 1000.0;
  d.cell_m = 10.0;
  d.speed_mps = 7.0;
  d.max_turn_rate_dps = 30.0;
  const Scenario t =
      parse(R"({"uavs": [{"id": "a", "start": [900, 900], "waypoints": [[950, 950]]}]})", d);
  EXPECT_EQ(t.field.size_m, 1000.0);
  EXPECT_EQ(t.field.cell_m, 10.0);
  EXPECT_EQ(t.uavs[0].spec.speed_mps, 7.0);
  EXPECT_NEAR(t.uavs[0].spec.max_turn_rate_rad_s, deg_to_rad(30.0), 1e-15);
}

TEST(ParseScenario, HeadingLeftOutPointsAtTheFirstWaypoint) {
  const Scenario s = parse(R"({"uavs": [
      {"id": "ne", "start": [100, 100], "waypoints": [[200, 200]]},
      {"id": "w", "start": [300, 100], "waypoints": [[100, 100], [0, 0]]}]})");
  EXPECT_NEAR(s.uavs[0].initial_heading_rad(), 0.25 * kPi, 1e-12);
  EXPECT_NEAR(s.uavs[1].initial_heading_rad(), 1.5 * kPi, 1e-12);
}

TEST(ParseScenario, HeadingIsWrappedAndPerUavSpecOverrides) {
  const Scenario s = parse(R"({"uav": {"speed_mps": 6},
      "uavs": [{"id": "a", "start": [0, 0], "heading_deg": 450, "waypoints": [[500, 500]]},
               {"id": "b", "start": [10, 0], "heading_deg": -90, "speed_mps": 8,
                "max_turn_rate_dps": 10, "waypoints": [[20, 20]]}]})");
  EXPECT_NEAR(*s.uavs[0].heading_rad, 0.5 * kPi, 1e-12);
  EXPECT_NEAR(*s.uavs[1].heading_rad, 1.5 * kPi, 1e-12);
  EXPECT_EQ(s.uavs[0].spec.speed_mps, 6.0);  // the file's common UAV
  EXPECT_EQ(s.uavs[1].spec.speed_mps, 8.0);  // its own
  EXPECT_NEAR(s.uavs[1].spec.max_turn_rate_rad_s, deg_to_rad(10.0), 1e-15);
  EXPECT_NEAR(s.uavs[0].spec.max_turn_rate_rad_s, deg_to_rad(22.0), 1e-15);
}

TEST(ParseScenario, PointsOnTheFieldEdgeAreInside) {
  const Scenario s = parse(R"({"field": {"size_m": 1000},
      "uavs": [{"id": "a", "start": [0, 0], "waypoints": [[1000, 1000], [800, 0]]}]})");
  EXPECT_EQ(s.field.size_m, 1000.0);
  EXPECT_EQ(s.uavs[0].waypoints[0], (Vec2{1000, 1000}));
}

struct BadInput {
  const char* name;
  std::string text;
  std::vector<std::string> must_name;  // substrings the message must hold
};

// Without this, gtest prints the value's bytes, padding and string buffers included, which
// reads uninitialised memory (valgrind's memcheck reports it).
void PrintTo(const BadInput& b, std::ostream* os) { *os << b.name; }

class ParseScenarioRejects : public testing::TestWithParam<BadInput> {};

TEST_P(ParseScenarioRejects, WithAMessageNamingTheFieldAndTheUav) {
  const BadInput& b = GetParam();
  const std::string msg = error_of(b.text);
  EXPECT_NE(msg.find("test.json"), std::string::npos) << msg;  // the source
  for (const auto& s : b.must_name)
    EXPECT_NE(msg.find(s), std::string::npos) << "'" << s << "' in: " << msg;
}

const std::string kGood = R"("start": [100, 100], "waypoints": [[200, 200]])";

INSTANTIATE_TEST_SUITE_P(
    Spec8, ParseScenarioRejects,
    testing::Values(
        BadInput{"unknown_top_level_key",
                 with_bravo(R"({"id": "bravo", )" + kGood + "}", R"("colour": 1, )"),
                 {"colour", "unknown"}},
        BadInput{"unknown_key_in_field",
                 with_bravo(R"({"id": "bravo", )" + kGood + "}",
                            R"("field": {"size_m": 500, "sise": 1}, )"),
                 {"field.sise"}},
        BadInput{"unknown_key_in_uav_defaults",
                 with_bravo(R"({"id": "bravo", )" + kGood + "}", R"("uav": {"speed": 5}, )"),
                 {"uav.speed"}},
        BadInput{"unknown_key_in_a_uav",
                 with_bravo(R"({"id": "bravo", "speeed_mps": 5, )" + kGood + "}"),
                 {"speeed_mps", "bravo"}},
        BadInput{"string_for_a_number",
                 with_bravo(R"({"id": "bravo", "start": ["100", 100], "waypoints": [[200, 200]]})"),
                 {"start", "bravo", "number"}},
        BadInput{"string_for_speed",
                 with_bravo(R"({"id": "bravo", "speed_mps": "fast", )" + kGood + "}"),
                 {"speed_mps", "bravo"}},
        BadInput{"boolean_for_heading",
                 with_bravo(R"({"id": "bravo", "heading_deg": true, )" + kGood + "}"),
                 {"heading_deg", "bravo"}},
        BadInput{"null_for_a_coordinate",
                 with_bravo(R"({"id": "bravo", "start": [100, null], "waypoints": [[200, 200]]})"),
                 {"start", "bravo"}},
        BadInput{"string_for_field_size",
                 with_bravo(R"({"id": "bravo", )" + kGood + "}", R"("field": {"size_m": "500"}, )"),
                 {"field.size_m"}},
        BadInput{"number_for_id",
                 with_bravo(R"({"id": 7, )" + kGood + "}"),
                 {"uavs[1]", "id", "string"}},
        BadInput{"missing_id", with_bravo("{" + kGood + "}"), {"uavs[1]", "id", "missing"}},
        BadInput{"empty_id", with_bravo(R"({"id": "", )" + kGood + "}"), {"uavs[1]", "id"}},
        BadInput{"nan_is_not_json",
                 with_bravo(R"({"id": "bravo", "start": [NaN, 100], "waypoints": [[200, 200]]})"),
                 {"JSON"}},
        // 1e999 is valid JSON syntax but overflows a double: an infinite number.
        BadInput{"infinite_number",
                 with_bravo(R"({"id": "bravo", "start": [1e999, 100], "waypoints": [[200, 200]]})"),
                 {"start", "bravo", "finite"}},
        BadInput{"negative_infinite_speed",
                 with_bravo(R"({"id": "bravo", "speed_mps": -1e999, )" + kGood + "}"),
                 {"speed_mps", "bravo", "finite"}},
        BadInput{"start_outside_the_field",
                 with_bravo(R"({"id": "bravo", "start": [600, 100], "waypoints": [[200, 200]]})"),
                 {"start", "bravo", "outside"}},
        BadInput{"start_negative",
                 with_bravo(R"({"id": "bravo", "start": [-0.5, 100], "waypoints": [[200, 200]]})"),
                 {"start", "bravo", "outside"}},
        BadInput{"start_not_a_pair",
                 with_bravo(R"({"id": "bravo", "start": [1, 2, 3], "waypoints": [[200, 200]]})"),
                 {"start", "bravo"}},
        BadInput{"missing_start",
                 with_bravo(R"({"id": "bravo", "waypoints": [[200, 200]]})"),
                 {"start", "bravo", "missing"}},
        BadInput{
            "waypoint_outside",
            with_bravo(
                R"({"id": "bravo", "start": [100, 100], "waypoints": [[200, 200], [200, 501]]})"),
            {"waypoints[1]", "bravo", "outside"}},
        BadInput{"waypoint_outside_a_given_field",
                 with_bravo(R"({"id": "bravo", "start": [100, 100], "waypoints": [[250, 200]]})",
                            R"("field": {"size_m": 240}, )"),
                 {"waypoints[0]", "bravo", "outside"}},
        BadInput{"speed_zero",
                 with_bravo(R"({"id": "bravo", "speed_mps": 0, )" + kGood + "}"),
                 {"speed_mps", "bravo", "positive"}},
        BadInput{"speed_negative",
                 with_bravo(R"({"id": "bravo", "speed_mps": -5, )" + kGood + "}"),
                 {"speed_mps", "bravo", "positive"}},
        BadInput{"common_speed_zero",
                 with_bravo(R"({"id": "bravo", )" + kGood + "}", R"("uav": {"speed_mps": 0}, )"),
                 {"uav.speed_mps", "positive"}},
        BadInput{"turn_rate_zero",
                 with_bravo(R"({"id": "bravo", "max_turn_rate_dps": 0, )" + kGood + "}"),
                 {"max_turn_rate_dps", "bravo", "positive"}},
        BadInput{"common_turn_rate_negative",
                 with_bravo(R"({"id": "bravo", )" + kGood + "}",
                            R"("uav": {"max_turn_rate_dps": -22}, )"),
                 {"uav.max_turn_rate_dps"}},
        BadInput{"field_size_zero",
                 with_bravo(R"({"id": "bravo", )" + kGood + "}", R"("field": {"size_m": 0}, )"),
                 {"field.size_m"}},
        BadInput{"duplicate_ids",
                 with_bravo(R"({"id": "alpha", )" + kGood + "}"),
                 {"duplicate", "alpha"}},
        BadInput{"empty_waypoint_list",
                 with_bravo(R"({"id": "bravo", "start": [100, 100], "waypoints": []})"),
                 {"waypoints", "bravo", "empty"}},
        BadInput{"missing_waypoints",
                 with_bravo(R"({"id": "bravo", "start": [100, 100]})"),
                 {"waypoints", "bravo", "missing"}},
        BadInput{"waypoints_not_a_list",
                 with_bravo(R"({"id": "bravo", "start": [100, 100], "waypoints": 3})"),
                 {"waypoints", "bravo"}},
        BadInput{"missing_uavs", R"({"field": {"size_m": 500}})", {"uavs", "missing"}},
        BadInput{"empty_uavs", R"({"uavs": []})", {"uavs", "empty"}},
        BadInput{"uavs_not_a_list", R"({"uavs": {"id": "a"}})", {"uavs"}},
        BadInput{"top_level_not_an_object", R"([1, 2])", {"object"}},
        BadInput{"truncated_json", R"({"uavs": [)", {"JSON"}},
        BadInput{"empty_text", "", {"JSON"}}),
    [](const testing::TestParamInfo<BadInput>& info) { return std::string(info.param.name); });

TEST(ScenarioToJson, GeneratedScenarioRoundTripsExactly) {
  const GeneratorParams params;
  for (const double size : {500.0, 1000.0}) {
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      const Scenario g = generate_scenario({size, 5.0}, UavSpec{}, 16, seed, params);
      const Scenario back = parse(scenario_to_json(g));
      EXPECT_EQ(back.field.size_m, g.field.size_m);
      EXPECT_EQ(back.field.cell_m, g.field.cell_m);
      ASSERT_EQ(back.uavs.size(), g.uavs.size());
      for (std::size_t i = 0; i < g.uavs.size(); ++i) {
        const UavMission &a = g.uavs[i], &b = back.uavs[i];
        EXPECT_EQ(b.id, a.id);
        EXPECT_EQ(b.start, a.start);  // exactly: points are kept to the millimetre
        EXPECT_EQ(b.waypoints, a.waypoints);
        EXPECT_EQ(b.heading_rad, a.heading_rad);
        EXPECT_EQ(b.spec.speed_mps, a.spec.speed_mps);
        EXPECT_NEAR(b.spec.max_turn_rate_rad_s, a.spec.max_turn_rate_rad_s, 1e-15);
      }
    }
  }
}

TEST(ScenarioToJson, HandScenarioRoundTrips) {
  const Scenario s = parse(R"({"field": {"size_m": 800, "cell_m": 10},
      "uavs": [{"id": "a", "start": [100.125, 250], "heading_deg": 45, "waypoints": [[400, 250]]},
               {"id": "b", "start": [1, 2], "speed_mps": 9, "max_turn_rate_dps": 30,
                "waypoints": [[3, 4], [5, 6]]}]})");
  const Scenario back = parse(scenario_to_json(s));
  EXPECT_EQ(back.field.size_m, 800.0);
  EXPECT_EQ(back.field.cell_m, 10.0);
  ASSERT_EQ(back.uavs.size(), 2u);
  EXPECT_EQ(back.uavs[0].start, (Vec2{100.125, 250}));
  ASSERT_TRUE(back.uavs[0].heading_rad.has_value());
  EXPECT_NEAR(*back.uavs[0].heading_rad, 0.25 * kPi, 1e-12);
  EXPECT_FALSE(back.uavs[1].heading_rad.has_value());
  EXPECT_EQ(back.uavs[1].spec.speed_mps, 9.0);
  EXPECT_NEAR(back.uavs[1].spec.max_turn_rate_rad_s, deg_to_rad(30.0), 1e-12);
  EXPECT_EQ(back.uavs[0].spec.speed_mps, 5.0);
  EXPECT_EQ(back.uavs[1].waypoints, (std::vector<Vec2>{{3, 4}, {5, 6}}));
}

TEST(ScenarioToJson, WritesTheDocumentedFormat) {
  const Scenario g = generate_scenario({500.0, 5.0}, UavSpec{}, 2, 1, GeneratorParams{});
  const auto doc = nlohmann::json::parse(scenario_to_json(g));
  EXPECT_EQ(doc["field"]["size_m"], 500.0);
  EXPECT_TRUE(doc["uavs"].is_array());
  EXPECT_EQ(doc["uavs"].size(), 2u);
  EXPECT_EQ(doc["uavs"][0]["id"], "u0");
  EXPECT_EQ(doc["uavs"][0]["waypoints"].size(), 4u);
}

TEST(LoadScenario, MissingFileAndFolderAreInputErrors) {
  EXPECT_THROW((void)load_scenario("/nonexistent/dir/s.json", WorldDefaults{}), InputError);
  EXPECT_THROW((void)read_text_file("/"), InputError);
}

}  // namespace
}  // namespace uavca
