#include "detect/conflict_detector.hpp"

#include <algorithm>

#include "detect/spatial_grid.hpp"

namespace uavca {

const ParamTable<DetectParams>& DetectParams::table() {
  static const auto t = [] {
    ParamTable<DetectParams> p;
    p.real("lookahead_s", &DetectParams::lookahead_s, "s", 0, 3600,
           "how far ahead closest approaches count as conflicts")
        .real("conflict_distance_m", &DetectParams::conflict_distance_m, "m", 0, 1e5,
              "predicted miss distance below which a pair is in conflict")
        .real("alert_range_m", &DetectParams::alert_range_m, "m", 0, 1e6,
              "intruders inside it are handed to the planner")
        .real("hold_s", &DetectParams::hold_s, "s", 0, 3600,
              "avoidance stays on at least this long once started")
        .real("replan_period_s", &DetectParams::replan_period_s, "s", 0.001, 3600,
              "time between re-plans while avoiding (rounded up to decision steps)");
    return p;
  }();
  return t;
}

bool predicts_conflict(const ClosestApproach& cpa, const DetectParams& params) {
  if (cpa.range_m < params.conflict_distance_m) return true;
  return cpa.tau_s >= 0.0 && cpa.tau_s <= params.lookahead_s &&
         cpa.miss_distance_m < params.conflict_distance_m;
}

namespace {

PairPrediction predict_pair(std::span<const Track> tracks, std::size_t own, std::size_t intruder,
                            const DetectParams& params) {
  PairPrediction p;
  p.own = own;
  p.intruder = intruder;
  p.cpa = closest_approach(tracks[own], tracks[intruder]);
  p.conflict = predicts_conflict(p.cpa, params);
  p.in_alert = p.cpa.range_m <= params.alert_range_m;
  return p;
}

}  // namespace

std::vector<PairPrediction> predict_pairs(std::span<const Track> tracks,
                                          const DetectParams& params) {
  std::vector<PairPrediction> out;
  if (tracks.size() > 1) out.reserve(tracks.size() * (tracks.size() - 1) / 2);
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    for (std::size_t j = i + 1; j < tracks.size(); ++j) {
      out.push_back(predict_pair(tracks, i, j, params));
    }
  }
  return out;
}

bool AvoidanceHold::update(double now_s, bool threat, bool anyone_in_alert,
                           const DetectParams& params) {
  // Small slack so that a hold of exactly k decision steps ends on step k despite rounding.
  constexpr double kSlack_s = 1e-9;
  if (!active_) {
    if (threat) {
      active_ = true;
      hold_until_s_ = now_s + params.hold_s;
    }
    return active_;
  }
  if (now_s + kSlack_s < hold_until_s_) return true;
  // Detection is back on after the hold: a fresh threat re-arms it.
  if (threat) {
    hold_until_s_ = now_s + params.hold_s;
    return true;
  }
  active_ = anyone_in_alert;
  return active_;
}

AlertPicture alert_picture(std::span<const Track> tracks, const DetectParams& params) {
  AlertPicture out;
  out.threat.assign(tracks.size(), 0);
  out.in_alert.resize(tracks.size());
  // Broad phase: only a pair within the alert range (or the conflict distance, if that is
  // wider) can count, so only those pairs are predicted. They come sorted (own, intruder) in
  // index order, as from predict_pairs, so each list is in index order and every result is the
  // all-pairs loop's.
  std::vector<Vec2> positions(tracks.size());
  for (std::size_t i = 0; i < tracks.size(); ++i) positions[i] = tracks[i].position_m;
  const double reach_m = std::max(params.alert_range_m, params.conflict_distance_m);
  for (const IndexPair pair : pairs_within(positions, reach_m)) {
    const PairPrediction p = predict_pair(tracks, pair.first, pair.second, params);
    if (p.cpa.range_m < params.conflict_distance_m) ++out.conflicts;
    if (!p.in_alert) continue;
    out.in_alert[p.own].push_back(p.intruder);
    out.in_alert[p.intruder].push_back(p.own);
    if (p.conflict) out.threat[p.own] = out.threat[p.intruder] = 1;
  }
  return out;
}

}  // namespace uavca
