// The command-line contract (SPEC 8) through the real binary: generate, planners, trace,
// determinism, help.
#include "e2e/cli.hpp"

namespace uavca::e2e {
namespace {

class Cli : public CliTest {};

// The metrics without the timings (plan_time_ms_*), which may differ from run to run.
nlohmann::json without_timings(nlohmann::json m) {
  for (auto it = m.begin(); it != m.end();) {
    if (it.key().rfind("plan_time_ms_", 0) == 0)
      it = m.erase(it);
    else
      ++it;
  }
  return m;
}

TEST_F(Cli, GenerateIsDeterministicAndNested) {
  const std::string a = path("a.json"), b = path("b.json"), big = path("big.json");
  ASSERT_EQ(run("generate --uavs 4 --field 500 --seed 3 -o " + quoted(a)).status, 0);
  ASSERT_EQ(run("generate --uavs 4 --field 500 --seed 3 -o " + quoted(b)).status, 0);
  ASSERT_EQ(run("generate --uavs 16 --field 500 --seed 3 -o " + quoted(big)).status, 0);
  const std::string text_a = read_all(a);
  ASSERT_FALSE(text_a.empty());
  EXPECT_EQ(text_a, read_all(b));  // byte for byte
  const auto ja = nlohmann::json::parse(text_a);
  const auto jbig = nlohmann::json::parse(read_all(big));
  ASSERT_EQ(ja["uavs"].size(), 4u);
  ASSERT_EQ(jbig["uavs"].size(), 16u);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(ja["uavs"][i], jbig["uavs"][i]) << i;
  EXPECT_EQ(ja["field"]["size_m"], 500.0);
  // Another seed is another scenario.
  const std::string c = path("c.json");
  ASSERT_EQ(run("generate --uavs 4 --field 500 --seed 4 -o " + quoted(c)).status, 0);
  EXPECT_NE(read_all(c), text_a);
}

TEST_F(Cli, GeneratedFileIsAScenarioTheSimulatorReads) {
  const std::string f = path("s.json");
  ASSERT_EQ(run("generate --uavs 8 --field 1000 --seed 5 -o " + quoted(f)).status, 0);
  const auto m = run_json("simulate " + quoted(f) + " --planner none --json");
  EXPECT_EQ(m["uavs_total"], 8);
  const auto d = run_json("detect " + quoted(f) + " --json");
  EXPECT_EQ(d["pairs"], 28);
}

TEST_F(Cli, GenerateSizesALargeAirspaceByItsDensity) {
  const std::string out = path("air.json");
  const CliResult r =
      run("generate --preset airspace --uavs 400 --density 64 --seed 2 -o " + quoted(out));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto s = nlohmann::json::parse(read_all(out));
  // 400 UAVs at the thesis's 64 per km2 (16 in 500 m): a side of 2.5 km.
  EXPECT_EQ(s["field"]["size_m"], 2500.0);
  EXPECT_EQ(s["uavs"].size(), 400u);
}

TEST_F(Cli, PlannersListsTheNamesAndParameters) {
  const CliResult r = run("planners");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* s : {"none", "astar-conservative", "astar-aggressive", "alpha", "beta",
                        "aggressive_k", "node_budget"}) {
    EXPECT_NE(r.out.find(s), std::string::npos) << s << " in:\n" << r.out;
  }
  const auto j = run_json("planners --json");
  ASSERT_TRUE(j.is_array());
  ASSERT_GE(j.size(), 3u);
  EXPECT_EQ(j[0]["name"], "none");
  EXPECT_EQ(j[1]["name"], "astar-conservative");
  EXPECT_EQ(j[2]["name"], "astar-aggressive");
}

TEST_F(Cli, SimulateJsonHasEverySpec8Key) {
  const std::string f = write("head_on.json", kHeadOn);
  const auto m = run_json("simulate " + quoted(f) + " --planner astar-conservative --json");
  for (const char* key : {"crashes", "crashed_uavs", "conflicts", "survival_rate",
                          "deviation_ratio_mean", "min_separation_m", "missions_completed",
                          "planner_calls", "plan_time_ms_p50", "plan_time_ms_p99", "fallbacks"}) {
    EXPECT_TRUE(m.contains(key)) << key;
  }
  EXPECT_EQ(m["crash_rule"], "distance");
}

TEST_F(Cli, SimulateWithoutJsonPrintsATable) {
  const std::string f = write("miss.json", kMiss20);
  const CliResult r = run("simulate " + quoted(f) + " --planner none");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("conflicts"), std::string::npos);
  EXPECT_NE(r.out.find("crash rule"), std::string::npos);
}

