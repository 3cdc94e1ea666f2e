#pragma once
// Conflict detection as the thesis runs it (3.2, 3.3; SPEC 3): every UAV predicts every other
// with constant velocity; a conflict is predicted when the closest approach falls inside the
// lookahead and closer than the conflict distance (or the pair is already that close), for an
// intruder inside the alert range. Avoidance, once started, is held for the hold time and while
// anyone stays inside the alert range.
#include <cstddef>
#include <span>
#include <vector>

#include "core/params.hpp"
#include "detect/cpa.hpp"

namespace uavca {

struct DetectParams {
  double lookahead_s = 35.0;          // TCAS's response time (thesis 3.2.2)
  double conflict_distance_m = 30.0;  // 6 cells of 5 m
  double alert_range_m = 175.0;       // distance flown in the lookahead at 5 m/s
  double hold_s = 35.0;               // "the collision detection function is stopped for 35 s"
  double replan_period_s = 1.0;       // re-plan every decision step while avoiding

  [[nodiscard]] static const ParamTable<DetectParams>& table();
};

struct PairPrediction {
  std::size_t own = 0;
  std::size_t intruder = 0;
  ClosestApproach cpa;
  bool conflict = false;  // predicted loss of the conflict distance within the lookahead
  bool in_alert = false;  // intruder inside the alert range
};

[[nodiscard]] bool predicts_conflict(const ClosestApproach& cpa, const DetectParams& params);

// Every unordered pair (own < intruder) of the tracks, in index order.
[[nodiscard]] std::vector<PairPrediction> predict_pairs(std::span<const Track> tracks,
                                                        const DetectParams& params);

// What one snapshot of the airspace says to each track's UAV: the simulator and the live link
// both act on it.
struct AlertPicture {
  // A conflict predicted with an intruder inside the alert range.
  std::vector<char> threat;
  // The tracks inside each one's alert range, in index order: a planner sees the same
  // intruders in the same order on every run.
  std::vector<std::vector<std::size_t>> in_alert;
  int conflicts = 0;  // pairs whose closest approach comes within the conflict distance
};

// Predicts only the pairs within the alert range (or the conflict distance, if wider), found
// by the broad phase (detect/spatial_grid.hpp): about linear in the tracks, and exactly what
// predicting every pair gives.
[[nodiscard]] AlertPicture alert_picture(std::span<const Track> tracks, const DetectParams& params);

// The avoidance state of one UAV over time: the 35 s hold of thesis 3.3.
class AvoidanceHold {
 public:
  // Called once per decision step; `threat`: a conflict predicted with an intruder in the alert
  // range; `anyone_in_alert`: any UAV inside the alert range. Returns whether avoidance is on.
  bool update(double now_s, bool threat, bool anyone_in_alert, const DetectParams& params);
  [[nodiscard]] bool active() const { return active_; }

 private:
  bool active_ = false;
  double hold_until_s_ = 0.0;
};

}  // namespace uavca
