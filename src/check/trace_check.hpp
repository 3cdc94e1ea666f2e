#pragma once
// An independent checker of runs (SPEC 3 and 5), from their traces (docs/trace-format.md):
// everything the trace's metrics claim is recomputed from the recorded samples alone, by code
// that shares nothing with the simulator, the detector or the planners (this module links only
// uavca::core and nlohmann_json), and every disagreement is reported.
//
// Recomputed: the least separation (between samples too, the motion over a tick taken as a
// straight chord at constant speed), the conflict metric at every decision step (or every tick
// under crash_rule=sampled), the closest-approach predictions that start and end avoidance,
// the crashes under the trace's crash rule, which UAVs crashed and when, every tick's turn
// (never above the UAV's max turn rate) and distance (its speed times the tick), the distance
// flown, the deviation ratios, the missions completed and the run's duration, each waypoint
// counted as reached (where the rule allows it, at the miss distance recorded, none that it
// surely counts left out), and the planner calls and fallbacks (at decision steps of UAVs
// avoiding, numbering what the metrics say, each plan among them), and the closest approach at
// the samples (version 2 traces).
#include <cstddef>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace uavca {

// One way in which the trace's record and the samples disagree.
struct Disagreement {
  std::string metric;      // e.g. "conflicts", "uavs[u3].distance_flown_m", "crash u1-u5"
  std::string recorded;    // what the trace says (its metrics, or the UAV's recorded limit)
  std::string recomputed;  // what the samples say
  std::string tolerance;   // how far apart the two may be, and in what
};

// "metric: recorded R, recomputed C (tolerance: T)", one line.
[[nodiscard]] std::string to_text(const Disagreement& d);

struct TraceCheck {
  std::size_t uavs = 0;
  std::size_t samples = 0;
  std::size_t ticks = 0;            // UAV ticks flown
  std::size_t decision_steps = 0;   // decision steps replayed
  std::size_t crash_events = 0;     // as recomputed
  std::size_t predicted_pairs = 0;  // pair-steps of a surely predicted conflict (SPEC 3)
  // The least separation between ticks included, whatever the crash rule measures.
  double min_separation_continuous_m = 0.0;
  std::vector<Disagreement> disagreements;

  [[nodiscard]] bool agrees() const { return disagreements.empty(); }
};

// Checks a parsed trace. A trace that is not one, or lacks what the check reads, is an
// InputError naming `source`.
[[nodiscard]] TraceCheck check_trace(const nlohmann::json& trace, std::string_view source);
// The same from the trace's text.
[[nodiscard]] TraceCheck check_trace_text(std::string_view trace_json, std::string_view source);

}  // namespace uavca