TEST_F(Cli, SeveralPlannersSideBySide) {
  const std::string f = write("head_on.json", kHeadOn);
  const auto j = run_json("simulate " + quoted(f) + " --planner none,astar-conservative --json");
  ASSERT_TRUE(j.is_array());
  ASSERT_EQ(j.size(), 2u);
  EXPECT_EQ(j[0]["planner"], "none");
  EXPECT_EQ(j[1]["planner"], "astar-conservative");
  EXPECT_GE(j[0]["crashes"].get<int>(), 1);
  EXPECT_EQ(j[1]["crashes"], 0);
}

TEST_F(Cli, TraceWritesTheDocumentedFormat) {
  const std::string f = write("head_on.json", kHeadOn);
  const std::string out = path("trace.json");
  const CliResult r =
      run("simulate " + quoted(f) + " --planner astar-conservative --json --trace " + quoted(out));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto t = nlohmann::json::parse(read_all(out));
  EXPECT_EQ(t["format"], "uavca-trace");
  EXPECT_EQ(t["version"], 2);
  ASSERT_EQ(t["uavs"].size(), 2u);
  for (const auto& u : t["uavs"]) {
    const auto& s = u["samples"];
    ASSERT_TRUE(s.contains("t"));
    const std::size_t n = s["t"].size();
    EXPECT_GT(n, 100u);
    for (const char* col : {"x", "y", "heading_deg", "phase"}) EXPECT_EQ(s[col].size(), n) << col;
  }
  // The trace's metrics are the printed ones.
  EXPECT_EQ(without_timings(t["metrics"]), without_timings(nlohmann::json::parse(r.out)));
  // The closest approach at the samples: between ticks they can only come closer.
  const auto& ca = t["closest_approach"];
  ASSERT_TRUE(ca.is_object()) << ca;
  EXPECT_EQ(ca["uav_a"], t["uavs"][0]["id"]);
  EXPECT_EQ(ca["uav_b"], t["uavs"][1]["id"]);
  EXPECT_GE(ca["distance_m"].get<double>(),
            t["metrics"]["min_separation_m"].get<double>() - 0.0015);
  EXPECT_EQ(files(), (std::vector<std::string>{"head_on.json", "trace.json"}));  // no leftovers
}

TEST_F(Cli, SimulateTwiceGivesIdenticalOutputButTheTimings) {
  const std::string f = path("s.json");
  ASSERT_EQ(run("generate --uavs 16 --field 500 --seed 2 -o " + quoted(f)).status, 0);
  for (const char* planner : {"none", "astar-conservative", "astar-aggressive"}) {
    const std::string args = "simulate " + quoted(f) + " --planner " + planner + " --json";
    const auto a = run_json(args);
    const auto b = run_json(args);
    EXPECT_EQ(without_timings(a), without_timings(b)) << planner;
    EXPECT_TRUE(a.contains("plan_time_ms_p50"));
  }
}

TEST_F(Cli, SetChangesAParameter) {
  const std::string f = write("miss.json", kMiss20);
  // With a 25 m crash distance the 20 m miss is a crash.
  const auto m =
      run_json("simulate " + quoted(f) + " --planner none --json --set crash_distance_m=25");
  EXPECT_GE(m["crashes"].get<int>(), 1);
  const auto c = run_json("simulate " + quoted(f) + " --planner none --json --set crash_rule=cell");
  EXPECT_EQ(c["crash_rule"], "cell");
  // A planner's own parameter is accepted for that planner.
  const auto a =
      run_json("simulate " + quoted(f) +
               " --planner astar-conservative --json --set alpha=4 --set node_budget=100");
  EXPECT_EQ(a["planner"], "astar-conservative");
}

