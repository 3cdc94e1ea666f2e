#include "sim/metrics_recorder.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace uavca {

MetricsRecorder::MetricsRecorder(std::string planner, CrashRule rule, std::size_t uavs, bool trace,
                                 double tick_s) {
  metrics_.planner = std::move(planner);
  metrics_.crash_rule = rule;
  metrics_.uav_count = int(uavs);
  if (trace) {
    trace_.emplace();
    trace_->tick_s = tick_s;
    trace_->samples.resize(uavs);
  }
}

void MetricsRecorder::counts_policy_work(std::string work_unit) {
  metrics_.nodes_expanded.reset();
  metrics_.policy_work = 0;
  metrics_.policy_work_unit = std::move(work_unit);
}

void MetricsRecorder::plan(double now_s, std::size_t uav, UavOutcome& outcome,
                           const PlanResult& result, std::optional<std::size_t> policy_work,
                           double elapsed_ms) {
  plan_times_ms_.push_back(elapsed_ms);
  ++metrics_.planner_calls;
  ++outcome.planner_calls;
  if (policy_work) {
    metrics_.policy_work = metrics_.policy_work.value_or(0) + std::int64_t(*policy_work);
  } else {
    metrics_.nodes_expanded =
        metrics_.nodes_expanded.value_or(0) + std::int64_t(result.nodes_expanded);
  }
  if (trace_) trace_->calls.push_back({now_s, uav, result.status});
  if (is_fallback(result.status)) {
    ++metrics_.fallbacks;
    ++outcome.fallbacks;
  }
}

void MetricsRecorder::plan_flown(double now_s, std::size_t uav, PlanStatus status,
                                 std::vector<Vec2> path_m, CellsByStep dangerous_cells_by_step) {
  if (!trace_) return;
  trace_->plans.push_back(
      {now_s, uav, status, std::move(path_m), std::move(dangerous_cells_by_step)});
}

void MetricsRecorder::conflicts(double time_s, int pairs) {
  metrics_.conflicts += pairs;
  if (trace_ && pairs > 0) trace_->conflicts.push_back({time_s, pairs});
}

void MetricsRecorder::crash(double time_s, const std::string& a, const std::string& b,
                            Vec2 midpoint_m, double distance_m) {
  metrics_.crash_events.push_back({time_s, a, b, midpoint_m, distance_m});
}

void MetricsRecorder::sample(double time_s, std::size_t uav, const Pose& pose, UavPhase phase) {
  if (!trace_) return;
  auto& samples = trace_->samples[uav];
  if (!samples.empty() &&
      (samples.back().phase == UavPhase::kCrashed || samples.back().phase == UavPhase::kDone)) {
    return;
  }
  samples.push_back({time_s, pose.position, pose.heading_rad, phase});
}

std::pair<RunMetrics, std::optional<Trace>> MetricsRecorder::finish(std::vector<UavOutcome> uavs,
                                                                    double duration_s,
                                                                    double least_separation_m) {
  metrics_.duration_s = duration_s;
  metrics_.min_separation_m = least_separation_m;
  double ratio_sum = 0.0;
  double time_sum = 0.0;
  for (UavOutcome& o : uavs) {
    if (o.crashed) ++metrics_.crashed_uavs;
    if (o.completed) {
      ++metrics_.missions_completed;
      time_sum += *o.completion_time_s;
      if (o.straight_length_m > 0.0) {
        // What it was short of its last waypoint on reaching it is added back, so that
        // straight flight scores 1.
        const double short_of_last_m = o.waypoint_passes.back().miss_m;
        o.deviation_ratio = (o.distance_flown_m + short_of_last_m) / o.straight_length_m;
        ratio_sum += *o.deviation_ratio;
        metrics_.deviation_ratio_max =
            std::max(metrics_.deviation_ratio_max.value_or(0.0), *o.deviation_ratio);
      }
    }
  }
  metrics_.uavs = std::move(uavs);
  metrics_.crashes = int(metrics_.crash_events.size());
  const int ratios =
      int(std::count_if(metrics_.uavs.begin(), metrics_.uavs.end(),
                        [](const UavOutcome& o) { return o.deviation_ratio.has_value(); }));
  if (ratios > 0) metrics_.deviation_ratio_mean = ratio_sum / ratios;
  metrics_.deviation_ratio_pooled = pooled_deviation_ratio(metrics_.uavs);
  if (metrics_.missions_completed > 0) {
    metrics_.time_to_complete_s_mean = to_written_time_s(time_sum / metrics_.missions_completed);
  }
  metrics_.survival_rate =
      metrics_.uav_count > 0
          ? double(metrics_.uav_count - metrics_.crashed_uavs) / metrics_.uav_count
          : 1.0;
  metrics_.plan_time_ms_p50 = percentile(plan_times_ms_, 0.50);
  metrics_.plan_time_ms_p99 = percentile(plan_times_ms_, 0.99);
  metrics_.plan_time_ms_max = percentile(plan_times_ms_, 1.0);
  return {std::move(metrics_), std::move(trace_)};
}

}  // namespace uavca
