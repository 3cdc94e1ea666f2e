#pragma once
// The judge phase's crash rules (SPEC 5), one class each: when a rule looks (at decision steps,
// at every tick), what it calls a crash, whether it counts conflicts itself, and how it orders
// them against the waypoints reached. Every rule also keeps the least separation of the run as
// the run's separation model measures it.
#include <cstddef>
#include <limits>
#include <memory>
#include <span>
#include <vector>

#include "detect/conflict_detector.hpp"
#include "sim/crash_check.hpp"
#include "sim/sim_params.hpp"
#include "sim/testbed_geometry.hpp"
#include "world/field.hpp"

namespace uavca {

// Two UAVs (their indices in the run, a < b) and how close they came.
struct PairContact {
  std::size_t a = 0;
  std::size_t b = 0;
  double distance_m = 0.0;
};

// A UAV still flying, at a decision step: where it is, and which cell it was in at the last.
struct CellVisit {
  std::size_t uav = 0;
  Cell cell;
  Cell last_cell;
  Vec2 position_m;
};

struct TickVerdict {
  std::vector<PairContact> crashes;  // in the all-pairs loop's order
  int conflicts = 0;                 // counted by the rule itself (conflicts_per_tick())
};

class CrashJudge {
 public:
  virtual ~CrashJudge() = default;
  // The crashes found at a decision step from the UAVs still flying (in index order).
  [[nodiscard]] virtual std::vector<PairContact> at_step(std::span<const CellVisit>) { return {}; }
  // The crashes (and, under conflicts_per_tick(), conflicts) of one tick's motion; lowers the
  // least separation.
  [[nodiscard]] virtual TickVerdict over_tick(const TickMotion& motion) = 0;
  // Whether this rule counts conflicts at every tick (the test bed's evaluator) rather than
  // taking the detector's count at each decision step.
  [[nodiscard]] virtual bool conflicts_per_tick() const { return false; }
  // Whether a tick's waypoints are reached before its crashes are judged (the evaluator's
  // order: a plane's last waypoint and its collision can fall in one update).
  [[nodiscard]] virtual bool waypoints_first() const { return false; }

  // Least distance between any two airborne UAVs so far; infinite until two have flown a tick.
  [[nodiscard]] double least_separation_m() const { return least_m_; }

 protected:
  CrashJudge(CrashRule rule, Separation separation, TestbedGeometry earth)
      : rule_(rule), separation_(separation), earth_(earth) {}
  // Every pair of the tick closer than floor_m, or than the least separation so far, with its
  // separation as the run's separation model measures it; lowers the least separation.
  [[nodiscard]] std::vector<PairSeparation> close_pairs(const TickMotion& motion, double floor_m);

 private:
  CrashRule rule_;
  Separation separation_;
  TestbedGeometry earth_;  // where the field lies, for separation=haversine
  double least_m_ = std::numeric_limits<double>::infinity();
  // The local metres' least separation, which the broad phase keeps under the haversine.
  double planar_least_m_ = std::numeric_limits<double>::infinity();
};

// The judge of sim.crash_rule.
[[nodiscard]] std::unique_ptr<CrashJudge> make_crash_judge(const SimParams& sim,
                                                           const DetectParams& detect,
                                                           const TestbedGeometry& earth);

}  // namespace uavca