TEST_F(Cli, HelpAndVersionExitZero) {
  for (const char* args : {"--help", "simulate --help", "generate --help", "detect --help",
                           "planners --help", "--version"}) {
    const CliResult r = run(args);
    EXPECT_TRUE(r.exited) << args;
    EXPECT_EQ(r.status, 0) << args;
    EXPECT_FALSE(r.out.empty()) << args;
  }
  EXPECT_NE(run("--help").out.find("simulate"), std::string::npos);
}

}  // namespace
}  // namespace uavca::e2e

namespace uavca::e2e {
namespace {

class MdpSolve : public CliTest {};

// `uavca mdp-solve` writes the policy the `mdp` planner reads: the same bytes every time, into
// the cache folder or -o; a bad parameter writes nothing and exits 2.
TEST_F(MdpSolve, WritesTheSamePolicyEveryTimeAndTheCacheTheSimulatorReads) {
  const std::string cache = "UAVCA_CACHE_DIR=" + quoted(path("cache")) + " ";
  const CliResult a = run("mdp-solve -o " + quoted(path("a.policy")));
  ASSERT_EQ(a.status, 0) << a.err;
  const CliResult b = run("mdp-solve -o " + quoted(path("b.policy")));
  ASSERT_EQ(b.status, 0) << b.err;
  EXPECT_FALSE(read_all(path("a.policy")).empty());
  EXPECT_EQ(read_all(path("a.policy")), read_all(path("b.policy")));

  // Into the cache, where a run then finds it (and solves nothing).
  const CliResult cached = run_with_env(cache, "mdp-solve");
  ASSERT_EQ(cached.status, 0) << cached.err;
  ASSERT_TRUE(fs::exists(path("cache")));
  std::vector<fs::path> policies;
  for (const auto& e : fs::directory_iterator(path("cache"))) policies.push_back(e.path());
  ASSERT_EQ(policies.size(), 1u);
  EXPECT_EQ(read_all(policies.front()), read_all(path("a.policy")));
  const auto written = fs::last_write_time(policies.front());
  const std::string s = write("s.json", kHeadOn);
  const CliResult sim = run_with_env(cache, "simulate " + quoted(s) + " --planner mdp --json");
  ASSERT_EQ(sim.status, 0) << sim.err;
  EXPECT_EQ(nlohmann::json::parse(sim.out)["crashes"], 0);
  EXPECT_EQ(fs::last_write_time(policies.front()), written);
}

TEST_F(MdpSolve, BadParameterIsStatusTwoAndWritesNothing) {
  for (const std::string set : {"mdp.discount=7", "mdp.nonsense=1", "lookahead_s=3"}) {
    const CliResult r = run("mdp-solve -o " + quoted(path("p.policy")) + " --set " + set);
    EXPECT_EQ(r.status, 2) << set;
    EXPECT_NE(r.err.find(set.substr(0, set.find('='))), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(path("p.policy"))) << set;
  }
  const CliResult r = run("mdp-solve -o " + quoted(path("no/such/folder/p.policy")));
  EXPECT_EQ(r.status, 2);
}

}  // namespace
}  // namespace uavca::e2e

namespace uavca::e2e {
namespace {

class CourseFiles : public CliTest {};

// A test bed course (two planes head-on, 300 m apart on a line across a 500 m field) flies like
// the same scenario written as JSON; a malformed one exits 2 naming its line.
constexpr const char* kHeadOnCourse =
    "# AU_UAV_ROS course\n"
    "#\tField size: 500 m\n"
    "#\tNorth-west corner: (32.606573, -85.490356)\n"
    "\n"
    "0 32.604319 -85.489289 30\n"  // about (100, 250) m
    "1 32.604319 -85.486080 30\n"  // about (400, 250) m
    "0 32.604319 -85.486080 30\n"
    "1 32.604319 -85.489289 30\n";

TEST_F(CourseFiles, SimulateReadsACourseFile) {
  const std::string course = write("head_on.course", kHeadOnCourse);
  const auto none = run_json("simulate " + quoted(course) + " --planner none --json");
  EXPECT_EQ(none["uavs_total"], 2);
  EXPECT_GE(none["crashes"].get<int>(), 1);
  const auto avoided = run_json("simulate " + quoted(course) + " --planner cooperative --json");
  EXPECT_EQ(avoided["crashes"], 0);
  EXPECT_EQ(avoided["missions_completed"], 2);
}

TEST_F(CourseFiles, MalformedCourseExitsTwoNamingTheLine) {
  const std::string course = write("bad.course", "# c\n0 32.6 -85.49 30\n1 32.6 -85.49\n");
  const CliResult r =
      run("simulate " + quoted(course) + " --planner none --trace " + quoted(path("t.json")));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("bad.course:3: expected 4 fields"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("t.json")));
}

}  // namespace
}  // namespace uavca::e2e

