#pragma once
// A run's metrics as JSON, with the keys SPEC 8 names.
#include <nlohmann/json.hpp>

#include "sim/metrics.hpp"

namespace uavca {

[[nodiscard]] nlohmann::json metrics_to_json(const RunMetrics& metrics);
// The inverse of metrics_to_json (for runs shipped between processes); InputError if malformed.
[[nodiscard]] RunMetrics metrics_from_json(const nlohmann::json& j);

}  // namespace uavca
