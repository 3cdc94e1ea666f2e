#pragma once
// One finished run of a study: its key, the number its scenario was made from, and its metrics.
#include <cstdint>

#include "sim/metrics.hpp"
#include "study/study_spec.hpp"

namespace uavca {

struct RunRecord {
  RunKey key;
  std::uint64_t scenario_seed = 0;  // or a given scenario's digest
  RunMetrics metrics;
  // What the run cost its worker, wall seconds: for the time-left estimate only, never stored
  // (0 when unknown: a run of another MPI rank).
  double cost_s = 0.0;
};

}  // namespace uavca
