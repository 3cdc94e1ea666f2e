#pragma once
// The trace file (docs/trace-format.md): the scenario, the parameters, every UAV's flown
// samples in columns, the plans handed to it, the crashes and the metrics, in one JSON document.
#include <string>

#include "sim/metrics.hpp"
#include "sim/preset.hpp"
#include "sim/trace.hpp"
#include "world/scenario.hpp"

namespace uavca {

inline constexpr int kTraceFormatVersion = 1;

[[nodiscard]] std::string trace_to_json(const Scenario& scenario, const Preset& preset,
                                        const RunMetrics& metrics, const Trace& trace);

}  // namespace uavca
