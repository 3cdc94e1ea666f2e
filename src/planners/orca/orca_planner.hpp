#pragma once
// `orca`: optimal reciprocal collision avoidance (van den Berg, Guy, Lin and Manocha,
// "Reciprocal n-body collision avoidance", ISRR 2009, Springer STAR 70, 2011,
// doi:10.1007/978-3-642-19457-3_1), as RVO2 (snape/RVO2, Agent.cc) computes it, for a
// fixed-wing UAV. At each decision step:
//   1) the nearest intruders within range, at most max_neighbors (neighbor_index.hpp);
//   2) one ORCA half-plane of velocities per neighbour for the time horizon tau
//      (orca_half_plane.hpp), the UAV taking half the avoidance from a cooperative intruder and
//      all of it from a non-cooperative one (its intent says it does not avoid);
//   3) the velocity nearest the preferred one (toward the goal at the UAV's speed) inside the
//      speed disc and every half-plane, by the paper's 2-D linear program, or, if none is left,
//      the least-violation velocity of its 3-D fallback (linear_program.hpp);
//   4) the fixed-wing adaptation (fixed_wing.hpp): ORCA's agents take any velocity in the disc
//      at once; a fixed-wing UAV flies at its one speed and turns at most max_turn_rate * step
//      in a step, so the LP velocity is replaced by the flyable one, on that arc of the speed
//      circle, that best satisfies the half-planes: the LP velocity itself when flyable, else
//      the feasible heading nearest it, else the heading of least maximum violation.
// A velocity policy, like `apf`: it commands the chosen heading, held for three decision steps
// (so that the guidance's 10 m pure-pursuit look-ahead aims along it for the whole step), or,
// with no half-plane binding (the preferred velocity, and the heading toward the goal the UAV
// can reach, satisfy them all), straight at the goal. The simulator asks again at the next
// decision step. Its work is the half-planes it built, one per neighbour. All scratch memory
// (tree, half-planes, LP lines) stays in the instance.
#include <cstddef>
#include <vector>

#include "plan/velocity_policy.hpp"
#include "planners/orca/fixed_wing.hpp"
#include "planners/orca/half_plane.hpp"
#include "planners/orca/linear_program.hpp"
#include "planners/orca/neighbor_index.hpp"
#include "planners/orca/orca_params.hpp"

namespace uavca {

class OrcaPlanner final : public VelocityPolicy {
 public:
  // Throws InputError for parameters outside their table's ranges.
  explicit OrcaPlanner(const OrcaParams& params);
  [[nodiscard]] PolicyResult command(const PolicyRequest& request) override;
  [[nodiscard]] std::string_view work_unit() const override { return "half-planes"; }
  [[nodiscard]] bool plans_independently() const override { return true; }

  // The half-planes of the last command() (what the decision was made of; for tests).
  [[nodiscard]] const std::vector<HalfPlane>& last_half_planes() const { return planes_; }

 private:
  OrcaParams params_;
  NeighborIndex index_;
  std::vector<Vec2> positions_m_;
  std::vector<HalfPlane> planes_;
  VelocityLp lp_;
  FixedWingProjection projection_;
};

}  // namespace uavca
