#pragma once
// The steppable engine: a run of one scenario, advanced one decision step (1 s) at a time.
// Each step's phases, in order:
//   judge  the crash rule's look at the step (the cell rule's shared and swapped cells);
//   sense  the detector's picture: every airborne UAV's track, velocity from its last movement;
//   decide the AvoidanceController: who avoids, who re-plans, what each planner is asked;
//   then each tick (0.1 s) of the step:
//   act    every UAV flies one tick from the same old state (kinematics, its autopilot);
//   judge  crashes and conflicts of the tick (CrashJudge), waypoints reached, metrics
//          (MetricsRecorder) -- the two phases of RVO2's doStep.
// simulate() is a loop over step(); anything else that wants the world one step at a time
// (the Python environment) drives the same object. The World knows planners only through their
// two fronts (plan/planner.hpp, plan/velocity_policy.hpp), and asks them through the controller.
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "plan/planner.hpp"
#include "sim/autopilot.hpp"
#include "sim/avoidance_controller.hpp"
#include "sim/crash_judge.hpp"
#include "sim/metrics.hpp"
#include "sim/metrics_recorder.hpp"
#include "sim/preset.hpp"
#include "sim/trace.hpp"
#include "world/scenario.hpp"

namespace uavca {

struct SimOptions {
  std::string planner_name;
  bool record_trace = false;
  // Threads on which the re-plans of a decision step are asked at once, when the planner plans
  // independently (Planner::plans_independently): the metrics are the same whatever the
  // count, but for the planning times. 1 for studies, whose runs are already parallel.
  int planning_threads = 1;
};

struct RunOutput {
  RunMetrics metrics;
  std::optional<Trace> trace;
};

// One UAV as the world flies it.
struct FlyingUav {
  FlyingUav(const UavMission& m, Planner p) : mission(&m), planner(std::move(p)) {}

  const UavMission* mission = nullptr;
  Planner planner;
  Autopilot autopilot;
  AvoidanceState avoidance;
  Vec2 position_at_last_step;
  Cell cell_at_last_step;
  bool airborne = true;  // false once crashed or done: it has left the airspace
  bool crashed = false;
  bool cooperative = true;
  UavOutcome outcome;

  [[nodiscard]] const Pose& pose() const { return autopilot.pose; }
  [[nodiscard]] UavPhase phase() const {
    return crashed                ? UavPhase::kCrashed
           : !airborne            ? UavPhase::kDone
           : avoidance.avoiding() ? UavPhase::kAvoiding
                                  : UavPhase::kCruise;
  }
};

class World {
 public:
  // The scenario and preset are copied: the world owns what it flies.
  World(Scenario scenario, Preset preset, const PlannerFactory& make_planner,
        const SimOptions& options);
  World(const World&) = delete;
  World& operator=(const World&) = delete;
  ~World();

  // Whether the run is over: every UAV finished or crashed, or max_time_s reached.
  [[nodiscard]] bool over() const;
  // One decision step and its ticks (or fewer, when the run ends inside it).
  void step();
  // The same, but every UAV given a steering in `steering` (by scenario index; a shorter span
  // leaves the rest alone) flies it for the step instead of asking its planner; the others are
  // decided for as in step(). A UAV steered at one step and not at the next flies its mission
  // again, or its planner's answer.
  void step(std::span<const std::optional<Steering>> steering);
  // Simulated time now, as the decisions see it.
  [[nodiscard]] double time_s() const { return double(tick_) * sim().tick_s; }
  // The time of a tick as it is written out (metrics, traces; to_written_time_s). Decisions
  // keep the product, so that no run flies differently for it.
  [[nodiscard]] double written_time_s(std::int64_t tick) const {
    return to_written_time_s(double(tick) * sim().tick_s);
  }

  [[nodiscard]] std::span<const FlyingUav> flights() const { return flights_; }
  [[nodiscard]] const Scenario& scenario() const { return scenario_; }
  [[nodiscard]] const SimParams& sim() const { return preset_.sim; }
  // The run's metrics so far (crashes, conflicts, planner calls); the per-UAV ones in flights().
  [[nodiscard]] const RunMetrics& metrics_so_far() const { return recorder_.so_far(); }

  // The run's metrics (and trace) as far as it went; the world is spent.
  [[nodiscard]] RunOutput finish();

 private:
  class Pilots;
  [[nodiscard]] bool any_airborne() const;
  void judge_step();
  void sense();
  void decide(std::span<const std::optional<Steering>> steering);
  void act();
  void judge_tick();
  void reach_waypoints(double time_s);
  void crash(double time_s, const std::vector<PairContact>& contacts);
  void record_samples(double time_s);
  [[nodiscard]] Intent claimed_path(const FlyingUav& f) const;

  Scenario scenario_;
  Preset preset_;
  TestbedGeometry earth_;  // where the field lies, for the test bed's geometry
  std::vector<FlyingUav> flights_;
  AvoidanceController controller_;
  std::unique_ptr<CrashJudge> judge_;
  MetricsRecorder recorder_;
  int ticks_per_step_ = 10;
  std::int64_t max_ticks_ = 0;
  std::int64_t tick_ = 0;
  bool finished_ = false;
  // The step's picture and which flight each of its tracks is.
  AirPicture picture_;
  std::vector<std::size_t> flight_of_track_;
  std::vector<Pose> before_;  // every UAV's pose at the start of the tick being flown
};

}  // namespace uavca