namespace uavca::e2e {
namespace {

class AuburnScore : public CliTest {};

TEST_F(AuburnScore, SimulateWithScorePrintsTheEvaluatorsSheet) {
  const std::string course = write("head_on.course", kHeadOnCourse);
  const CliResult r =
      run("simulate " + quoted(course) + " --preset auburn --planner none,sipp --score");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("crash rule: sampled"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("score sheet (AU_UAV_ROS evaluator), planner none"), std::string::npos);
  EXPECT_NE(r.out.find("score sheet (AU_UAV_ROS evaluator), planner sipp"), std::string::npos);
  EXPECT_NE(r.out.find("time_of_death_s"), std::string::npos);
  const auto j =
      run_json("simulate " + quoted(course) + " --preset auburn --planner sipp --score --json");
  const auto& s = j["score"];
  EXPECT_EQ(s["planes"].size(), 2u);
  EXPECT_EQ(s["score"].get<int>(),
            5 * s["waypoints_achieved"].get<int>() - s["conflicts"].get<int>());
  EXPECT_EQ(s["collisions"], j["crashes"]);
  EXPECT_EQ(j["crashes"], 0) << "sipp passes the head-on course";
}

}  // namespace
}  // namespace uavca::e2e

namespace uavca::e2e {
namespace {

class MissionFiles : public CliTest {};

TEST_F(MissionFiles, ExportThenImportIsTheSameScenarioToTheMillimetre) {
  const std::string s = write("s.json", kCrossing90);
  fs::create_directories(path("missions"));
  const CliResult e =
      run("export " + quoted(s) + " --origin 32.6,-85.49 -o " + quoted(path("missions")));
  ASSERT_EQ(e.status, 0) << e.err;
  EXPECT_EQ(read_all(path("missions/a.waypoints")).rfind("QGC WPL 110\n", 0), 0u);
  const CliResult i = run("import " + quoted(path("missions/a.waypoints")) + " " +
                          quoted(path("missions/b.waypoints")) +
                          " --origin 32.6,-85.49 --field 500 -o " + quoted(path("back.json")));
  ASSERT_EQ(i.status, 0) << i.err;
  const auto a = nlohmann::json::parse(kCrossing90);
  const auto b = nlohmann::json::parse(read_all(path("back.json")));
  ASSERT_EQ(b["uavs"].size(), 2u);
  for (std::size_t u = 0; u < 2; ++u) {
    EXPECT_EQ(b["uavs"][u]["id"], a["uavs"][u]["id"]);
    for (int k = 0; k < 2; ++k) {
      EXPECT_NEAR(b["uavs"][u]["start"][k].get<double>(), a["uavs"][u]["start"][k].get<double>(),
                  2e-3);
      EXPECT_NEAR(b["uavs"][u]["waypoints"][0][k].get<double>(),
                  a["uavs"][u]["waypoints"][0][k].get<double>(), 2e-3);
    }
  }
}

TEST_F(MissionFiles, KmlOfARunsTrace) {
  const std::string s = write("s.json", kHeadOn);
  ASSERT_EQ(
      run("simulate " + quoted(s) + " --planner none --trace " + quoted(path("t.json"))).status, 0);
  const CliResult k = run("export " + quoted(path("t.json")) +
                          " --format kml --origin 32.6,-85.49 -o " + quoted(path("t.kml")));
  ASSERT_EQ(k.status, 0) << k.err;
  const std::string kml = read_all(path("t.kml"));
  EXPECT_EQ(kml.rfind("<?xml", 0), 0u);
  EXPECT_NE(kml.find("<name>crash a / b</name>"), std::string::npos);
  const CliResult bad =
      run("export " + quoted(s) + " --format kml --origin 32.6,-85.49 -o " + quoted(path("s.kml")));
  EXPECT_EQ(bad.status, 2);
  EXPECT_FALSE(fs::exists(path("s.kml")));
}

// A trace exported as missions is the avoidance as flown: loaded back and flown by autopilots
// that avoid nothing (`none`), the head-on pair that crashes on its own missions passes apart.
TEST_F(MissionFiles, ATracesFlownTracksAsMissionsKeepTheAvoidance) {
  const std::string s = write("s.json", kHeadOn);
  ASSERT_EQ(
      run("simulate " + quoted(s) + " --planner orca --trace " + quoted(path("t.json"))).status, 0);
  fs::create_directories(path("flown"));
  const CliResult e =
      run("export " + quoted(path("t.json")) + " --origin 32.6,-85.49 -o " + quoted(path("flown")));
  ASSERT_EQ(e.status, 0) << e.err;
  const std::string a = read_all(path("flown/a.waypoints"));
  EXPECT_EQ(a.rfind("QGC WPL 110\n", 0), 0u);
  // The dodge needs turning points beyond the one straight leg of the scenario.
  EXPECT_GT(std::count(a.begin(), a.end(), '\n'), 3);
  const CliResult i =
      run("import " + quoted(path("flown/a.waypoints")) + " " + quoted(path("flown/b.waypoints")) +
          " --origin 32.6,-85.49 --field 500 -o " + quoted(path("back.json")));
  ASSERT_EQ(i.status, 0) << i.err;
  const auto flown = nlohmann::json::parse(
      run("simulate " + quoted(path("back.json")) + " --planner none --json").out);
  const auto original =
      nlohmann::json::parse(run("simulate " + quoted(s) + " --planner none --json").out);
  EXPECT_EQ(original["crashes"], 1);
  EXPECT_EQ(flown["crashes"], 0);
  EXPECT_GT(flown["min_separation_m"].get<double>(), 20.0);
}

// A folder that is not there is made, parents and all, as `mkdir -p` would.
TEST_F(MissionFiles, ExportMakesItsFolderWithItsParents) {
  const std::string s = write("s.json", kCrossing90);
  const CliResult e =
      run("export " + quoted(s) + " --origin 32.6,-85.49 -o " + quoted(path("deep/er/missions")));
  ASSERT_EQ(e.status, 0) << e.err;
  EXPECT_EQ(read_all(path("deep/er/missions/a.waypoints")).rfind("QGC WPL 110\n", 0), 0u);
  EXPECT_TRUE(fs::exists(path("deep/er/missions/b.waypoints")));
}

TEST_F(MissionFiles, BadOriginFolderOrFileIsStatusTwoAndWritesNothing) {
  const std::string s = write("s.json", kCrossing90);
  fs::create_directories(path("m"));
  EXPECT_EQ(run("export " + quoted(s) + " --origin 95,-85 -o " + quoted(path("m"))).status, 2);
  EXPECT_EQ(run("export " + quoted(s) + " --origin 32.6 -o " + quoted(path("m"))).status, 2);
  const std::string a_file = write("a-file", "not a folder\n");
  const CliResult into_file =
      run("export " + quoted(s) + " --origin 32.6,-85.49 -o " + quoted(a_file));
  EXPECT_EQ(into_file.status, 2);
  EXPECT_NE(into_file.err.find("it is a file, not a folder"), std::string::npos) << into_file.err;
  EXPECT_EQ(read_all(a_file), "not a folder\n");
  EXPECT_TRUE(fs::is_empty(path("m")));
  const std::string bad = write("bad.waypoints", "QGC WPL 110\n0\t1\t0\n");
  const CliResult r =
      run("import " + quoted(bad) + " --origin 32.6,-85.49 -o " + quoted(path("x.json")));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("bad.waypoints:2:"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("x.json")));
}

}  // namespace
}  // namespace uavca::e2e
