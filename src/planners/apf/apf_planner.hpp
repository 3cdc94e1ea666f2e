#pragma once
// `apf`: artificial potential fields (Khatib 1986, doi:10.1177/027836498600500106; thesis 2.4).
// The goal attracts, every intruder inside the influence distance repels with Khatib's FIRAS
// force, and the UAV turns toward the resultant within its turn-rate limit. A velocity policy:
// each call commands the heading for the next decision step, and the simulator asks again at
// the next; its work is the force terms it summed, one per intruder.
#include "plan/velocity_policy.hpp"
#include "planners/apf/apf_params.hpp"

namespace uavca {

// The summed repulsion of the request's intruders, each taken at the pair's closest approach
// within params.lead_s, with the right-of-way tie-break.
[[nodiscard]] Vec2 apf_repulsion(const PolicyRequest& request, const ApfParams& params);
// Attraction plus repulsion: the force the UAV turns toward.
[[nodiscard]] Vec2 apf_resultant(const PolicyRequest& request, const ApfParams& params);

class ApfPlanner final : public VelocityPolicy {
 public:
  // Throws InputError for parameters outside their table's ranges.
  explicit ApfPlanner(const ApfParams& params);
  [[nodiscard]] PolicyResult command(const PolicyRequest& request) override;
  [[nodiscard]] std::string_view work_unit() const override { return "force terms"; }

 private:
  ApfParams params_;
};

}  // namespace uavca
