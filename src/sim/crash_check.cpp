#include "sim/crash_check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace uavca {

double min_distance_over_tick(Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1) {
  const Vec2 r0 = b0 - a0;
  const Vec2 dr = (b1 - a1) - r0;
  const double dd = norm2(dr);
  const double s = dd > 0.0 ? std::clamp(-dot(r0, dr) / dd, 0.0, 1.0) : 0.0;
  return norm(r0 + dr * s);
}

double separation_over_tick(CrashRule rule, Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1) {
  return rule == CrashRule::kSampled ? distance(a1, b1) : min_distance_over_tick(a0, a1, b0, b1);
}

namespace {

// The broad phase's radius for a reach: the reach plus twice the farthest movement, with a
// margin (relative and absolute) far above the rounding of the separations near the reach.
[[nodiscard]] double broad_radius_m(std::span<const Vec2> start_m, std::span<const Vec2> end_m,
                                    double reach_m) {
  constexpr double kRelativeMargin = 1e-6;
  constexpr double kAbsoluteMargin_m = 1e-6;
  double moved2_m2 = 0.0;  // squared: one square root, not one per UAV
  for (std::size_t k = 0; k < start_m.size(); ++k) {
    moved2_m2 = std::max(moved2_m2, norm2(end_m[k] - start_m[k]));
  }
  return (reach_m + 2.0 * std::sqrt(moved2_m2)) * (1.0 + kRelativeMargin) + kAbsoluteMargin_m;
}

}  // namespace

std::vector<PairSeparation> pairs_closer_than(CrashRule rule, std::span<const Vec2> start_m,
                                              std::span<const Vec2> end_m, double reach_m) {
  std::vector<PairSeparation> out;
  for (const IndexPair p : pairs_within(end_m, broad_radius_m(start_m, end_m, reach_m))) {
    const double d = separation_over_tick(rule, start_m[p.first], end_m[p.first], start_m[p.second],
                                          end_m[p.second]);
    if (d < reach_m) out.push_back({p, d});
  }
  return out;
}

double least_separation(CrashRule rule, std::span<const Vec2> start_m, std::span<const Vec2> end_m,
                        double first_reach_m) {
  // Each miss grows the reach fourfold, or to the least separation found, after which the
  // next round is sure to find the least.
  constexpr double kGrowth = 4.0;
  const std::size_t n = end_m.size();
  const std::size_t all_pairs = n < 2 ? 0 : n * (n - 1) / 2;
  double reach_m = first_reach_m;
  for (;;) {
    const auto candidates = pairs_within(end_m, broad_radius_m(start_m, end_m, reach_m));
    double least_m = std::numeric_limits<double>::infinity();
    for (const IndexPair p : candidates) {
      least_m = std::min(least_m, separation_over_tick(rule, start_m[p.first], end_m[p.first],
                                                       start_m[p.second], end_m[p.second]));
    }
    // Every pair left out is farther than the reach over the whole tick.
    if (least_m <= reach_m || candidates.size() == all_pairs) return least_m;
    reach_m = std::isfinite(least_m) ? least_m : std::max(1.0, reach_m * kGrowth);
  }
}

std::vector<PairSeparation> tick_close_pairs(CrashRule rule, const TickMotion& motion,
                                             double floor_m, double& least_separation_m) {
  if (motion.uav.size() < 2) return {};
  if (!std::isfinite(least_separation_m)) {
    least_separation_m =
        least_separation(rule, motion.start_m, motion.end_m, std::max(1.0, floor_m));
  }
  auto pairs =
      pairs_closer_than(rule, motion.start_m, motion.end_m, std::max(least_separation_m, floor_m));
  for (PairSeparation& p : pairs) {
    least_separation_m = std::min(least_separation_m, p.separation_m);
    p.pair = {motion.uav[p.pair.first], motion.uav[p.pair.second]};
  }
  return pairs;
}

}  // namespace uavca
