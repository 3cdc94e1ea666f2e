#pragma once
// The trace file (docs/trace-format.md): the scenario, the parameters, every UAV's flown
// samples in columns, the plans handed to it, the crashes and the metrics, in one JSON document.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sim/metrics.hpp"
#include "sim/preset.hpp"
#include "sim/trace.hpp"
#include "world/scenario.hpp"

namespace uavca {

// Version 2 added `closest_approach`; everything of version 1 is as it was.
inline constexpr int kTraceFormatVersion = 2;

// The closest approach of two UAVs at the trace's samples: the least distance between two UAVs'
// positions at the same tick, each position as the trace writes it (to the millimetre), every
// sample included (the crashed and done ones too). Ties go to the first UAV in scenario order,
// then the second, then the earliest tick. This is what the report's trajectory figure marks;
// the least separation between ticks is the metrics' min_separation_m.
struct SampledApproach {
  std::size_t uav_a = 0;  // scenario indices, uav_a < uav_b
  std::size_t uav_b = 0;
  double time_s = 0.0;  // the tick's time: its index times tick_s
  double distance_m = 0.0;
  Vec2 midpoint_m;  // halfway between the two positions
};
// Nothing when no two UAVs have a sample at the same tick.
[[nodiscard]] std::optional<SampledApproach> closest_sampled_approach(const Trace& trace);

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
