// `uavca study`, `merge` and the results store, through the binary: the same results for any
// number of workers, a study killed with SIGKILL resumes to the uninterrupted result, shards
// merged equal the whole, and the store refuses what it must.
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>

#include <chrono>

#include "e2e/cli.hpp"

namespace uavca::e2e {
namespace {

// A CSV without the columns that hold wall time (plan_time_ms_*): everything else in a study
// is a function of its settings.
std::string without_timings(const std::string& csv) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(csv);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream cs(line);
    while (std::getline(cs, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    rows.push_back(cells);
  }
  std::vector<bool> keep;
  for (const auto& name : rows.empty() ? std::vector<std::string>{} : rows.front()) {
    keep.push_back(name.rfind("plan_time_ms", 0) != 0);
  }
  std::string out;
  for (const auto& r : rows) {
    for (std::size_t i = 0; i < r.size(); ++i) {
      if (i < keep.size() && keep[i]) out += r[i] + ",";
    }
    out += "\n";
  }
  return out;
}

// How many runs a study's store holds, read while the study writes it (the store is in WAL
// mode, so a reader and the writer do not block each other): 0 until there is one.
long long stored_runs(const fs::path& db) {
  if (!fs::exists(db)) return 0;
  sqlite3* handle = nullptr;
  long long count = 0;
  if (sqlite3_open_v2(db.c_str(), &handle, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK) {
    sqlite3_busy_timeout(handle, 1000);
    sqlite3_stmt* query = nullptr;
    if (sqlite3_prepare_v2(handle, "SELECT count(*) FROM runs", -1, &query, nullptr) == SQLITE_OK &&
        sqlite3_step(query) == SQLITE_ROW) {
      count = sqlite3_column_int64(query, 0);
    }
    sqlite3_finalize(query);
  }
  sqlite3_close(handle);
  return count;
}

class Study : public CliTest {
 protected:
  // Every run of these studies is re-checked from its trace by the independent checker
  // (src/check): a disagreement fails the study (exit 1) and so the test.
  static constexpr const char* kPlainGrid =
      " --scenarios 6 --uavs 2,4,8 --fields 500,1000 --no-report";
  static constexpr const char* kGrid =
      " --scenarios 6 --uavs 2,4,8 --fields 500,1000 --no-report --check";

  CliResult study(const std::string& out, const std::string& extra = "") const {
    return run(std::string("study") + kGrid + " --out " + quoted(out) + extra);
  }
  void expect_same_results(const std::string& a, const std::string& b) const {
    const std::string runs_a = read_all(fs::path(a) / "runs.csv");
    ASSERT_FALSE(runs_a.empty());
    EXPECT_EQ(without_timings(runs_a), without_timings(read_all(fs::path(b) / "runs.csv")));
    EXPECT_EQ(read_all(fs::path(a) / "uavs.csv"), read_all(fs::path(b) / "uavs.csv"));
  }
};

TEST_F(Study, OneAndTwoWorkersGiveTheSameStore) {
  const CliResult one = study(path("one"), " --jobs 1");
  ASSERT_EQ(one.status, 0) << one.err;
  const CliResult two = study(path("two"), " --jobs 2");
  ASSERT_EQ(two.status, 0) << two.err;
  expect_same_results(path("one"), path("two"));
  // The checker's traces change no metric: the same store without --check.
  const CliResult plain =
      run(std::string("study") + kPlainGrid + " --jobs 2 --out " + quoted(path("plain")));
  ASSERT_EQ(plain.status, 0) << plain.err;
  expect_same_results(path("one"), path("plain"));
  // 2 fields x 3 UAV counts x 6 scenarios x 3 planners (the baseline none among them).
  const std::string runs = read_all(fs::path(path("one")) / "runs.csv");
  EXPECT_EQ(std::count(runs.begin(), runs.end(), '\n'), 1 + 2 * 3 * 6 * 3);
  EXPECT_NE(runs.find(",none,"), std::string::npos);
}

// The comparison study's defaults, and every one of its planners deterministic whatever the
// number of workers (the MILP's wall-clock limit sits far above what its node budget costs).
TEST_F(Study, TheComparisonStudyRunsEveryPlannerTheSameWithAnyWorkerCount) {
  const std::string grid =
      " --preset compare --scenarios 2 --fields 500 --uavs 8 --no-report --check";
  const CliResult one = run("study" + grid + " --jobs 1 --out " + quoted(path("one")));
  ASSERT_EQ(one.status, 0) << one.err;
  const CliResult three = run("study" + grid + " --jobs 3 --out " + quoted(path("three")));
  ASSERT_EQ(three.status, 0) << three.err;
  expect_same_results(path("one"), path("three"));
  const auto settings = nlohmann::json::parse(read_all(fs::path(path("one")) / "study.json"));
  EXPECT_EQ(settings["preset"], "compare");
  // Every planner `uavca planners` lists, each with its colour there for the report.
  const CliResult listed = run("planners --json");
  ASSERT_EQ(listed.status, 0);
  const auto registry = nlohmann::json::parse(listed.out);
  EXPECT_EQ(settings["planners"].size(), registry.size());
  for (const auto& e : registry) {
    EXPECT_EQ(settings["planner_info"][e["name"].get<std::string>()]["colour"], e["colour"])
        << e["name"];
  }
  const std::string runs = read_all(fs::path(path("one")) / "runs.csv");
  for (const char* planner :
       {",milp,", ",apf,", ",force-field,", ",dsas,", ",astar-adaptive,", ",dijkstra,", ",orca,",
        ",pca,", ",mdp,", ",sipp,", ",cooperative,"}) {
    EXPECT_NE(runs.find(planner), std::string::npos) << planner;
  }
}

// The compare preset flies the A* searches in their flyable, swept form (issue 17): its runs are
// those of the thesis preset with the two settings given by hand, and not those of the thesis's
// printed form; a --set still overrides what the preset sets; a planner without the preset's
// settings (orca) is not refused for lacking them.
TEST_F(Study, TheComparePresetFliesTheAstarSearchesInTheirFlyableSweptForm) {
  const std::string grid = " --scenarios 2 --fields 500 --uavs 8 --no-report --jobs 2";
  const std::string astar = " --planners astar-conservative,orca";
  ASSERT_EQ(run("study --preset compare" + astar + grid + " --out " + quoted(path("c"))).status, 0);
  ASSERT_EQ(run("study --preset thesis --set astar.motion=flyable --set danger_model=swept" +
                astar + grid + " --out " + quoted(path("f")))
                .status,
            0);
  ASSERT_EQ(run("study --preset thesis" + astar + grid + " --out " + quoted(path("t"))).status, 0);
  ASSERT_EQ(run("study --preset compare --set motion=grid --set danger_model=cell" + astar + grid +
                " --out " + quoted(path("g")))
                .status,
            0);
  expect_same_results(path("c"), path("f"));
  expect_same_results(path("g"), path("t"));
  EXPECT_NE(read_all(fs::path(path("c")) / "uavs.csv"), read_all(fs::path(path("t")) / "uavs.csv"));
  const auto settings = nlohmann::json::parse(read_all(fs::path(path("c")) / "study.json"));
  EXPECT_EQ(settings["planner_params"]["astar.motion"], "flyable");
  EXPECT_EQ(settings["planner_params"]["astar.danger_model"], "swept");
  // A bare A* key (an alias, as --set motion=grid) is recorded by the name it stands for.
  const auto overridden = nlohmann::json::parse(read_all(fs::path(path("g")) / "study.json"));
  EXPECT_EQ(overridden["planner_params"]["astar.motion"], "grid");
  EXPECT_FALSE(overridden["planner_params"].contains("motion"));
}

// A bare A* key is an alias: --set alpha=1 is --set astar.alpha=1, so a study given either one
// resumes in the other's folder, and both fly the same runs.
TEST_F(Study, ABareAstarKeyIsTheSameStudyAsItsPrefixedName) {
  const std::string grid =
      " --planners astar-conservative --scenarios 2 --fields 500 --uavs 4 --no-report --jobs 2";
  ASSERT_EQ(run("study --set alpha=1" + grid + " --out " + quoted(path("bare"))).status, 0);
  const CliResult again =
      run("study --set astar.alpha=1" + grid + " --out " + quoted(path("bare")));
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_NE(again.err.find("0 to do"), std::string::npos) << again.err;
  ASSERT_EQ(run("study --set astar.alpha=1" + grid + " --out " + quoted(path("named"))).status, 0);
  expect_same_results(path("bare"), path("named"));
  ASSERT_EQ(run("study" + grid + " --out " + quoted(path("default"))).status, 0);
  EXPECT_NE(read_all(fs::path(path("bare")) / "uavs.csv"),
            read_all(fs::path(path("default")) / "uavs.csv"));
}

TEST_F(Study, RunningAgainSkipsFinishedRuns) {
  ASSERT_EQ(study(path("s")).status, 0);
  const CliResult again = study(path("s"));
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_NE(again.err.find("108 already in"), std::string::npos) << again.err;
  EXPECT_NE(again.err.find("0 to do"), std::string::npos) << again.err;
}

// A store that cannot be written is not bad input: exit status 1, the store named, and the runs
// already in it kept. Made read-only by the immutable attribute, which binds root too (tests run
// as root here, for whom permissions do not); skipped where chattr cannot set it.
TEST_F(Study, AStoreThatCannotBeWrittenIsAWriteFailureNotBadInput) {
  const std::string first = " --scenarios 1 --uavs 2,4,8 --fields 500,1000 --no-report --check";
  ASSERT_EQ(run("study" + first + " --out " + quoted(path("ro"))).status, 0);
  const fs::path db = fs::path(path("ro")) / "results.sqlite";
  const long long before = stored_runs(db);
  if (std::system(("chattr +i " + quoted(db.string()) + " 2>/dev/null").c_str()) != 0) {
    GTEST_SKIP() << "chattr +i is not available here";
  }
  const CliResult more = study(path("ro"));
  std::system(("chattr -i " + quoted(db.string())).c_str());
  EXPECT_EQ(more.status, 1) << more.err;
  EXPECT_NE(more.err.find("results.sqlite"), std::string::npos) << more.err;
  EXPECT_NE(more.err.find("could not be written"), std::string::npos) << more.err;
  EXPECT_EQ(stored_runs(db), before);
  const CliResult resumed = study(path("ro"));
  EXPECT_EQ(resumed.status, 0) << resumed.err;
}

// The 180-run study of the two tests below (about 2 s on 2 cores), started in the background
// into `out`, its stderr into `log`; the child's pid, or -1.
pid_t study_in_background(const std::string& out, const std::string& log) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::freopen(log.c_str(), "w", stderr);
    ::execl(UAVCA_BINARY, UAVCA_BINARY, "study", "--scenarios", "60", "--uavs", "16", "--fields",
            "500", "--no-report", "--jobs", "2", "--out", out.c_str(), static_cast<char*>(nullptr));
    std::_Exit(127);
  }
  return pid;
}

// Waits until the store `db` holds a run or the study `pid` ends; whether it ended (`status`
// then its wait status).
bool wait_for_a_stored_run(pid_t pid, const fs::path& db, int& status) {
  bool ended = false;
  (void)eventually(
      [&] { return (ended = ::waitpid(pid, &status, WNOHANG) == pid) || stored_runs(db) > 0; },
      std::chrono::minutes(30));
  return ended;
}

TEST_F(Study, KilledWithSigkillResumesToTheUninterruptedResult) {
  // About 2 s of work on 2 cores, stored every half second: a kill after the first store lands
  // mid-way.
  const std::string grid = "--scenarios 60 --uavs 16 --fields 500 --no-report --jobs 2";
  // The uninterrupted study is re-checked (--check); the killed and resumed one must equal it,
  // so its runs are the same checked runs (checking them again would double this test's time).
  ASSERT_EQ(run("study " + grid + " --check --out " + quoted(path("whole"))).status, 0);

  // Killed as soon as its store holds a run, so that it dies mid-way however slow the machine
  // is (the sanitizers, valgrind, a loaded CI): a fixed delay had landed before the first run.
  const pid_t pid = study_in_background(path("killed"), path("io/killed.log"));
  ASSERT_GE(pid, 0);
  int status = 0;
  const bool ended =
      wait_for_a_stored_run(pid, fs::path(path("killed")) / "results.sqlite", status);
  if (!ended) {
    ::kill(pid, SIGKILL);
    ::waitpid(pid, &status, 0);
  }
  EXPECT_TRUE(WIFSIGNALED(status)) << "the study ended before the kill";

  const CliResult resumed = run("study " + grid + " --out " + quoted(path("killed")));
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  // It really was interrupted: some runs were stored, not all.
  EXPECT_EQ(resumed.err.find(" 0 already in"), std::string::npos) << resumed.err;
  EXPECT_EQ(resumed.err.find(" 180 already in"), std::string::npos) << resumed.err;
  expect_same_results(path("whole"), path("killed"));
}

// Ctrl-C says what was kept and how to go on, and exits 130 (SPEC 8; issue 20, point 7): the
// count it gives is the store's, and the same command then finishes the study.
TEST_F(Study, InterruptedItSaysWhatWasKeptAndExits130) {
  const std::string log = path("io/interrupted.log");
  const pid_t pid = study_in_background(path("int"), log);
  ASSERT_GE(pid, 0);
  const fs::path db = fs::path(path("int")) / "results.sqlite";
  int status = 0;
  ASSERT_FALSE(wait_for_a_stored_run(pid, db, status)) << "the study ended before the interrupt";
  ::kill(pid, SIGINT);
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  const std::string said = read_all(log);
  const std::string kept = "interrupted; " + std::to_string(stored_runs(db)) +
                           " of the grid's 180 runs are stored in " + db.string() +
                           "; the same command resumes";
  EXPECT_NE(said.find(kept), std::string::npos) << said << "\nexpected: " << kept;
  // study.json is written before the runs, so that a report of the interrupted study knows its
  // seed, preset and grid (point 4: it said "seed n/a, preset n/a").
  const auto settings = nlohmann::json::parse(read_all(path("int") + "/study.json"));
  EXPECT_EQ(settings["seed"], "1");
  EXPECT_EQ(settings["preset"], "thesis");
  EXPECT_EQ(settings["scenarios"], 60);
  const CliResult resumed =
      run("study --scenarios 60 --uavs 16 --fields 500 --no-report --jobs 2 --out " +
          quoted(path("int")));
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_EQ(stored_runs(db), 180);
}

TEST_F(Study, ShardsMergedEqualTheWhole) {
  ASSERT_EQ(study(path("whole")).status, 0);
  ASSERT_EQ(study(path("a"), " --shard 1/2").status, 0);
  ASSERT_EQ(study(path("b"), " --shard 2/2").status, 0);
  const CliResult merged = run("merge --out " + quoted(path("merged")) + " " + quoted(path("a")) +
                               " " + quoted(path("b")));
  ASSERT_EQ(merged.status, 0) << merged.err;
  expect_same_results(path("whole"), path("merged"));
}

TEST_F(Study, MergeRefusesDuplicateRunsAndMismatchedSettings) {
  ASSERT_EQ(study(path("a"), " --shard 1/2").status, 0);
  ASSERT_EQ(study(path("other"), " --shard 2/2 --seed 7").status, 0);
  const CliResult dup =
      run("merge --out " + quoted(path("m1")) + " " + quoted(path("a")) + " " + quoted(path("a")));
  EXPECT_EQ(dup.status, 2);
  EXPECT_NE(dup.err.find("is in both"), std::string::npos) << dup.err;
  const CliResult mixed = run("merge --out " + quoted(path("m2")) + " " + quoted(path("a")) + " " +
                              quoted(path("other")));
  EXPECT_EQ(mixed.status, 2);
  EXPECT_NE(mixed.err.find("other settings"), std::string::npos) << mixed.err;
  // Exit status 2 wrote nothing (SPEC 8): the refusals are found before the store is made.
  EXPECT_FALSE(fs::exists(fs::path(path("m1")) / "results.sqlite"));
  EXPECT_FALSE(fs::exists(fs::path(path("m2")) / "results.sqlite"));
}

// merge needs --out (it once defaulted to ./results, the thesis study's own folder) and does not
// add to a store already there unless told to (issue 20, point 6).
TEST_F(Study, MergeNeedsANewOutFolderOrAdd) {
  ASSERT_EQ(study(path("a"), " --shard 1/2").status, 0);
  ASSERT_EQ(study(path("b"), " --shard 2/2").status, 0);
  const CliResult no_out = run("merge " + quoted(path("a")));
  EXPECT_EQ(no_out.status, 2);
  EXPECT_NE(no_out.err.find("--out"), std::string::npos) << no_out.err;
  const CliResult into_a = run("merge --out " + quoted(path("a")) + " " + quoted(path("b")));
  EXPECT_EQ(into_a.status, 2);
  EXPECT_NE(into_a.err.find("already holds a results store"), std::string::npos) << into_a.err;
  EXPECT_NE(into_a.err.find("--add"), std::string::npos) << into_a.err;
  const CliResult added = run("merge --add --out " + quoted(path("a")) + " " + quoted(path("b")));
  ASSERT_EQ(added.status, 0) << added.err;
  ASSERT_EQ(study(path("whole")).status, 0);
  expect_same_results(path("whole"), path("a"));
  // Adding the same runs again is refused, and the store keeps what it had.
  const CliResult again = run("merge --add --out " + quoted(path("a")) + " " + quoted(path("b")));
  EXPECT_EQ(again.status, 2);
  expect_same_results(path("whole"), path("a"));
}

TEST_F(Study, AStoreRefusesOtherSettingsAndAcceptsMoreRuns) {
  ASSERT_EQ(study(path("s")).status, 0);
  const CliResult other = study(path("s"), " --seed 2");
  EXPECT_EQ(other.status, 2);
  EXPECT_NE(other.err.find("seed"), std::string::npos) << other.err;
  const CliResult tuned = study(path("s"), " --set lookahead_s=20");
  EXPECT_EQ(tuned.status, 2);
  EXPECT_NE(tuned.err.find("lookahead_s"), std::string::npos) << tuned.err;
  // A wider grid with the same settings adds its new runs.
  const CliResult wider =
      run("study --scenarios 8 --uavs 2,4,8 --fields 500,1000 --no-report --check --out " +
          quoted(path("s")));
  ASSERT_EQ(wider.status, 0) << wider.err;
  EXPECT_NE(wider.err.find("108 already in"), std::string::npos) << wider.err;
  const std::string runs = read_all(fs::path(path("s")) / "runs.csv");
  EXPECT_EQ(std::count(runs.begin(), runs.end(), '\n'), 1 + 2 * 3 * 8 * 3);
}

TEST_F(Study, MpiRanksGatherIntoOneStoreEqualToOneProcess) {
#ifndef UAVCA_MPIEXEC
  GTEST_SKIP() << "built without UAVCA_WITH_MPI";
#else
  ASSERT_EQ(study(path("one")).status, 0);
  // As root Open MPI's launcher wants --allow-run-as-root; two ranks on two cores want
  // --oversubscribe when a core is busy.
  const std::string cmd = quoted(UAVCA_MPIEXEC) + " --allow-run-as-root --oversubscribe -np 2 " +
                          quoted(UAVCA_BINARY) + " study" + kGrid + " --jobs 1 --out " +
                          quoted(path("mpi")) + " >" + quoted(path("io/mpi.log")) +
                          " 2>&1 </dev/null";
  const int raw = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(raw) && WEXITSTATUS(raw) == 0) << read_all(path("io/mpi.log"));
  EXPECT_NE(read_all(path("io/mpi.log")).find("x 2 ranks"), std::string::npos);
  expect_same_results(path("one"), path("mpi"));
#endif
}

