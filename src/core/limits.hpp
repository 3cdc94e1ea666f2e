#pragma once
// What one run or one study may ask of the machine. uavca runs on inputs nobody here wrote: a
// million UAVs, a field of 10^9 m, a cell of 10^-6 m or a time limit of 10^7 s would allocate
// or loop until the machine dies. Such inputs are refused up front instead, with a message that
// names the limit and how to raise it. The defaults are far above the thesis's studies and the
// 10,000-UAV airspace; $UAVCA_LIMITS raises them, e.g. `UAVCA_LIMITS=uavs=200000,runs=1e8`.
#include <string>
#include <string_view>

namespace uavca {

enum class Limit {
  kUavs,          // UAVs in one scenario
  kFieldM,        // side of the field, metres
  kCellsPerSide,  // field side / cell side: the grid planners key a cell in 16 bits a side
  kTimeS,         // simulated time of one run, seconds
  kTicks,         // simulated time / tick: the iterations of one run
  kTraceSamples,  // UAVs x ticks kept by a trace (tens of bytes each)
  kRuns,          // runs in one study
};

struct Limits {
  double uavs = 100'000;
  double field_m = 1e6;
  double cells_per_side = 65'535;  // also the most it can be raised to
  double time_s = 1e6;
  double ticks = 1e8;
  double trace_samples = 5e7;
  double runs = 1e7;

  [[nodiscard]] double of(Limit which) const;
};

// The limits in force: the defaults, or those installed. The command line installs what
// $UAVCA_LIMITS says (parse_limits) before any work and before any thread starts; no library
// code reads the environment.
[[nodiscard]] const Limits& limits();
void install_limits(const Limits& limits);
// "name=value,name=value" over the defaults; names as in the message (`uavs`, `field_m`, ...).
[[nodiscard]] Limits parse_limits(std::string_view text);
[[nodiscard]] std::string_view limit_name(Limit which);

// Throws InputError "WHAT: VALUE is over the limit of LIMIT (...; raise it with
// UAVCA_LIMITS=NAME=...)" when `value` exceeds the limit in force; a limit at its ceiling says
// what to change instead.
void check_limit(Limit which, double value, std::string_view what);

}  // namespace uavca
