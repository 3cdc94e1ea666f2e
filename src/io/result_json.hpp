#pragma once
// A run's metrics as JSON, with the keys SPEC 8 names.
#include <nlohmann/json.hpp>

#include "sim/metrics.hpp"

namespace uavca {

[[nodiscard]] nlohmann::json metrics_to_json(const RunMetrics& metrics);

}  // namespace uavca
