#pragma once
// Crashes found between samples (SPEC 5): two UAVs closing at 10 m/s move 1 m toward each other
// every 0.1 s tick and can pass through each other between samples, so the check is the
// closest approach of their motions over the tick, not their distance at its ends.
#include <cstddef>
#include <span>
#include <vector>

#include "core/vec2.hpp"
#include "detect/spatial_grid.hpp"
#include "sim/sim_params.hpp"

namespace uavca {

// Least distance between two UAVs moving linearly from a0 to a1 and from b0 to b1 over the
// same interval (the arcs of one 0.1 s tick deviate from chords by millimetres).
[[nodiscard]] double min_distance_over_tick(Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1);

// How close two UAVs came over a tick as `rule` measures it: at its end (kSampled), else over
// the whole tick.
[[nodiscard]] double separation_over_tick(CrashRule rule, Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1);

// A pair of UAVs and how close they came over a tick (separation_over_tick).
struct PairSeparation {
  IndexPair pair;
  double separation_m = 0.0;
};

// Every pair (i < j, sorted by i, then j) of UAVs flying from start_m[k] to end_m[k] whose
// separation over the tick, as `rule` measures it, is below reach_m, with it: what a loop over
// all pairs keeping those below reach_m gives, in the same order. The broad phase looks for
// pairs within reach_m at the tick's end, widened by twice the farthest any UAV moved (the
// separation over the tick is never less than the end distance minus both movements).
// reach_m >= 0 and finite; start_m and end_m the same length.
[[nodiscard]] std::vector<PairSeparation> pairs_closer_than(CrashRule rule,
                                                            std::span<const Vec2> start_m,
                                                            std::span<const Vec2> end_m,
                                                            double reach_m);

// The least separation over the tick of any pair of the UAVs (infinity for fewer than two),
// exactly the minimum over all pairs: the broad phase with a reach starting at first_reach_m
// (> 0) and growing until the closest pair lies inside it.
[[nodiscard]] double least_separation(CrashRule rule, std::span<const Vec2> start_m,
                                      std::span<const Vec2> end_m, double first_reach_m);

// One tick's motion of the UAVs still flying: which they are (their index in the run) and
// where each flew from and to.
struct TickMotion {
  std::vector<std::size_t> uav;
  std::vector<Vec2> start_m;
  std::vector<Vec2> end_m;

  void add(std::size_t uav_index, Vec2 from_m, Vec2 to_m) {
    uav.push_back(uav_index);
    start_m.push_back(from_m);
    end_m.push_back(to_m);
  }
};

// The pairs of a tick's UAVs that came closer over it than floor_m (>= 0: a crash or conflict
// distance), or than least_separation_m, the least separation so far, as their indices in the
// run (i < j, in the all-pairs loop's order). Only these can add a crash or a conflict or lower
// the least separation, so a tick looks at no others. least_separation_m is kept here: found
// exactly on first use (while it is infinite) and lowered by every pair found.
[[nodiscard]] std::vector<PairSeparation> tick_close_pairs(CrashRule rule, const TickMotion& motion,
                                                           double floor_m,
                                                           double& least_separation_m);

}  // namespace uavca