TEST_F(Study, EndsWithFiguresAndAReport) {
  const CliResult r =
      run("study --scenarios 4 --uavs 2,8 --fields 500,1000 --check --out " + quoted(path("s")));
  ASSERT_EQ(r.status, 0) << r.err;
  const fs::path dir = path("s");
  const std::string report = read_all(dir / "report.md");
  EXPECT_NE(report.find("Thesis statements"), std::string::npos);
  int pngs = 0;
  for (const auto& entry : fs::directory_iterator(dir / "figures")) {
    const std::string bytes = read_all(entry.path());
    if (entry.path().extension() == ".png") {
      ++pngs;
      EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << entry.path();
      EXPECT_GT(bytes.size(), 5000u) << entry.path();
      EXPECT_NE(report.find("figures/" + entry.path().filename().string()), std::string::npos)
          << entry.path();
    } else if (entry.path().extension() == ".svg") {
      EXPECT_NE(bytes.find("<svg"), std::string::npos) << entry.path();
    }
  }
  // The CDFs of 3 metrics for 2 fields, 3 plots against the UAV count, survival, trajectories.
  EXPECT_EQ(pngs, 11);
  // `uavca report` redraws from the store alone.
  fs::remove_all(dir / "figures");
  const CliResult again = run("report " + quoted(dir.string()));
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_TRUE(fs::exists(dir / "figures" / "survival_rate.png"));
}

