#pragma once
// Parameters of the `mdp` planner (Temizer, Kochenderfer, Kaelbling, "Collision avoidance for
// unmanned aircraft using Markov decision processes", AIAA GNC 2010, doi:10.2514/6.2010-8040;
// thesis 2.2.1): a pairwise encounter model over the intruder's discretised relative state,
// solved offline by value iteration, and the rule that fuses several intruders online.
//
// The parameters down to max_iterations are *model* parameters: they change the solved policy,
// so they are written into the policy file and hashed into the cache name (model_values below).
// The online ones (fusion, route_cost, right_margin, right_of_way) only change how the policy
// is used, and take effect without a new solve.
#include <string_view>
#include <utility>
#include <vector>

#include "core/params.hpp"

namespace uavca {

// How the per-intruder action values are combined (Kochenderfer's utility fusion).
enum class FusionRule {
  kMin,  // the action best against the worst intruder (max-min)
  kSum,  // the action best against all intruders together (max-sum)
};

struct MdpParams {
  // --- the aircraft (thesis ch. 1: the Easy Star at 5 m/s, 22 deg/s); both UAVs of the pair
  double speed_mps = 5.0;
  double turn_rate_dps = 22.0;
  double step_s = 1.0;  // the decision step: the simulator re-asks every step while avoiding
  // --- the state grid: the intruder's position in the own body frame on a square of
  // +-half_width_m at spacing_m (41 x 41 nodes), and its heading relative to the own heading
  // in heading_bins bins (15 deg). 200 m covers the 175 m alert range: every intruder handed
  // over is on the grid. An intruder off the grid is clear of conflict (value 0).
  double half_width_m = 200.0;
  double spacing_m = 10.0;
  int heading_bins = 24;
  // --- the intruder: flies straight at speed_mps, but each step it turns by
  // +-intruder_turn_dps (each side with half of intruder_turn_prob) or holds its heading. Our
  // intruders are UAVs that avoid too and turn toward their goals, at the full turn rate; 0.3
  // is our choice (0.1 gave the same survival over the scenarios below, 0.6 lost a four-way
  // encounter before the right-of-way weighting).
  double intruder_turn_dps = 22.0;
  double intruder_turn_prob = 0.3;
  // --- the rewards (costs, subtracted): conflict_penalty for every step in which the pair
  // comes closer than conflict_m (the detector's 30 m conflict distance), near_miss_penalty,
  // once, for coming closer than near_miss_m (the encounter ends there: absorbing), and
  // turn_cost for each step of a turn (the deviation from the route: small next to the
  // penalties, so the policy turns for any real gain in separation).
  double conflict_m = 30.0;
  double near_miss_m = 10.0;
  double conflict_penalty = 10.0;
  double near_miss_penalty = 1000.0;
  double turn_cost = 0.2;
  // Discount per step: 0.95 weighs what happens in 14 s at one half, the time a head-on pair
  // at 10 m/s needs to close 140 m, so the policy acts on intruders inside the alert range but
  // cares little for where they will be after the encounter.
  double discount = 0.95;
  // Value iteration stops when no value changes by more than this (cost units) in a sweep.
  double tolerance = 1e-6;
  int max_iterations = 10000;

  // --- online use
  // Sum: without the right-of-way weighting below, a ring of 8 UAVs meeting in the middle all
  // crash with min (against the worst intruder of the ring every turn is worse than straight on)
  // and all survive with sum; with it both survive, sum a little farther apart.
  FusionRule fusion = FusionRule::kSum;
  // The route (mdp_planner.hpp): cost per step and per radian that the heading is off the
  // bearing to the goal, so that a UAV that has turned away turns back as soon as the intruders
  // let it. Over generated thesis scenarios (500 m field; seeds 1-30 with 16 UAVs, 1-10 with
  // 32) 1 gave mean deviation ratios of 1.29 and 1.53 (0.5: 1.37, 1.64; 2: 1.26, 1.48) with
  // survival 1.000 and 0.994 (0.5: 1.000, 1.000; 2: 0.996, 1.000); 2 let the head-on pair
  // pass inside the conflict distance.
  double route_cost = 1.0;
  // Rules of the air: a right turn is taken unless a left turn is better by more than this
  // (cost units), so that two UAVs meeting head-on both turn right instead of mirroring each
  // other onto the same side.
  double right_margin = 0.05;
  // Rules of the air: the intruder with the other on its right gives way. Each intruder's
  // safety values are weighted by 1 + right_of_way sin(bearing): more for one to the right,
  // less for one to the left, so that of two UAVs side by side that both want to turn toward
  // each other, the one on the left turns first and the other keeps clear. With route_cost 0.5
  // and 16 UAVs (seeds 1-10), 0.8 kept a ring of 8 UAVs outside the conflict distance (0.5:
  // 26 m, 0: 12 m) and gave a mean deviation ratio of 1.42 (0.5: 1.56, 0: 1.77).
  double right_of_way = 0.8;

  // Throws InputError, naming the key, for a value out of range or a grid that does not fit.
  void validate() const;
  [[nodiscard]] static const ParamTable<MdpParams>& table();
};

// The model parameters, by key, with their exact values, in a fixed order: what the policy file
// records and what its cache name hashes.
[[nodiscard]] std::vector<std::pair<std::string_view, double>> model_values(const MdpParams& p);

}  // namespace uavca
