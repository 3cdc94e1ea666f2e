// The results store's choice of the runs worth flying again for a replay (issue 20, point 13):
// the worst crash of each configuration, only where a UAV crashed, and its largest deviation.
#include "io/results_store.hpp"

#include <gtest/gtest.h>

#include <filesystem>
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

}  // namespace
}  // namespace uavca
