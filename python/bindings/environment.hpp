#pragma once
// The multi-agent environment's engine: one World (sim/world.hpp) stepped a decision step at a
// time, every agent's action applied, and every agent's observation, reward and end made in one
// call over arrays, with no Python in the loop over agents. python/uavca/env.py wraps it in
// PettingZoo's Parallel API.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "plan/planner.hpp"
#include "sim/preset.hpp"
#include "sim/world.hpp"
#include "world/scenario.hpp"

namespace uavca::python {

// The reward's terms, each a weight on one measured quantity of an agent's step (the one place
// they are defined; python/uavca/env.py documents them to the user).
struct RewardWeights {
  double progress = 0.1;     // per metre its remaining mission shortened
  double deviation = -0.05;  // per metre flown that did not shorten it
  double conflict = -1.0;    // per step it ends in a predicted conflict (what starts avoidance)
  double crash = -100.0;     // once, when it crashes
  double completion = 10.0;  // once, when it reaches its last waypoint
};

enum class ActionKind { kHeading, kTurnRate };

// When an agent's action is flown: at every step (steered directly, exactly within the turn
// limit), or only while the simulator would ask its planner (its avoidance hold is on, thesis
// 3.3), flown as a velocity policy's command is, through the UAV's path pursuit: then the agent
// is a planner, and what it learns flies the same as a planner written in Python.
enum class Control { kAlways, kAvoiding };

struct EnvironmentSettings {
  ActionKind action = ActionKind::kHeading;
  Control control = Control::kAlways;
  int intruder_slots = 4;  // k: the nearest intruders in alert range an observation holds
  RewardWeights rewards;
  std::int64_t max_steps = 0;  // 0: the preset's max_time_s ends an episode
};

class Environment {
 public:
  // The features of the own part of an observation, and of each intruder slot.
  static constexpr int kOwnFeatures = 11;
  static constexpr int kSlotFeatures = 7;

  Environment(Preset preset, PlannerFactory planner, std::string planner_name,
              EnvironmentSettings settings);

  // A new episode of `scenario`, flown as `uavca simulate` flies it (run_bindings.hpp,
  // flown_scenario): the agents are its cooperative UAVs, in its order. Returns their
  // observations and what the command line would say of the scenario.
  pybind11::tuple reset(const Scenario& scenario);
  // One decision step. `actions` (agents,): a heading (rad) or a turn rate (rad/s), NaN to fly
  // the mission (or the planner's answer). Returns (observations (agents, D), rewards,
  // terminations, truncations); an agent already gone gets zeros and false.
  pybind11::tuple step(
      pybind11::array_t<double, pybind11::array::c_style | pybind11::array::forcecast> actions);

  [[nodiscard]] int observation_size() const {
    return kOwnFeatures + kSlotFeatures * settings_.intruder_slots;
  }
  // (low, high) of each observation feature and of the action.
  [[nodiscard]] pybind11::tuple observation_bounds() const;
  [[nodiscard]] pybind11::tuple action_bounds() const;
  [[nodiscard]] std::vector<std::string> agent_ids() const;
  [[nodiscard]] pybind11::array_t<bool> alive() const;
  [[nodiscard]] pybind11::dict infos() const;  // per agent arrays: time, waypoints, crashed, ...
  [[nodiscard]] bool over() const;
  [[nodiscard]] double time_s() const;
  // The run's metrics so far, with the keys of `uavca simulate --json`.
  [[nodiscard]] pybind11::object metrics();

 private:
  [[nodiscard]] double remaining_m(const FlyingUav& f) const;
  [[nodiscard]] pybind11::array_t<double> observe(std::vector<char>* in_conflict) const;
  [[nodiscard]] const World& world() const;

  Preset preset_;
  PlannerFactory planner_;
  std::string planner_name_;
  EnvironmentSettings settings_;
  Preset flown_;  // the preset as the episode's scenario flies it
  std::unique_ptr<World> world_;
  std::optional<RunMetrics> final_;  // once the episode is over, the run's metrics
  std::vector<std::size_t> agents_;  // each agent's UAV in the scenario
  std::vector<double> remaining_before_, flown_before_;
  std::vector<char> gone_;  // terminated: crashed or completed, and said so
  // Control::kAvoiding: each UAV's action for the step, by scenario index, which its planner
  // (the agent) answers with when it is asked.
  std::shared_ptr<std::vector<double>> asked_actions_;
  std::int64_t steps_ = 0;
  bool truncated_ = false;
};

void bind_environment(pybind11::module_& m);

}  // namespace uavca::python
