// What a new user meets on a first afternoon (issue 20): no silent override, no broken promise.
// Each case is a command a user would type, checked through the real binary.
#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "e2e/cli.hpp"

namespace uavca::e2e {
namespace {

class FirstAfternoon : public CliTest {};

double mean_speed_mps(const nlohmann::json& trace) {
  double sum = 0.0;
  for (const auto& u : trace["uavs"]) sum += u["speed_mps"].get<double>();
  return sum / double(trace["uavs"].size());
}

// The speed the UAVs flew at, from the metrics alone: each one that finished flew its distance
// in its completion time at a constant speed. The lowest and the highest of them.
std::pair<double, double> flown_speeds_mps(const nlohmann::json& metrics) {
  double lo = 1e9, hi = 0.0;
  for (const auto& u : metrics["uavs"]) {
    if (u["completion_time_s"].is_null()) continue;
    const double v = u["distance_flown_m"].get<double>() / u["completion_time_s"].get<double>();
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  return {lo, hi};
}

// A generated file states its field and its UAVs; an explicit --set wins over it, a preset does
// not, and the trace records what was flown either way (issue 20, point 1).
TEST_F(FirstAfternoon, AnExplicitSetWinsOverTheFileAndTheTraceSaysWhatWasFlown) {
  const std::string s = path("s.json");
  ASSERT_EQ(run("generate --uavs 4 --field 500 --seed 3 -o " + quoted(s)).status, 0);
  const std::string plain = path("plain.json"), fast = path("fast.json"), auburn = path("a.json");
  ASSERT_EQ(run("simulate " + quoted(s) + " --planner none --trace " + quoted(plain)).status, 0);
  ASSERT_EQ(
      run("simulate " + quoted(s) + " --planner none --set speed_mps=10 --trace " + quoted(fast))
          .status,
      0);
  const auto p = nlohmann::json::parse(read_all(plain));
  const auto f = nlohmann::json::parse(read_all(fast));
  EXPECT_EQ(mean_speed_mps(p), 5.0);
  EXPECT_EQ(mean_speed_mps(f), 10.0);
  EXPECT_EQ(f["params"]["speed_mps"], "10");
  // The --set was flown, not only recorded (a tick's worth of slack: 0.1 s of a 20 s flight).
  EXPECT_NEAR(flown_speeds_mps(f["metrics"]).first, 10.0, 0.1);
  EXPECT_NEAR(flown_speeds_mps(f["metrics"]).second, 10.0, 0.1);
  EXPECT_NEAR(flown_speeds_mps(p["metrics"]).first, 5.0, 0.05);

  // The auburn preset's 11.176 m/s does not override the file's 5 m/s, and says so.
  const CliResult a =
      run("simulate " + quoted(s) + " --planner none --preset auburn --trace " + quoted(auburn));
  ASSERT_EQ(a.status, 0) << a.err;
  const auto t = nlohmann::json::parse(read_all(auburn));
  EXPECT_EQ(mean_speed_mps(t), 5.0);
  // The test bed's own update steps longitude as at its 11.176 m/s whatever the plane's speed
  // (testbed_literal_step, bug for bug): flown, so said too.
  EXPECT_NE(a.err.find("testbed_literal_step"), std::string::npos) << a.err;
  EXPECT_EQ(t["params"]["speed_mps"], "5") << "the trace records what was flown";
  EXPECT_NE(a.err.find("speed_mps 5 (preset auburn: 11.176)"), std::string::npos) << a.err;
  EXPECT_NE(a.err.find("--set"), std::string::npos) << a.err;
  // ... and with --set the preset's value is flown.
  const auto set = run_json("simulate " + quoted(s) +
                            " --planner none --preset auburn --set speed_mps=11.176 --json");
  EXPECT_NEAR(flown_speeds_mps(set).first, 11.176, 0.12);
}

// A planner's own parameter, given for a run that does not fly that planner, is named as its, not
// as unknown (point 3); a key no planner has is still unknown.
TEST_F(FirstAfternoon, APlannersParameterForARunWithoutItSaysWhoseItIs) {
  const std::string s = path("s.json");
  ASSERT_EQ(run("generate --uavs 2 --field 500 --seed 3 -o " + quoted(s)).status, 0);
  const CliResult orca = run("simulate " + quoted(s) + " --planner none --set orca.radius_m=20");
  EXPECT_EQ(orca.status, 2);
  EXPECT_NE(orca.err.find("'orca.radius_m' is a parameter of orca, which this run does not fly "
                          "(it flies none)"),
            std::string::npos)
      << orca.err;
  const CliResult alpha =
      run("study --planners none,orca --scenarios 1 --uavs 2 --no-report "
          "--set alpha=4 --out " +
          quoted(path("st")));
  EXPECT_EQ(alpha.status, 2);
  EXPECT_NE(alpha.err.find("'astar.alpha' is a parameter of astar-conservative, astar-adaptive"),
            std::string::npos)
      << alpha.err;
  EXPECT_FALSE(fs::exists(path("st"))) << "refused before any work";
  const CliResult typo = run("simulate " + quoted(s) + " --planner none --set orca.radius=20");
  EXPECT_NE(typo.err.find("unknown parameter 'orca.radius'"), std::string::npos) << typo.err;
}

// A number out of range on the command line is named with what was expected and what was given,
// not with a 300-digit bound or "Could not convert" (point 8).
TEST_F(FirstAfternoon, ANumberOutOfRangeSaysWhatIsExpected) {
  const std::string out = quoted(path("x.json"));
  const std::vector<std::pair<std::string, std::string>> cases{
      {"generate --uavs 0 -o " + out, "--uavs: expected a whole number from 1 to"},
      {"generate --uavs 99999999999 -o " + out, "got '99999999999'"},
      {"generate --uavs 2.5 -o " + out, "--uavs: expected a whole number"},
      {"generate --field -3 -o " + out, "--field: expected a number greater than 0, got '-3'"},
      {"generate --density nan -o " + out, "--density: expected a number greater than 0"},
      {"simulate x.json --threads 0", "--threads: expected a whole number from 1 to 1024"},
      {"replay x.json --max-mb -1", "--max-mb: expected a number in [0, 1000000], got '-1'"},
  };
  for (const auto& [args, says] : cases) {
    const CliResult r = run(args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_NE(r.err.find(says), std::string::npos) << args << "\n" << r.err;
    EXPECT_EQ(r.err.find("17976931348623157"), std::string::npos) << args << "\n" << r.err;
    EXPECT_EQ(r.err.find("Could not convert"), std::string::npos) << args << "\n" << r.err;
  }
  EXPECT_FALSE(fs::exists(path("x.json")));
}

// Several planners with --trace or --html write one file each, named by the planner (point 10).
TEST_F(FirstAfternoon, SeveralPlannersWriteOneTraceEach) {
  const std::string s = path("s.json");
  ASSERT_EQ(run("generate --uavs 4 --field 500 --seed 3 -o " + quoted(s)).status, 0);
  const CliResult r = run("simulate " + quoted(s) + " --planner none,orca --trace " +
                          quoted(path("t.json")) + " --html " + quoted(path("r.html")));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_FALSE(fs::exists(path("t.json")));
  for (const char* planner : {"none", "orca"}) {
    const std::string trace = path(std::string("t.") + planner + ".json");
    ASSERT_TRUE(fs::exists(trace)) << trace;
    EXPECT_EQ(nlohmann::json::parse(read_all(trace))["planner"], planner);
    EXPECT_TRUE(fs::exists(path(std::string("r.") + planner + ".html"))) << planner;
    EXPECT_NE(r.err.find(trace), std::string::npos) << r.err;
  }
}

// The generator keeps what it promises or refuses with the reason, before any file is written
// or any run stored (point 2).
TEST_F(FirstAfternoon, TheGeneratorRefusesWhatItCannotKeep) {
  const std::string out = path("g.json");
  const std::vector<std::pair<std::string, std::string>> cases{
      {"generate --uavs 300 --field 500 -o " + quoted(out),
       "cannot place 300 starts 30 m apart in a 500 m field"},
      {"generate --uavs 3 --field 1 -o " + quoted(out),
       "a 1 m field is smaller than one grid cell"},
      {"generate --uavs 3 --field 20 -o " + quoted(out), "legs of 50 m do not fit in a 20 m field"},
      {"study --uavs 200 --fields 500 --scenarios 2 --planners none --no-report --out " +
           quoted(path("st")),
       "scenario 0 of the 500 m field with 200 UAVs: cannot place 200 starts"},
  };
  for (const auto& [args, says] : cases) {
    const CliResult r = run(args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_NE(r.err.find(says), std::string::npos) << args << "\n" << r.err;
  }
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(path("st") + "/results.sqlite"));
  // With the separation lowered, as the message says, the same draw is written.
  EXPECT_EQ(run("generate --uavs 300 --field 500 --set min_start_separation_m=10 -o " + quoted(out))
                .status,
            0);
}

// A waypoint within the acceptance radius of the point before it is reached at once, and the run
// says so; the pooled deviation ratio (total flown / total straight) weighs a mission of a few
// metres by its length, where the mean of the ratios lets it dominate (point 11).
TEST_F(FirstAfternoon, AMissionOfAFewMetresIsNamedAndDoesNotSwayThePooledRatio) {
  // "back" starts heading north with its waypoint 15 m south: a turn-around of some 65 m.
  const std::string s = write("short.json", R"({"field": {"size_m": 500, "cell_m": 5},
    "uavs": [{"id": "far", "start": [100, 100], "waypoints": [[100, 400]]},
             {"id": "near", "start": [400, 100], "waypoints": [[400, 105]]},
             {"id": "back", "start": [300, 300], "heading_deg": 0, "waypoints": [[300, 285]]}]})");
  const CliResult r = run("simulate " + quoted(s) + " --planner none --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("near's waypoint 1 is 5 m from the point before it, within the 10 m "
                       "acceptance radius"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("back's"), std::string::npos) << r.err;  // 15 m is a leg, if a short one
  const auto m = nlohmann::json::parse(r.out);
  // Total flown (each UAV's distance plus what it was short of its waypoint on reaching it)
  // over total straight length, from the UAVs' own rows.
  double flown = 0.0, straight = 0.0;
  for (const auto& u : m["uavs"]) {
    flown +=
        u["distance_flown_m"].get<double>() + u["waypoint_passes"].back()["miss_m"].get<double>();
    straight += u["straight_length_m"].get<double>();
  }
  EXPECT_NEAR(m["deviation_ratio_pooled"].get<double>(), flown / straight, 1e-9);
  // By hand: the 300 m flown straight weighs most; the 15 m turn-around's ratio near 5 (a
  // 13 m turn radius half circle and back) drags the mean of three above 2.
  EXPECT_LT(m["deviation_ratio_pooled"].get<double>(), 1.3);
  EXPECT_GT(m["deviation_ratio_mean"].get<double>(), 2.0);
  // A generated scenario has no such leg, and no word is said.
  const std::string g = path("g.json");
  ASSERT_EQ(run("generate --uavs 8 --seed 4 -o " + quoted(g)).status, 0);
  const CliResult quiet = run("simulate " + quoted(g) + " --planner none --json");
  EXPECT_EQ(quiet.err.find("acceptance radius"), std::string::npos) << quiet.err;
}

// Times written out are whole ticks (12.7 s, not the 12.700000000000001 of 127 x 0.1 s), and a
// turn rate is the one given (22, not 21.999999999999996 back from radians) (point 13).
TEST_F(FirstAfternoon, TimesAreWholeTicksAndDegreesAreAsGiven) {
  const std::string s = path("s.json"), t = path("t.json");
  ASSERT_EQ(run("generate --uavs 16 --field 500 --seed 3 -o " + quoted(s)).status, 0);
  ASSERT_EQ(
      run("simulate " + quoted(s) + " --planner astar-conservative --trace " + quoted(t)).status,
      0);
  const auto trace = nlohmann::json::parse(read_all(t));
  // A time of whole 0.1 s ticks is exactly the double nearest its decimal.
  int checked = 0;
  const auto expect_whole_tick = [&](const nlohmann::json& v, const std::string& what) {
    if (v.is_null()) return;
    const double x = v.get<double>();
    EXPECT_EQ(x, std::round(x * 10.0) / 10.0) << what << " " << v.dump();
    ++checked;
  };
  const auto& m = trace["metrics"];
  expect_whole_tick(m["duration_s"], "duration_s");
  for (const auto& u : m["uavs"]) {
    expect_whole_tick(u["completion_time_s"], "completion_time_s");
    expect_whole_tick(u["crash_time_s"], "crash_time_s");
    for (const auto& p : u["waypoint_passes"]) expect_whole_tick(p["time_s"], "waypoint time_s");
  }
  for (const auto& c : m["crash_events"]) expect_whole_tick(c["time_s"], "crash time_s");
  for (const auto& u : trace["uavs"]) {
    for (const auto& x : u["samples"]["t"]) expect_whole_tick(x, "sample t");
    EXPECT_EQ(u["max_turn_rate_dps"].get<double>(), 22.0) << u["max_turn_rate_dps"].dump();
  }
  EXPECT_GT(checked, 1000);
  // A mean of such times is kept to the nanosecond.
  const double mean = m["time_to_complete_s_mean"].get<double>();
  EXPECT_EQ(mean, std::round(mean * 1e9) / 1e9);
}

// --no-report flies nothing again: no replays, no trace; the same command without it, with
// nothing left to run, flies them and writes the report (point 12).
TEST_F(FirstAfternoon, NoReportFliesNothingAgain) {
  const std::string dir = path("st");
  const std::string grid =
      "study --scenarios 2 --uavs 2,4 --fields 500 --planners none --out " + quoted(dir);
  const CliResult quiet = run(grid + " --no-report");
  ASSERT_EQ(quiet.status, 0) << quiet.err;
  EXPECT_TRUE(fs::exists(dir + "/runs.csv"));
  for (const char* made_for_the_report : {"replays", "replays.json", "traces", "report.md"}) {
    EXPECT_FALSE(fs::exists(dir + "/" + made_for_the_report)) << made_for_the_report;
  }
  const CliResult full = run(grid);
  ASSERT_EQ(full.status, 0) << full.err;
  EXPECT_NE(full.err.find("4 already in"), std::string::npos) << full.err;
  EXPECT_NE(full.err.find("0 to do"), std::string::npos) << full.err;
  for (const char* made_for_the_report : {"replays.json", "traces", "report.md", "index.html"}) {
    EXPECT_TRUE(fs::exists(dir + "/" + made_for_the_report)) << made_for_the_report;
  }
}

// An output that cannot be made is refused before any work, naming it and the reason, not a
// temporary file (point 5). /proc takes no new files, even from root, whom permission bits let
// write anywhere.
TEST_F(FirstAfternoon, AnOutputThatCannotBeMadeIsRefusedFirstNamingTheReason) {
  const std::string s = path("s.json"), t = path("t.json");
  ASSERT_EQ(run("generate --uavs 4 --seed 3 -o " + quoted(s)).status, 0);
  ASSERT_EQ(run("simulate " + quoted(s) + " --planner none --trace " + quoted(t)).status, 0);
  const std::vector<std::pair<std::string, std::string>> cases{
      {"simulate " + quoted(s) + " --planner none --html /proc/x.html", "/proc/x.html"},
      {"simulate " + quoted(s) + " --planner none --trace /proc/x.json", "/proc/x.json"},
      {"plot-run " + quoted(t) + " -o /proc/p.png", "/proc/p.png"},
      {"replay " + quoted(t) + " -o /proc/r.html", "/proc/r.html"},
      {"generate --uavs 4 -o /proc/g.json", "/proc/g.json"},
  };
  for (const auto& [args, target] : cases) {
    const CliResult r = run(args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_NE(r.err.find("cannot write '" + target + "': folder '/proc': "), std::string::npos)
        << args << "\n"
        << r.err;
    EXPECT_EQ(r.err.find(".tmp-"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("Traceback"), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "") << args;  // refused before the run: no metrics printed
  }
}

// Export and import as a first afternoon uses them (point 9): a folder of an earlier, larger
// export is not silently mixed in; UAVs come back in natural order; an error names the file at
// fault; an origin may have a space; kml says what it wrote, and what it needs.
TEST_F(FirstAfternoon, ExportAndImportKeepToTheMissionsOfOneScenario) {
  const std::string big = path("big.json"), small = path("small.json"), wpl = path("wpl");
  ASSERT_EQ(run("generate --uavs 16 --seed 3 -o " + quoted(big)).status, 0);
  ASSERT_EQ(run("generate --uavs 4 --seed 5 -o " + quoted(small)).status, 0);
  const std::string origin = " --origin '32.6, -85.49' -o ";
  ASSERT_EQ(run("export " + quoted(big) + origin + quoted(wpl)).status, 0);
  const auto mission_files = [&] {
    int n = 0;
    for (const auto& e : fs::directory_iterator(wpl)) n += e.path().extension() == ".waypoints";
    return n;
  };
  ASSERT_EQ(mission_files(), 16);
  const std::string u0 = read_all(wpl + "/u0.waypoints");
  const CliResult refused = run("export " + quoted(small) + origin + quoted(wpl));
  EXPECT_EQ(refused.status, 2);
  EXPECT_NE(refused.err.find("already holds 12 .waypoints files this export does not write"),
            std::string::npos)
      << refused.err;
  EXPECT_EQ(read_all(wpl + "/u0.waypoints"), u0);  // nothing written
  const CliResult replaced = run("export " + quoted(small) + origin + quoted(wpl) + " --replace");
  ASSERT_EQ(replaced.status, 0) << replaced.err;
  EXPECT_NE(replaced.err.find("removed 12 earlier mission files"), std::string::npos);
  EXPECT_EQ(mission_files(), 4);

  // Back from the 16 files in the shell's order (u0, u1, u10, ..., u2): in natural order.
  const std::string again = path("again"), back = path("back.json");
  ASSERT_EQ(run("export " + quoted(big) + origin + quoted(again)).status, 0);
  std::string files;
  for (const char* n : {"u0", "u1", "u10", "u11", "u12", "u13", "u14", "u15", "u2", "u3", "u4",
                        "u5", "u6", "u7", "u8", "u9"}) {
    files += " " + quoted(again + "/" + n + ".waypoints");
  }
  const CliResult imported = run("import" + files + origin + quoted(back));
  ASSERT_EQ(imported.status, 0) << imported.err;
  const auto uavs = nlohmann::json::parse(read_all(back))["uavs"];
  ASSERT_EQ(uavs.size(), 16u);
  for (std::size_t k = 0; k < uavs.size(); ++k) EXPECT_EQ(uavs[k]["id"], "u" + std::to_string(k));
  // A 500 m mission into a 100 m field: the message names the .waypoints file at fault.
  const CliResult outside =
      run("import" + files + " --field 100" + origin + quoted(path("x.json")));
  EXPECT_EQ(outside.status, 2);
  EXPECT_EQ(outside.err.find("uavca: " + again + "/u"), 0u) << outside.err;
  EXPECT_FALSE(fs::exists(path("x.json")));

  // kml: a scenario is not a trace, and says how to make one; a trace's KML is confirmed.
  const CliResult kml_of_scenario =
      run("export " + quoted(small) + " --format kml" + origin + quoted(path("s.kml")));
  EXPECT_EQ(kml_of_scenario.status, 2);
  EXPECT_NE(kml_of_scenario.err.find("FILE must be a trace"), std::string::npos);
  EXPECT_NE(kml_of_scenario.err.find("--trace"), std::string::npos);
  const std::string t = path("t.json");
  ASSERT_EQ(run("simulate " + quoted(small) + " --planner none --trace " + quoted(t)).status, 0);
  const CliResult kml =
      run("export " + quoted(t) + " --format kml" + origin + quoted(path("t.kml")));
  ASSERT_EQ(kml.status, 0) << kml.err;
  EXPECT_NE(kml.err.find("export: 4 flown tracks and 0 crashes as KML in"), std::string::npos)
      << kml.err;
}

// One folder, the runs of two grids: the report describes the runs it tables, says which grid
// study.json holds, and does not call the complete first grid unfinished (point 4).
TEST_F(FirstAfternoon, AReportOfTwoGridsInOneFolderDescribesTheRunsItTables) {
  const std::string dir = path("two");
  const std::string common = "study --fields 500 --planners none --out " + quoted(dir);
  ASSERT_EQ(run(common + " --uavs 2 --scenarios 2").status, 0);
  // Its 2 runs of 2 UAVs are the first grid's whole; they are no unfinished part of this one.
  const CliResult second = run(common + " --uavs 4 --scenarios 3");
  ASSERT_EQ(second.status, 0) << second.err;
  const std::string report = read_all(dir + "/report.md");
  EXPECT_NE(report.find("| UAV counts (in the runs) | 2, 4 |"), std::string::npos) << report;
  EXPECT_NE(report.find("| scenarios per configuration | 2 to 3 runs in runs.csv |"),
            std::string::npos);
  EXPECT_NE(report.find("the last `uavca study` command's grid (study.json) | planners `none`; UAV "
                        "counts 4;"),
            std::string::npos);
  EXPECT_NE(report.find("outside the grid of study.json"), std::string::npos);
  EXPECT_EQ(report.find("unfinished"), std::string::npos);
  // No replay or trace of the first study is left behind unlisted.
  std::set<std::string> listed, present;
  for (const auto& r : nlohmann::json::parse(read_all(dir + "/replays.json"))) {
    listed.insert(r["file"].get<std::string>());
  }
  for (const auto& e : fs::directory_iterator(dir + "/replays")) {
    present.insert("replays/" + e.path().filename().string());
  }
  EXPECT_EQ(present, listed);
  const auto settings = nlohmann::json::parse(read_all(dir + "/study.json"));
  std::set<std::string> traces;
  for (const auto& e : fs::directory_iterator(dir + "/traces")) {
    traces.insert("traces/" + e.path().filename().string());
  }
  EXPECT_EQ(traces, std::set<std::string>{settings["trajectory_trace"].get<std::string>()});
}

}  // namespace
}  // namespace uavca::e2e
