#include "study/time_left.hpp"

#include <cmath>
#include <limits>

namespace uavca {

TimeLeft::Config TimeLeft::config_of(const RunKey& key) {
  return {key.planner, key.field_m, key.uavs};
}

TimeLeft::TimeLeft(std::vector<RunKey> pending) {
  for (const auto& k : pending) ++left_[config_of(k)];
}

void TimeLeft::finished(const RunKey& key, double cost_s) {
  if (const auto it = left_.find(config_of(key)); it != left_.end() && --it->second == 0) {
    left_.erase(it);
  }
  ++done_;
  if (!(cost_s > 0.0)) {
    unknown_cost_ = true;
    return;
  }
  Cost& c = costs_[config_of(key)];
  c.sum_s += cost_s;
  ++c.runs;
  done_cost_s_ += cost_s;
}

double TimeLeft::expected_cost_s(const RunKey& key) const {
  return expected_cost_s(config_of(key));
}

double TimeLeft::expected_cost_s(const Config& config) const {
  // The same configuration's mean; else the same planner's nearest UAV count, scaled by the
  // square of the count (detection and most planners weigh every pair), preferring the same
  // field; else every run's cost per UAV squared.
  if (const auto it = costs_.find(config); it != costs_.end()) {
    return it->second.sum_s / it->second.runs;
  }
  // Named, not bound: clang before 16 cannot capture a structured binding in a lambda.
  const std::string& key_planner = std::get<0>(config);
  const double key_field = std::get<1>(config);
  const int key_uavs = std::get<2>(config);
  const auto scaled = [&](bool same_field) -> std::optional<double> {
    std::optional<double> best;
    double best_gap = std::numeric_limits<double>::infinity();
    for (const auto& [known, cost] : costs_) {
      const auto& [planner, field, uavs] = known;
      if (planner != key_planner || (same_field && field != key_field)) continue;
      const double gap = std::abs(std::log(double(uavs) / double(key_uavs)));
      if (gap < best_gap) {
        best_gap = gap;
        const double ratio = double(key_uavs) / double(uavs);
        best = cost.sum_s / cost.runs * ratio * ratio;
      }
    }
    return best;
  };
  if (const auto c = scaled(true)) return *c;
  if (const auto c = scaled(false)) return *c;
  if (costs_.empty()) return 0.0;
  double per_pair = 0.0;
  for (const auto& [known, cost] : costs_) {
    const double n = double(std::get<2>(known));
    per_pair += cost.sum_s / cost.runs / (n * n);
  }
  return per_pair / double(costs_.size()) * double(key_uavs) * double(key_uavs);
}

std::optional<double> TimeLeft::seconds_left(double elapsed_s) const {
  if (done_ == 0 || !(elapsed_s > 0.0)) return std::nullopt;
  if (left_.empty()) return 0.0;
  if (unknown_cost_ || !(done_cost_s_ > 0.0)) {
    // Some runs' costs are unknown: the plain rate.
    std::size_t runs = 0;
    for (const auto& [config, n] : left_) runs += n;
    return double(runs) * elapsed_s / double(done_);
  }
  double cost = 0.0;
  for (const auto& [config, runs] : left_) cost += double(runs) * expected_cost_s(config);
  const double parallelism = done_cost_s_ / elapsed_s;
  return cost / parallelism;
}

}  // namespace uavca