// A folder of the test bed's course files: three drawn by the generator and written as courses
// by `uavca export --format course`, and the head-on course by hand.
class CourseStudy : public CliTest {
 protected:
  std::string make_courses() const {
    const std::string dir = path("courses");
    fs::create_directories(dir);
    for (int seed = 1; seed <= 3; ++seed) {
      const std::string scenario = path("s" + std::to_string(seed) + ".json");
      EXPECT_EQ(run("generate --uavs 8 --field 500 --seed " + std::to_string(seed) + " -o " +
                    quoted(scenario))
                    .status,
                0);
      const CliResult e =
          run("export " + quoted(scenario) + " --format course --origin 32.6,-85.49 -o " +
              quoted(dir + "/Drawn " + std::to_string(seed) + ".course"));
      EXPECT_EQ(e.status, 0) << e.err;
    }
    std::ofstream(dir + "/head_on.course") << "# AU_UAV_ROS course\n#\tField size: 500 m\n"
                                              "#\tNorth-west corner: (32.606573, -85.490356)\n"
                                              "0 32.604319 -85.489289 30\n"
                                              "1 32.604319 -85.486080 30\n"
                                              "0 32.604319 -85.486080 30\n"
                                              "1 32.604319 -85.489289 30\n";
    std::ofstream(dir + "/notes.txt") << "not a course\n";
    return dir;
  }
  static constexpr const char* kFlags = " --preset auburn --planners none,sipp --jobs 2 --check";
};

