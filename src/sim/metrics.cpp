#include "sim/metrics.hpp"

#include <algorithm>
#include <cmath>

namespace uavca {

double to_written_time_s(double time_s) { return std::round(time_s * 1e9) / 1e9; }

std::optional<double> pooled_deviation_ratio(const std::vector<UavOutcome>& uavs) {
  double flown = 0.0, straight = 0.0;
  for (const UavOutcome& u : uavs) {
    if (!u.deviation_ratio) continue;
    flown += *u.deviation_ratio * u.straight_length_m;
    straight += u.straight_length_m;
  }
  if (!(straight > 0.0)) return std::nullopt;
  return flown / straight;
}

double percentile(std::vector<double> samples, double q) {
  if (samples.empty()) return 0.0;
  std::sort(samples.begin(), samples.end());
  const auto rank = std::size_t(std::ceil(q * double(samples.size())));
  return samples[std::clamp<std::size_t>(rank, 1, samples.size()) - 1];
}

}  // namespace uavca
