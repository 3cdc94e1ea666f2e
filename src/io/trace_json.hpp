#pragma once
// The trace file (docs/trace-format.md): the scenario, the parameters, every UAV's flown
// samples in columns, the plans handed to it, the crashes and the metrics, in one JSON document.
#include <string>
#include <string_view>
#include <vector>

#include "sim/metrics.hpp"
#include "sim/preset.hpp"
#include "sim/trace.hpp"
#include "world/scenario.hpp"

namespace uavca {

inline constexpr int kTraceFormatVersion = 1;

[[nodiscard]] std::string trace_to_json(const Scenario& scenario, const Preset& preset,
                                        const RunMetrics& metrics, const Trace& trace);

// What a trace says was flown: each UAV's samples and the crashes, for exports.
struct FlownTrack {
  std::string id;
  std::vector<double> t_s;
  std::vector<Vec2> position_m;
};
struct FlownRun {
  double field_m = 500.0;  // the side of the square field the run was flown in
  std::vector<FlownTrack> uavs;
  std::vector<CrashEvent> crashes;
};

// Whether `text` is a trace (a JSON object with "format": "uavca-trace"); never throws.
[[nodiscard]] bool is_trace(std::string_view text);
// The flown tracks and crashes of a trace; a malformed one is an InputError naming `source`.
[[nodiscard]] FlownRun read_flown_run(std::string_view trace_json, std::string_view source);

}  // namespace uavca
