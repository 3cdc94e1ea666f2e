#pragma once
// The judge phase's bookkeeping: what a run measures (sim/metrics.hpp) and, when asked for, its
// trace, as the World reports events to it. The one place a metric is added up.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "plan/planner.hpp"
#include "sim/metrics.hpp"
#include "sim/trace.hpp"

namespace uavca {

class MetricsRecorder {
 public:
  MetricsRecorder(std::string planner, CrashRule rule, std::size_t uavs, bool trace, double tick_s);

  // The run's planner is a velocity policy whose work is counted in `work_unit`: the run counts
  // policy work instead of search nodes.
  void counts_policy_work(std::string work_unit);
  // A planner's answer for UAV `uav` at `now_s`, `elapsed_ms` after it was asked, and, for a
  // velocity policy, its work (a path planner's is result.nodes_expanded).
  void plan(double now_s, std::size_t uav, UavOutcome& outcome, const PlanResult& result,
            std::optional<std::size_t> policy_work, double elapsed_ms);
  // A plan handed to the UAV's autopilot, from where it was (for the trace).
  void plan_flown(double now_s, std::size_t uav, PlanStatus status, std::vector<Vec2> path_m,
                  CellsByStep dangerous_cells_by_step);
  void conflicts(double time_s, int pairs);
  void crash(double time_s, const std::string& a, const std::string& b, Vec2 midpoint_m,
             double distance_m);
  void boundary_clamp() { ++metrics_.boundary_clamps; }
  // Where UAV `uav` is at `time_s`; after it has left the airspace one last sample marks how.
  void sample(double time_s, std::size_t uav, const Pose& pose, UavPhase phase);

  [[nodiscard]] bool tracing() const { return trace_.has_value(); }
  [[nodiscard]] const RunMetrics& so_far() const { return metrics_; }

  // The run's metrics from its UAVs' outcomes; the recorder is spent.
  [[nodiscard]] std::pair<RunMetrics, std::optional<Trace>> finish(std::vector<UavOutcome> uavs,
                                                                   double duration_s,
                                                                   double least_separation_m);

 private:
  RunMetrics metrics_;
  std::vector<double> plan_times_ms_;
  std::optional<Trace> trace_;
};

}  // namespace uavca
