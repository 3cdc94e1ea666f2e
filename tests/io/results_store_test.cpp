// The results store: its choice of the runs worth flying again for a replay (issue 20, point
// 13), and a store written before a column was added taking it as a new store would.
#include "io/results_store.hpp"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace uavca {
namespace {

RunRecord stored_run(int uavs, int scenario, int crashed, long long conflicts, double deviation) {
  RunRecord r;
  r.key = {500.0, uavs, scenario, "none", ""};
  r.metrics.planner = "none";
  r.metrics.uav_count = uavs;
  r.metrics.crashed_uavs = crashed;
  r.metrics.crashes = crashed / 2;
  r.metrics.conflicts = conflicts;
  r.metrics.deviation_ratio_max = deviation;
  for (int i = 0; i < uavs; ++i) {
    UavOutcome u;
    u.id = "u" + std::to_string(i);
    r.metrics.uavs.push_back(u);
  }
  return r;
}

TEST(ResultsStore, NotableRunsAreTheWorstCrashWhereOneCrashedAndTheLargestDeviation) {
  const auto dir = std::filesystem::temp_directory_path() / "uavca-notable-runs-test";
  std::filesystem::remove_all(dir);
  ResultsStore store(dir.string());
  store.bind_settings("{}");
  // 4 UAVs: scenario 1 crashed two, scenario 2 none but more conflicts; 8 UAVs: none crashed.
  const std::vector<RunRecord> runs{stored_run(4, 0, 0, 9, 1.5), stored_run(4, 1, 2, 1, 1.1),
                                    stored_run(4, 2, 0, 30, 1.2), stored_run(8, 0, 0, 5, 1.0),
                                    stored_run(8, 1, 0, 50, 2.0)};
  store.add(runs);
  std::vector<std::string> got;
  for (const NotableRun& n : store.notable_runs()) got.push_back(n.key.id() + " " + n.why);
  EXPECT_EQ(got, (std::vector<std::string>{"f0500-n04-s000-none largest deviation",
                                           "f0500-n04-s001-none most crashes",
                                           "f0500-n08-s001-none largest deviation"}));
  std::filesystem::remove_all(dir);
}

std::string read_all(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The cell of `column` in the line of runs.csv that starts with `run_id`.
std::string csv_cell(const std::string& csv, const std::string& run_id, const std::string& column) {
  std::istringstream lines(csv);
  std::string header, line;
  std::getline(lines, header);
  const auto split = [](const std::string& text) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream in(text);
    while (std::getline(in, cell, ',')) cells.push_back(cell);
    if (!text.empty() && text.back() == ',') cells.emplace_back();
    return cells;
  };
  const auto names = split(header);
  while (std::getline(lines, line)) {
    const auto cells = split(line);
    if (cells.empty() || cells[0] != run_id) continue;
    for (std::size_t c = 0; c < names.size() && c < cells.size(); ++c) {
      if (names[c] == column) return cells[c];
    }
  }
  return "missing";
}

RunRecord run_with_ratios(int scenario, const std::vector<std::pair<double, double>>& ratios) {
  RunRecord r = stored_run(int(ratios.size()), scenario, 0, 0, 0.0);
  for (std::size_t i = 0; i < ratios.size(); ++i) {
    if (ratios[i].first > 0.0) r.metrics.uavs[i].deviation_ratio = ratios[i].first;
    r.metrics.uavs[i].straight_length_m = ratios[i].second;
  }
  r.metrics.deviation_ratio_pooled = pooled_deviation_ratio(r.metrics.uavs);
  return r;
}

// deviation_ratio_pooled came after the stores of issue 19: such a store gains it, worked out
// from its UAV rows, and then reads, writes and exports exactly as a store made with it.
TEST(ResultsStore, AStoreFromBeforeThePooledRatioGainsItAsTheRunsWouldHaveStoredIt) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "uavca-pooled-migration-test";
  const fs::path made = dir / "made", older = dir / "older";
  fs::remove_all(dir);
  // Two missions of 200 m flown at 1.0 and 1.5, one of 5 m "flown" at 0.1 (reached at once):
  // the mean is 0.867, the pooled ratio (200 + 300 + 0.5) / 405 = 1.2358, by hand.
  const std::vector<RunRecord> first{run_with_ratios(0, {{1.0, 200}, {0.1, 5}, {1.5, 200}}),
                                     run_with_ratios(1, {{0.0, 50}, {0.0, 50}})};
  const std::vector<RunRecord> later{run_with_ratios(2, {{1.25, 100}, {1.0, 300}})};
  EXPECT_NEAR(*first[0].metrics.deviation_ratio_pooled, 500.5 / 405.0, 1e-12);
  EXPECT_FALSE(first[1].metrics.deviation_ratio_pooled.has_value());  // no mission finished
  for (const fs::path& d : {made, older}) {
    ResultsStore store(d.string());
    store.bind_settings("{}");
    store.add(first);
  }
  // The older store: as the stores before the column were, without it.
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open((older / "results.sqlite").c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db, "ALTER TABLE runs DROP COLUMN deviation_ratio_pooled;", nullptr,
                         nullptr, nullptr),
            SQLITE_OK);
  sqlite3_close(db);
  for (const fs::path& d : {made, older}) {
    ResultsStore store(d.string());
    store.add(later);
    store.export_csv(d);
  }
  const std::string runs = read_all(made / "runs.csv");
  EXPECT_EQ(read_all(older / "runs.csv"), runs);
  EXPECT_EQ(read_all(older / "uavs.csv"), read_all(made / "uavs.csv"));
  EXPECT_NEAR(std::stod(csv_cell(runs, "f0500-n03-s000-none", "deviation_ratio_pooled")),
              500.5 / 405.0, 1e-12);
  EXPECT_EQ(csv_cell(runs, "f0500-n02-s001-none", "deviation_ratio_pooled"), "");
  EXPECT_NEAR(std::stod(csv_cell(runs, "f0500-n02-s002-none", "deviation_ratio_pooled")),
              425.0 / 400.0, 1e-12);
  // Each column under its own name, in a store merged from one of each kind.
  const fs::path merged = dir / "merged";
  {
    ResultsStore store(merged.string());
    store.merge_from(ResultsStore(older.string()));
    store.export_csv(merged);
  }
  EXPECT_EQ(read_all(merged / "runs.csv"), runs);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace uavca
