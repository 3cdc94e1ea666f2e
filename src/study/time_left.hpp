#pragma once
// How long a study has left. The grid runs in order of field, UAV count, scenario, planner, so
// its first runs are its cheapest (2 UAVs before 32, `none` before the searches): a rate taken
// from them said 38 s left at 49 of 225 runs, which took 2 min 53 s. Instead, each run left is
// costed from the finished runs most like it, and the total divided by the parallelism the
// finished runs show (their summed cost over the wall time they took).
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "study/study_spec.hpp"

namespace uavca {

class TimeLeft {
 public:
  explicit TimeLeft(std::vector<RunKey> pending);
  // A run done, and what it cost its worker (<= 0: unknown, as a remote rank's).
  void finished(const RunKey& key, double cost_s);
  // Seconds left, `elapsed_s` after the first run started; none before a run is done.
  [[nodiscard]] std::optional<double> seconds_left(double elapsed_s) const;
  // The cost a run is expected to take, from the finished ones (exposed for the tests).
  [[nodiscard]] double expected_cost_s(const RunKey& key) const;

 private:
  struct Cost {
    double sum_s = 0.0;
    int runs = 0;
  };
  // A configuration: planner, field and UAV count. The runs left are counted by it, so that an
  // estimate costs a few configurations, not every run of a large grid.
  using Config = std::tuple<std::string, double, int>;
  [[nodiscard]] static Config config_of(const RunKey& key);
  [[nodiscard]] double expected_cost_s(const Config& config) const;
  std::map<Config, Cost> costs_;
  std::map<Config, std::size_t> left_;
  double done_cost_s_ = 0.0;
  std::size_t done_ = 0;
  bool unknown_cost_ = false;
};

}  // namespace uavca
