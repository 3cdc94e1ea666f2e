// Every bad input of SPEC 8 through the real binary: exit status 2, a message on stderr that
// names the field (and the UAV), nothing on stdout and no output file written.
#include "e2e/cli.hpp"

namespace uavca::e2e {
namespace {

struct BadScenario {
  const char* name;
  std::string text;
  std::vector<std::string> must_name;
};

// Without this, gtest prints the value's bytes, padding and string buffers included, which
// reads uninitialised memory (valgrind's memcheck reports it).
void PrintTo(const BadScenario& b, std::ostream* os) { *os << b.name; }

// A valid first UAV "alpha" and a second UAV "bravo" written by each case.
std::string bravo(const std::string& uav, const std::string& top = "") {
  return "{" + top + R"("uavs":[{"id":"alpha","start":[10,10],"waypoints":[[20,20]]},)" + uav +
         "]}";
}
const std::string kOk = R"("start":[100,100],"waypoints":[[200,200]])";

class BadScenarioFile : public CliTest, public testing::WithParamInterface<BadScenario> {};

TEST_P(BadScenarioFile, ExitsTwoNamingTheFieldAndWritesNothing) {
  const BadScenario& b = GetParam();
  const std::string f = write("bad.json", b.text);
  const std::string trace = path("out.json");
  for (const std::string& args :
       {"simulate " + quoted(f) + " --planner none --json --trace " + quoted(trace),
        "simulate " + quoted(f) + " --planner astar-conservative --json",
        "detect " + quoted(f) + " --json"}) {
    const CliResult r = run(args);
    EXPECT_TRUE(r.exited) << args;
    EXPECT_EQ(r.status, 2) << args << "\nstderr: " << r.err;
    EXPECT_TRUE(r.out.empty()) << args << "\nstdout: " << r.out;
    for (const auto& s : b.must_name) {
      EXPECT_NE(r.err.find(s), std::string::npos) << "'" << s << "' in stderr: " << r.err;
    }
  }
  EXPECT_FALSE(fs::exists(trace));
  EXPECT_EQ(files(), std::vector<std::string>{"bad.json"});  // no temporary left either
}

INSTANTIATE_TEST_SUITE_P(
    Spec8, BadScenarioFile,
    testing::Values(
        BadScenario{"unknown_top_level_key",
                    bravo(R"({"id":"bravo",)" + kOk + "}", R"("extra":1,)"),
                    {"extra"}},
        BadScenario{"unknown_key_in_field",
                    bravo(R"({"id":"bravo",)" + kOk + "}", R"("field":{"size":500},)"),
                    {"field.size"}},
        BadScenario{"unknown_key_in_uav",
                    bravo(R"({"id":"bravo","colour":"red",)" + kOk + "}"),
                    {"colour", "bravo"}},
        BadScenario{"string_for_a_number",
                    bravo(R"({"id":"bravo","speed_mps":"5",)" + kOk + "}"),
                    {"speed_mps", "bravo"}},
        BadScenario{"number_for_id", bravo(R"({"id":2,)" + kOk + "}"), {"uavs[1]", "id"}},
        BadScenario{
            "nan", bravo(R"({"id":"bravo","start":[NaN,100],"waypoints":[[200,200]]})"), {"JSON"}},
        BadScenario{"infinite",
                    bravo(R"({"id":"bravo","start":[1e999,100],"waypoints":[[200,200]]})"),
                    {"start", "bravo"}},
        BadScenario{"start_outside",
                    bravo(R"({"id":"bravo","start":[100,501],"waypoints":[[200,200]]})"),
                    {"start", "bravo"}},
        BadScenario{"waypoint_outside",
                    bravo(R"({"id":"bravo","start":[100,100],"waypoints":[[200,200],[-1,3]]})"),
                    {"waypoints[1]", "bravo"}},
        BadScenario{"speed_zero",
                    bravo(R"({"id":"bravo","speed_mps":0,)" + kOk + "}"),
                    {"speed_mps", "bravo"}},
        BadScenario{"speed_negative",
                    bravo(R"({"id":"bravo","speed_mps":-1,)" + kOk + "}"),
                    {"speed_mps", "bravo"}},
        BadScenario{"turn_rate_zero",
                    bravo(R"({"id":"bravo","max_turn_rate_dps":0,)" + kOk + "}"),
                    {"max_turn_rate_dps", "bravo"}},
        BadScenario{"turn_rate_negative",
                    bravo(R"({"id":"bravo",)" + kOk + "}", R"("uav":{"max_turn_rate_dps":-3},)"),
                    {"uav.max_turn_rate_dps"}},
        BadScenario{
            "duplicate_ids", bravo(R"({"id":"alpha",)" + kOk + "}"), {"duplicate", "alpha"}},
        BadScenario{"empty_waypoints",
                    bravo(R"({"id":"bravo","start":[100,100],"waypoints":[]})"),
                    {"waypoints", "bravo"}},
        BadScenario{"missing_uavs", R"({"field":{"size_m":500}})", {"uavs"}},
        BadScenario{"empty_uavs", R"({"uavs":[]})", {"uavs"}},
        BadScenario{"not_json", "this is not json", {"JSON"}}),
    [](const testing::TestParamInfo<BadScenario>& info) { return std::string(info.param.name); });

class BadUsage : public CliTest {
 protected:
  void expect_usage_error(const std::string& args, const std::string& must_name = "") {
    const CliResult r = run(args);
    EXPECT_TRUE(r.exited) << args;
    EXPECT_EQ(r.status, 2) << args << "\nstderr: " << r.err << "\nstdout: " << r.out;
    EXPECT_FALSE(r.err.empty()) << args;
    if (!must_name.empty()) {
      EXPECT_NE(r.err.find(must_name), std::string::npos) << args << "\nstderr: " << r.err;
    }
  }
};

TEST_F(BadUsage, SimulateArgumentsExitTwoAndWriteNoTrace) {
  const std::string f = write("head_on.json", kHeadOn);
  const std::string trace = path("out.json");
  const std::string base = "simulate " + quoted(f) + " --json --trace " + quoted(trace);
  expect_usage_error(base + " --planner astar", "astar");
  expect_usage_error(base + " --planner none --set no_such_key=1", "no_such_key");
  expect_usage_error(base + " --planner none --set lookahead_s=-1", "lookahead_s");
  expect_usage_error(base + " --planner none --set lookahead_s=abc", "lookahead_s");
  expect_usage_error(base + " --planner none --set tick_s=nan", "tick_s");
  expect_usage_error(base + " --planner none --set lookahead_s", "lookahead_s");
  expect_usage_error(base + " --planner none --set crash_rule=sphere", "crash_rule");
  expect_usage_error(base + " --planner astar-conservative --set alpha=-1", "alpha");
  expect_usage_error(base + " --planner astar-conservative --set node_budget=1.5", "node_budget");
  expect_usage_error(base + " --planner astar-aggressive --set alpha=3", "alpha");
  expect_usage_error(base + " --planner none --set alpha=3", "alpha");
  // A bare A* key is an alias of its astar. name: both, with two values, is refused.
  expect_usage_error(base + " --planner astar-conservative --set alpha=3 --set astar.alpha=4",
                     "--set alpha=3 and --set astar.alpha=4 set the same parameter (astar.alpha)");
  expect_usage_error(base + " --planner none --preset nosuch", "nosuch");
  // The comparison planners' parameters are checked the same way.
  expect_usage_error(base + " --planner milp --set milp.horizon_s=-1", "milp.horizon_s");
  expect_usage_error(base + " --planner milp --set milp.cooperative=maybe", "milp.cooperative");
  expect_usage_error(base + " --planner dsas --set dsas.max_turn_deg=180", "dsas.max_turn_deg");
  expect_usage_error(base + " --planner apf --set apf.influence_m=0", "apf.influence_m");
  expect_usage_error(base + " --planner apf --set dsas.min_leg_m=20", "dsas.min_leg_m");
  expect_usage_error(base + " --planner astar-adaptive --set adaptive.density_threshold_per_km2=-8",
                     "adaptive.density_threshold_per_km2");
  expect_usage_error(base + " --planner none --no-such-flag");
  EXPECT_FALSE(fs::exists(trace));
  EXPECT_EQ(files(), std::vector<std::string>{"head_on.json"});
}

TEST_F(BadUsage, MissingFilesAndFolders) {
  expect_usage_error("simulate " + quoted(path("nope.json")) + " --planner none", "nope.json");
  expect_usage_error("detect " + quoted(path("nope.json")), "nope.json");
  expect_usage_error("simulate " + quoted(dir_.string()) + " --planner none");  // a folder
  const std::string f = write("head_on.json", kHeadOn);
  expect_usage_error("simulate " + quoted(f) + " --planner none --trace " +
                     quoted(path("no/such/dir/t.json")));
  expect_usage_error("generate --uavs 4 --field 500 -o " + quoted(path("no/such/dir/s.json")));
  EXPECT_EQ(files(), std::vector<std::string>{"head_on.json"});
}

TEST_F(BadUsage, CommandLineShape) {
  expect_usage_error("");                   // no subcommand
  expect_usage_error("fly");                // unknown subcommand
  expect_usage_error("simulate");           // no file
  expect_usage_error("planners --bogus");   // unknown flag
  expect_usage_error("detect --json");      // no file
  expect_usage_error("generate --uavs 4");  // no -o
}

TEST_F(BadUsage, GenerateArgumentsExitTwoAndWriteNothing) {
  const std::string out = quoted(path("s.json"));
  expect_usage_error("generate --uavs 0 --field 500 -o " + out);
  expect_usage_error("generate --uavs four --field 500 -o " + out);
  expect_usage_error("generate --uavs 4 --field -5 -o " + out);
  expect_usage_error("generate --uavs 4 --field 500 --seed abc -o " + out);
  expect_usage_error("generate --uavs 4 --field 500 --set leg_m=0 -o " + out, "leg_m");
  expect_usage_error("generate --uavs 4 --field 500 --set alpha=1 -o " + out, "alpha");
  expect_usage_error("generate --uavs 4 --field 500 --density 64 -o " + out, "--density");
  expect_usage_error("generate --uavs 4 --density 0 -o " + out, "--density");
  EXPECT_TRUE(files().empty());
}

// Inputs that would allocate or loop until the machine dies are refused before anything is
// allocated, with the limit and how to raise it (core/limits.hpp).
TEST_F(BadUsage, InputsThatWouldExhaustTheMachineAreRefusedUpFront) {
  const std::string s = write("s.json", kHeadOn);
  const std::string huge = write("huge.json", R"({"field":{"size_m":1e9},"uavs":[)"
                                              R"({"id":"a","start":[1,1],"waypoints":[[9,9]]}]})");
  struct Case {
    std::string args;
    std::string names;
  };
  const Case cases[] = {
      {"generate --uavs 1000000 --field 500 -o " + quoted(path("g.json")),
       "1000000 is over the limit of 100000 (uavs; raise it with UAVCA_LIMITS=uavs=1000000)"},
      {"generate --uavs 4 --field 1e9 -o " + quoted(path("g.json")), "UAVCA_LIMITS=field_m="},
      {"simulate " + quoted(s) + " --set cell_m=1e-6 --trace " + quoted(path("t.json")),
       "cells_per_side; the grid planners key a cell in 16 bits"},
      {"simulate " + quoted(s) + " --set max_time_s=1e7 --trace " + quoted(path("t.json")),
       "UAVCA_LIMITS=time_s="},
      {"simulate " + quoted(s) + " --set tick_s=0.001 --set max_time_s=1e6", "UAVCA_LIMITS=ticks="},
      {"simulate " + quoted(huge) + " --trace " + quoted(path("t.json")), "huge.json: field size"},
      {"detect " + quoted(huge), "UAVCA_LIMITS=field_m="},
      {"study --uavs 1000000 --scenarios 1 --out " + quoted(path("study")),
       "UAVCA_LIMITS=uavs=1000000"},
      {"study --scenarios 100000000 --out " + quoted(path("study")), "UAVCA_LIMITS=runs="},
      {"study --fields 1e9 --out " + quoted(path("study")), "UAVCA_LIMITS=field_m="},
  };
  for (const auto& c : cases) expect_usage_error(c.args, c.names);
  EXPECT_EQ(files(), (std::vector<std::string>{"huge.json", "s.json"}));

  // $UAVCA_LIMITS lowers and raises them; a malformed one is named.
  const CliResult lowered = run_with_env("UAVCA_LIMITS=uavs=1 ", "simulate " + quoted(s));
  EXPECT_EQ(lowered.status, 2);
  EXPECT_NE(lowered.err.find("2 is over the limit of 1"), std::string::npos) << lowered.err;
  const CliResult raised =
      run_with_env("UAVCA_LIMITS=time_s=2e7 ", "simulate " + quoted(s) + " --set max_time_s=1e7");
  EXPECT_EQ(raised.status, 0) << raised.err;
  const CliResult bad = run_with_env("UAVCA_LIMITS=uavs ", "simulate " + quoted(s));
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("UAVCA_LIMITS"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace uavca::e2e
