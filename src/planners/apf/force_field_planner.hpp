#pragma once
// `force-field`: the force field method (thesis 2.4.2; Wang, Liu and Dissanayake). Every UAV
// carries an elliptical field (elliptical_field.hpp) along its velocity, reaching further ahead
// than behind; the goal attracts, and a UAV is repelled by every field it is inside and by every
// intruder inside its own field. Own field grows as the UAV nears its waypoint, as the thesis
// describes ("the artificial field increases in size to ward off other robots"): an intruder's
// field keeps its base size, since a UAV's detector knows where an intruder is and how it moves,
// not where it is going. A velocity policy like `apf`: one decision step at a time, its work
// the force terms it summed, one per intruder.
#include "plan/velocity_policy.hpp"
#include "planners/apf/elliptical_field.hpp"
#include "planners/apf/force_field_params.hpp"

namespace uavca {

// How much own field is grown at `goal_distance_m` from the waypoint (1: not at all).
[[nodiscard]] double goal_growth_scale(double goal_distance_m, const ForceFieldParams& params);
// The UAV's own field for this request, grown by its goal distance.
[[nodiscard]] EllipticalField own_field(const PolicyRequest& request,
                                        const ForceFieldParams& params);
// The field an intruder carries, seen by the own UAV (base size).
[[nodiscard]] EllipticalField intruder_field(const Track& intruder, const ForceFieldParams& params);
// gain * (1/rho - 1) / rho^2 inside a field (rho < 1), zero outside.
[[nodiscard]] double field_magnitude(double elliptical_distance, double gain);

// The summed repulsion of the request's intruders, with the right-of-way tie-break.
[[nodiscard]] Vec2 force_field_repulsion(const PolicyRequest& request,
                                         const ForceFieldParams& params);
[[nodiscard]] Vec2 force_field_resultant(const PolicyRequest& request,
                                         const ForceFieldParams& params);

class ForceFieldPlanner final : public VelocityPolicy {
 public:
  // Throws InputError for parameters outside their table's ranges.
  explicit ForceFieldPlanner(const ForceFieldParams& params);
  [[nodiscard]] PolicyResult command(const PolicyRequest& request) override;
  [[nodiscard]] std::string_view work_unit() const override { return "force terms"; }

 private:
  ForceFieldParams params_;
};

}  // namespace uavca
