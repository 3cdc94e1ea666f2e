#pragma once
// `mdp`: collision avoidance by a Markov decision process solved offline (Temizer, Kochenderfer
// and Kaelbling, AIAA GNC 2010, doi:10.2514/6.2010-8040; thesis 2.2.1). The pairwise encounter
// model (encounter_model.hpp) is solved once by value iteration into a value table, cached on
// disk (policy_file.hpp) and shared read-only by the planners of every UAV; online, each call
// scores the three actions against the intruders and commands the best one for a decision step
// (a velocity policy: a turn at the full rate either way or none, held for three decision steps
// so that the 10 m pure-pursuit look-ahead aims along it, or the turn toward the goal). Its
// work is the value backups it computed: one for each intruder on the grid and manoeuvre.
//
// The route. The model's state has no goal, and its "hold" is straight flight; a 4-D state with
// the goal bearing would multiply the solve by the bearing bins. Online, the route is valued
// apart, as a separable term (Kochenderfer's utility decomposition): a cost per step of
// mdp.route_cost per radian the heading is off the goal, plus the turn cost, while turning
// toward the goal at the full rate (route_value). Four manoeuvres are scored: the model's hold,
// left and right, and the turn toward the goal (as far as one step allows; straight on when the
// goal is ahead). score = fused safety value + turn reward + discount x route value after it.
// The turn toward the goal is flown whenever it scores best (within rounding), so with no
// intruder on the grid the UAV heads for the goal; else the best of the other three.
//
// Several intruders (Kochenderfer's utility fusion): each intruder on the grid is scored alone,
// its safety value S_i(m) being the model's Q without the turn cost (one Bellman backup of the
// interpolated V), and the safety values are fused: sum_i w_i S_i(m) (`sum`, the default) or
// min_i w_i S_i(m) (`min`: the manoeuvre best against the worst intruder). The weight w_i =
// 1 + mdp.right_of_way sin(bearing_i) is the rules of the air's give-way-to-the-right. An
// intruder off the grid (farther than half_width_m along an axis) is clear of conflict (S = 0).
// A right turn beats a left one unless the left scores better by more than mdp.right_margin.
#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>

#include "plan/planner.hpp"
#include "plan/velocity_policy.hpp"
#include "planners/mdp/mdp_params.hpp"
#include "planners/mdp/policy.hpp"

namespace uavca {

// What is scored online: the model's three actions and the turn toward the goal.
enum class MdpManoeuvre : int { kHold = 0, kLeft = 1, kRight = 2, kTowardGoal = 3 };
inline constexpr int kMdpManoeuvreCount = 4;
using ManoeuvreValues = std::array<double, kMdpManoeuvreCount>;

// The fused safety values, indexed by MdpManoeuvre, of the intruders' own; all 0 for none.
[[nodiscard]] ManoeuvreValues fuse_safety(std::span<const ManoeuvreValues> per_intruder,
                                          FusionRule rule);

struct MdpDecision {
  MdpManoeuvre manoeuvre = MdpManoeuvre::kTowardGoal;
  double turn_rad = 0.0;    // the heading change over the decision step (left is negative)
  ManoeuvreValues score{};  // fused safety value plus the turn reward
  int intruders_on_grid = 0;
};

// The value of the route alone (no intruder) with the heading `bearing_rad` off the goal: the
// discounted route and turn costs of turning toward the goal by at most `max_turn_rad` a step.
[[nodiscard]] double route_value(double bearing_rad, double max_turn_rad, const MdpParams& params);

// The heading from the UAV to its goal (its own heading when it is at the goal).
[[nodiscard]] double heading_to_goal(const PolicyRequest& request);

// One decision, from the request alone (pure, for tests).
[[nodiscard]] MdpDecision mdp_decide(const Policy& policy, const MdpParams& params,
                                     const PolicyRequest& request);

class MdpPlanner final : public VelocityPolicy {
 public:
  // Shares a policy already solved for the same model parameters (InputError otherwise).
  MdpPlanner(const MdpParams& params, std::shared_ptr<const Policy> policy);

  [[nodiscard]] PolicyResult command(const PolicyRequest& request) override;
  [[nodiscard]] std::string_view work_unit() const override { return "value backups"; }
  [[nodiscard]] const std::shared_ptr<const Policy>& policy() const { return policy_; }

 private:
  MdpParams params_;
  std::shared_ptr<const Policy> policy_;
};

// Validates the parameters and loads the policy from `cache_dir`, or solves it once (and writes
// it there, if there is one); the factory's planners all share that policy. Throws InputError
// for bad parameters.
[[nodiscard]] PlannerFactory make_mdp_factory(
    const MdpParams& params, const std::optional<std::filesystem::path>& cache_dir);

}  // namespace uavca