TEST_F(CourseStudy, EveryCourseIsFlownByEveryPlannerAsSimulateFliesIt) {
  const std::string dir = make_courses();
  const CliResult r =
      run("study --courses " + quoted(dir) + kFlags + " --out " + quoted(path("out")));
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json study = nlohmann::json::parse(read_all(path("out/study.json")));
  EXPECT_EQ(study["courses"], nlohmann::json::array({"drawn-1", "drawn-2", "drawn-3", "head-on"}));
  EXPECT_EQ(study["uavs"], nlohmann::json::array({2, 8}));
  const std::string runs = read_all(path("out/runs.csv"));
  EXPECT_EQ(std::count(runs.begin(), runs.end(), '\n'), 1 + 4 * 2);
  // Each stored run is what `simulate` gives on its file.
  for (const auto& [file, id] :
       {std::pair{"Drawn 2.course", "drawn-2"}, {"head_on.course", "head-on"}}) {
    const auto alone = run_json("simulate " + quoted(dir + "/" + file) +
                                " --preset auburn --planner none,sipp --json");
    ASSERT_EQ(alone.size(), 2u);
    for (const auto& one : alone) {
      const std::string run_id = std::string("c-") + id + "-" + one["planner"].get<std::string>();
      const auto at = runs.find(run_id + ",");
      ASSERT_NE(at, std::string::npos) << run_id;
      const std::string row = runs.substr(at, runs.find('\n', at) - at);
      char expect[128];
      std::snprintf(expect, sizeof expect, ",sampled,%d,%d,%d,", one["crashes"].get<int>(),
                    one["crashed_uavs"].get<int>(), one["conflicts"].get<int>());
      EXPECT_NE(row.find(expect), std::string::npos) << row << "\nexpected " << expect;
    }
  }
  const std::string report = read_all(path("out/report.md"));
  EXPECT_NE(report.find("4 courses in all"), std::string::npos);
  EXPECT_NE(report.find("not the thesis's generated scenarios"), std::string::npos);
  // Where the courses came from: their folder and their corners on the earth.
  EXPECT_EQ(study["courses_folder"], fs::absolute(dir).lexically_normal().string());
  EXPECT_EQ(study["course_origins"]["head-on"], nlohmann::json::array({32.606573, -85.490356}));
  EXPECT_NE(report.find("4 course files from `" + fs::absolute(dir).lexically_normal().string() +
                        "`; 2 north-west corners"),
            std::string::npos)
      << report.substr(0, 3000);

  const CliResult again =
      run("study --courses " + quoted(dir) + kFlags + " --no-report --out " + quoted(path("out")));
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_NE(again.err.find("8 already in"), std::string::npos) << again.err;
}

