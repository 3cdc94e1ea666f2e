#include "sim/metrics.hpp"

#include <algorithm>
#include <cmath>

namespace uavca {

double percentile(std::vector<double> samples, double q) {
  if (samples.empty()) return 0.0;
  std::sort(samples.begin(), samples.end());
  const auto rank = std::size_t(std::ceil(q * double(samples.size())));
  return samples[std::clamp<std::size_t>(rank, 1, samples.size()) - 1];
}

}  // namespace uavca
