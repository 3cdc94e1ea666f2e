#include "planners/milp/joint_plan.hpp"

#include <chrono>
#include <limits>

#include "planners/milp/manoeuvres.hpp"

namespace uavca {
namespace {

// A start must keep every hard row: CBC takes it unchecked.
constexpr double kStartTolerance = 1e-9;

// The best combination of candidate manoeuvres, agent by agent: each takes the candidate that
// costs least against the others' current choice (all start straight on), over two rounds.
// Returns one flight per agent.
std::vector<Flight> best_start(const HorizonModel& model, std::span<const MilpAgent> agents,
                               const MilpParams& params) {
  std::vector<std::vector<Flight>> candidates;
  std::vector<Flight> chosen;
  for (const auto& a : agents) {
    candidates.push_back(candidate_manoeuvres(a, params));
    chosen.push_back(candidates.back().front());
  }
  const int rounds = agents.size() > 1 ? 2 : 1;
  for (int round = 0; round < rounds; ++round) {
    for (std::size_t a = 0; a < agents.size(); ++a) {
      double best = std::numeric_limits<double>::infinity();
      Flight best_flight = chosen[a];
      for (const Flight& f : candidates[a]) {
        chosen[a] = f;
        const std::vector<double> x = complete_solution(model, chosen);
        if (!model.program.is_feasible(x, kStartTolerance)) continue;
        const double cost = model.program.objective(x);
        if (cost < best) {
          best = cost;
          best_flight = f;
        }
      }
      chosen[a] = best_flight;
    }
  }
  return chosen;
}

}  // namespace

JointPlan solve_joint(std::span<const MilpAgent> agents, std::span<const Track> intruders,
                      const Field& field, const MilpParams& params) {
  const auto started = std::chrono::steady_clock::now();
  // The windows are laid around the start's headings, so the start is chosen in the model
  // without them (its other rows are the same).
  const bool window = params.speed_model == SpeedModel::kWindow;
  MilpParams unwindowed = params;
  if (window) unwindowed.speed_model = SpeedModel::kNone;
  HorizonModel model = build_horizon_model(agents, intruders, field, unwindowed);
  const std::vector<Flight> start = best_start(model, agents, params);
  if (window) model = build_horizon_model(agents, intruders, field, params, start);
  std::vector<double> start_values = complete_solution(model, start);
  if (!model.program.is_feasible(start_values, kStartTolerance)) start_values.clear();
  const MipSolution solution =
      solve_with_cbc(model.program, {params.node_limit, params.time_limit_ms}, start_values);

  JointPlan plan;
  plan.outcome = solution.outcome;
  plan.nodes = solution.nodes;
  plan.columns = model.program.columns();
  plan.rows = model.program.rows();
  plan.binaries = model.program.integer_columns();
  plan.paths_m.resize(agents.size());
  if (has_solution(solution.outcome)) {
    for (std::size_t a = 0; a < agents.size(); ++a) {
      plan.paths_m[a] = planned_positions(model, solution.values, a);
    }
    plan.max_intrusion_m = max_intrusion_m(model, solution.values);
    plan.objective = solution.objective;
  }
  plan.solve_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
  return plan;
}

}  // namespace uavca