TEST_F(CourseStudy, AChangedCourseIsAnotherStudy) {
  const std::string dir = make_courses();
  const std::string flags = std::string(kFlags) + " --no-report --out " + quoted(path("out"));
  ASSERT_EQ(run("study --courses " + quoted(dir) + flags).status, 0);
  std::ofstream(dir + "/head_on.course", std::ios::app) << "# edited\n";
  const CliResult r = run("study --courses " + quoted(dir) + flags);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("courses.head-on"), std::string::npos) << r.err;
}

TEST_F(CourseStudy, BadCoursesAndGridFlagsExitTwoWritingNothing) {
  const std::string dir = make_courses();
  std::ofstream(dir + "/broken.course") << "# c\n0 32.6 -85.49 30\n1 32.6 -85.49\n";
  const CliResult broken =
      run("study --courses " + quoted(dir) + kFlags + " --out " + quoted(path("out")));
  EXPECT_EQ(broken.status, 2);
  EXPECT_NE(broken.err.find("broken.course:3: expected 4 fields"), std::string::npos) << broken.err;
  EXPECT_FALSE(fs::exists(path("out")));
  fs::remove(dir + "/broken.course");
  std::ofstream(dir + "/head-on.course") << "# the same run id as head_on.course\n";
  const CliResult twins =
      run("study --courses " + quoted(dir) + kFlags + " --out " + quoted(path("out")));
  EXPECT_EQ(twins.status, 2);
  EXPECT_NE(twins.err.find("rename one"), std::string::npos) << twins.err;
  for (const char* flags : {" --uavs 4", " --scenarios 3", " --fields 1000", " --seed 9"}) {
    const CliResult r =
        run("study --courses " + quoted(dir) + kFlags + flags + " --out " + quoted(path("out")));
    EXPECT_EQ(r.status, 2) << flags;
    EXPECT_NE(r.err.find("does not apply"), std::string::npos) << r.err;
  }
  const CliResult empty =
      run("study --courses " + quoted(path("io")) + " --out " + quoted(path("out")));
  EXPECT_EQ(empty.status, 2);
  EXPECT_NE(empty.err.find("holds no .course file"), std::string::npos) << empty.err;
  EXPECT_FALSE(fs::exists(path("out")));
}

TEST_F(Study, ReportOfAMissingFolderExitsTwo) {
  const CliResult r = run("report " + quoted(path("nothing-here")));
  EXPECT_EQ(r.status, 2);
  EXPECT_FALSE(r.err.empty());
}

TEST_F(Study, BadFlagsExitTwoWithAMessage) {
  for (const char* flags :
       {"--uavs 0", "--shard 3/2", "--shard 0/2", "--shard x", "--planners bogus", "--scenarios 0",
        "--jobs 0", "--fields -5", "--set nonsense=1", "--set lookahead_s=-1"}) {
    const CliResult r =
        run(std::string("study --no-report --out ") + quoted(path("bad")) + " " + flags);
    EXPECT_EQ(r.status, 2) << flags;
    EXPECT_FALSE(r.err.empty()) << flags;
  }
}

}  // namespace
}  // namespace uavca::e2e
