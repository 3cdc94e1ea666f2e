#pragma once
// `pca`: geometric resolution at the point of closest approach (thesis 2.1.2; Krozel and Peters
// 1997; Park 2008). Every decision step:
//  1) each intruder in conflict (closing, missing by less than the separation, and meeting
//     within the lookahead or already near; ConflictCriteria) gets the velocity change that
//     grows its miss vector to the separation (miss_vector_resolution.hpp), the own's share of
//     it: half against a cooperative intruder, all of it against a non-cooperative one
//     (Krozel and Peters's split), which is then also taken on earlier (PcaParams::criteria);
//  2) several conflicts: the changes are summed. Each is sized by its own geometry, so the
//     urgent ones (short tau, small miss) weigh most; the sum is O(N) with no ordering to
//     break ties on, and it keeps symmetric encounters symmetric (a ring of UAVs all turn
//     right into a roundabout). What the sum leaves unresolved is seen again one step later;
//  3) the own's velocity plus the change is made flyable: its direction, reached at the
//     turn-rate limit over one step, at constant speed;
//  4) with no conflict left, back to the route: the turn toward the goal (the next waypoint),
//     as far of it as keeps the separation from every intruder flying on as it does now
//     (halved a few times), so that coming back does not undo the resolution.
// A velocity policy: it commands one heading for the next decision step (flyable_command.hpp),
// held for three steps so that the 10 m pure-pursuit look-ahead stays on it for the whole step,
// and the simulator asks again at the next. Its work is the closest approaches it computed.
// Decision time is O(N) in the intruders, with no allocation.
#include <cstddef>

#include "plan/velocity_policy.hpp"
#include "planners/pca/pca_params.hpp"

namespace uavca {

struct PcaResolution {
  std::size_t conflicts = 0;  // intruders in conflict
  Vec2 change_mps;            // the summed velocity change, the own's shares
};

// The own's part of a resolution with intruder `i` of the request: all of it against a
// non-cooperative intruder, `cooperative_share` otherwise (and with no intents shared).
[[nodiscard]] double own_share(const PolicyRequest& request, std::size_t i,
                               const PcaParams& params);

// Steps 1 and 2 above, from the request's own and intruder tracks.
[[nodiscard]] PcaResolution combined_resolution(const PolicyRequest& request,
                                                const PcaParams& params);

// Whether flying `heading_rad` at the UAV's speed leaves every intruder, flying on as it does
// now, out of conflict (the criteria of step 1).
[[nodiscard]] bool keeps_separation(const PolicyRequest& request, const PcaParams& params,
                                    double heading_rad);

class PcaPlanner final : public VelocityPolicy {
 public:
  // Throws InputError for parameters outside their table's ranges.
  explicit PcaPlanner(const PcaParams& params);
  [[nodiscard]] PolicyResult command(const PolicyRequest& request) override;
  [[nodiscard]] std::string_view work_unit() const override { return "closest approaches"; }

 private:
  struct Return {
    double turn_rad = 0.0;
    int checks = 0;  // headings checked with keeps_separation
  };
  // Step 4: the turn back toward the goal.
  [[nodiscard]] Return return_turn(const PolicyRequest& request, double max_turn_rad) const;

  PcaParams params_;
};

}  // namespace uavca
