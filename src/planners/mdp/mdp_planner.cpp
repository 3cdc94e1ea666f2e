#include "planners/mdp/mdp_planner.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "core/angle.hpp"
#include "core/error.hpp"
#include "planners/mdp/policy_file.hpp"

namespace uavca {
namespace {

// Two scores this close (relative) are equal: they differ by rounding only.
constexpr double kTieRelative = 1e-9;
// A manoeuvre is held for this many decision steps before the UAV turns to the goal: the 10 m
// pure-pursuit look-ahead (two steps at 5 m/s) aims along the manoeuvre for the whole decision
// step, until the policy is asked again, and not at the leg to the goal behind it.
constexpr double kManoeuvreSteps = 3.0;
// The route's value is summed over at most this many steps (a half turn takes 9 at 22 deg/s).
constexpr int kRouteStepsMax = 1000;

void check_same_model(const MdpParams& params, const MdpParams& policy_params) {
  const auto want = model_values(params);
  const auto have = model_values(policy_params);
  std::string differences;
  for (std::size_t i = 0; i < want.size(); ++i) {
    if (std::bit_cast<std::uint64_t>(want[i].second) !=
        std::bit_cast<std::uint64_t>(have[i].second)) {
      differences += differences.empty() ? "" : ", ";
      differences += std::string(want[i].first);
    }
  }
  if (!differences.empty()) {
    throw InputError("MDP policy solved for other model parameters (" + differences + ")");
  }
}

VelocityCommand command_of(const PolicyRequest& r, const MdpDecision& d) {
  const double rate = r.spec.max_turn_rate_rad_s;
  const double hold_s = kManoeuvreSteps * r.step_s;
  switch (d.manoeuvre) {
    case MdpManoeuvre::kHold:
      return VelocityCommand::turn(0.0, hold_s);
    case MdpManoeuvre::kLeft:
    case MdpManoeuvre::kRight:
      return VelocityCommand::turn(d.manoeuvre == MdpManoeuvre::kLeft ? -rate : rate, hold_s);
    case MdpManoeuvre::kTowardGoal: {
      // Straight at the goal when one step's turn reaches its bearing; else along the turn
      // until the UAV faces it (at most kManoeuvreSteps steps), then at it.
      const double bearing = wrap_pi(heading_to_goal(r) - r.own.heading_rad);
      if (std::abs(bearing) > rate * r.step_s && rate > 0.0) {
        return VelocityCommand::turn(bearing > 0 ? rate : -rate,
                                     std::min(std::abs(bearing) / rate, hold_s));
      }
      break;
    }
  }
  return VelocityCommand::to_goal();
}

}  // namespace

double heading_to_goal(const PolicyRequest& r) {
  const Vec2 d = r.goal_m - r.own.position;
  return norm2(d) == 0.0 ? r.own.heading_rad : heading_of(d);
}

ManoeuvreValues fuse_safety(std::span<const ManoeuvreValues> per_intruder, FusionRule rule) {
  ManoeuvreValues fused{};
  for (std::size_t i = 0; i < per_intruder.size(); ++i) {
    for (int m = 0; m < kMdpManoeuvreCount; ++m) {
      const double v = per_intruder[i][m];
      fused[m] = rule == FusionRule::kSum ? fused[m] + v : (i == 0 ? v : std::min(fused[m], v));
    }
  }
  return fused;
}

double route_value(double bearing_rad, double max_turn_rad, const MdpParams& params) {
  // The route alone is deterministic: turning toward the goal at the full rate is optimal for
  // costs linear in the bearing and the turn, so its value is that turn's, summed to the end.
  double value = 0.0;
  double weight = 1.0;
  double b = std::abs(bearing_rad);
  for (int k = 0; b > 0.0 && k < kRouteStepsMax; ++k) {
    const double turn = std::min(b, max_turn_rad);
    value -= weight * (params.route_cost * b + params.turn_cost * turn / max_turn_rad);
    b -= turn;
    weight *= params.discount;
  }
  return value;
}

MdpDecision mdp_decide(const Policy& policy, const MdpParams& params, const PolicyRequest& r) {
  const EncounterModel& model = policy.model();
  const double model_turn = model.action_turn_rad(MdpAction::kRight);
  const double bearing = wrap_pi(heading_to_goal(r) - r.own.heading_rad);
  // The model's turns are its own (mdp.turn_rate_dps); the goal turn is the UAV's.
  const double goal_turn = std::clamp(bearing, -r.spec.max_turn_rate_rad_s * r.step_s,
                                      r.spec.max_turn_rate_rad_s * r.step_s);
  const ManoeuvreValues turns{0.0, -model_turn, model_turn, goal_turn};

  std::vector<ManoeuvreValues> per_intruder;
  per_intruder.reserve(r.intruders.size());
  for (const Track& intruder : r.intruders) {
    const RelativeState s = relative_state(r.own, intruder);
    if (!model.corners(s).on_grid) continue;
    // Rules of the air: give way to the right. An intruder to the right weighs more, one to
    // the left less, by the sine of its bearing.
    const double range = std::hypot(s.x_m, s.y_m);
    const double weight = 1.0 + params.right_of_way * (range > 0.0 ? s.x_m / range : 0.0);
    ManoeuvreValues v{};
    for (int m = 0; m < kMdpManoeuvreCount; ++m) {
      v[m] = weight * model.safety_value(policy.values(), s, turns[m]);
    }
    per_intruder.push_back(v);
  }

  MdpDecision d;
  d.intruders_on_grid = int(per_intruder.size());
  d.score = fuse_safety(per_intruder, params.fusion);
  for (int m = 0; m < kMdpManoeuvreCount; ++m) {
    d.score[m] += -params.turn_cost * std::abs(turns[m]) / model_turn +
                  params.discount * route_value(bearing - turns[m], model_turn, params);
  }
  const auto score = [&](MdpManoeuvre m) { return d.score[int(m)]; };

  const double best = *std::max_element(d.score.begin(), d.score.end());
  MdpManoeuvre chosen = MdpManoeuvre::kTowardGoal;
  if (score(MdpManoeuvre::kTowardGoal) < best - kTieRelative * (1.0 + std::abs(best))) {
    const MdpManoeuvre turn =
        score(MdpManoeuvre::kRight) >= score(MdpManoeuvre::kLeft) - params.right_margin
            ? MdpManoeuvre::kRight
            : MdpManoeuvre::kLeft;
    chosen = score(MdpManoeuvre::kHold) >= score(turn) ? MdpManoeuvre::kHold : turn;
  }
  d.manoeuvre = chosen;
  d.turn_rad = turns[int(chosen)];
  return d;
}

MdpPlanner::MdpPlanner(const MdpParams& params, std::shared_ptr<const Policy> policy)
    : params_(params), policy_(std::move(policy)) {
  params_.validate();
  if (!policy_) throw std::logic_error("MDP planner: no policy");
  check_same_model(params_, policy_->params());
}

PolicyResult MdpPlanner::command(const PolicyRequest& request) {
  const MdpDecision d = mdp_decide(*policy_, params_, request);
  PolicyResult out;
  out.command = command_of(request, d);
  // One Bellman backup (EncounterModel::safety_value) per intruder on the grid and manoeuvre.
  out.work = std::size_t(d.intruders_on_grid) * std::size_t(kMdpManoeuvreCount);
  return out;
}

PlannerFactory make_mdp_factory(const MdpParams& params,
                                const std::optional<std::filesystem::path>& cache_dir) {
  params.validate();
  std::shared_ptr<const Policy> policy = load_or_solve_policy(params, cache_dir).policy;
  return [params, policy] { return std::make_unique<MdpPlanner>(params, policy); };
}

}  // namespace uavca
