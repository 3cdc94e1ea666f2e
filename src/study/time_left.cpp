#include "study/time_left.hpp"

#include <cmath>
#include <limits>

namespace uavca {

TimeLeft::TimeLeft(std::vector<RunKey> pending) {
  for (auto& k : pending) {
    const std::string id = k.id();
    left_.emplace(id, std::move(k));
  }
}

void TimeLeft::finished(const RunKey& key, double cost_s) {
  left_.erase(key.id());
  ++done_;
  if (!(cost_s > 0.0)) {
    unknown_cost_ = true;
    return;
  }
  Cost& c = costs_[{key.planner, key.field_m, key.uavs}];
  c.sum_s += cost_s;
  ++c.runs;
  done_cost_s_ += cost_s;
}

double TimeLeft::expected_cost_s(const RunKey& key) const {
  // The same configuration's mean; else the same planner's nearest UAV count, scaled by the
  // square of the count (detection and most planners weigh every pair), preferring the same
  // field; else every run's cost per UAV squared.
  if (const auto it = costs_.find({key.planner, key.field_m, key.uavs}); it != costs_.end()) {
    return it->second.sum_s / it->second.runs;
  }
  const auto scaled = [&](bool same_field) -> std::optional<double> {
    std::optional<double> best;
    double best_gap = std::numeric_limits<double>::infinity();
    for (const auto& [config, cost] : costs_) {
      const auto& [planner, field, uavs] = config;
      if (planner != key.planner || (same_field && field != key.field_m)) continue;
      const double gap = std::abs(std::log(double(uavs) / double(key.uavs)));
      if (gap < best_gap) {
        best_gap = gap;
        const double ratio = double(key.uavs) / double(uavs);
        best = cost.sum_s / cost.runs * ratio * ratio;
      }
    }
    return best;
  };
  if (const auto c = scaled(true)) return *c;
  if (const auto c = scaled(false)) return *c;
  double per_pair = 0.0;
  int runs = 0;
  for (const auto& [config, cost] : costs_) {
    const double n = double(std::get<2>(config));
    per_pair += cost.sum_s / (n * n);
    runs += cost.runs;
  }
  if (runs == 0) return 0.0;
  return per_pair / double(costs_.size()) * double(key.uavs) * double(key.uavs);
}

std::optional<double> TimeLeft::seconds_left(double elapsed_s) const {
  if (done_ == 0 || !(elapsed_s > 0.0)) return std::nullopt;
  if (left_.empty()) return 0.0;
  if (unknown_cost_ || !(done_cost_s_ > 0.0)) {
    // Some runs' costs are unknown: the plain rate.
    return double(left_.size()) * elapsed_s / double(done_);
  }
  double cost = 0.0;
  for (const auto& [id, key] : left_) cost += expected_cost_s(key);
  const double parallelism = done_cost_s_ / elapsed_s;
  return cost / parallelism;
}

}  // namespace uavca
