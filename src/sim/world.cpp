#include "sim/world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "core/angle.hpp"
#include "world/mission.hpp"

namespace uavca {

std::string_view to_string(UavPhase phase) {
  switch (phase) {
    case UavPhase::kCruise:
      return "cruise";
    case UavPhase::kAvoiding:
      return "avoiding";
    case UavPhase::kCrashed:
      return "crashed";
    case UavPhase::kDone:
      return "done";
  }
  return "unknown";
}

// The World as the controller's driver: its answers go to the UAVs' autopilots.
class World::Pilots final : public PilotDriver {
 public:
  explicit Pilots(World& world) : world_(world) {}

  Intent claimed_path(std::size_t track) override { return world_.claimed_path(flight(track)); }
  void cruise(const Pilot& pilot) override {
    flight(pilot.track).autopilot.pursuit = PathPursuit();
  }

  bool apply(const Pilot& pilot, Decision& decision, double elapsed_ms) override {
    const std::size_t uav = world_.flight_of_track_[pilot.track];
    FlyingUav& f = flight(pilot.track);
    const double now = world_.written_time_s(world_.tick_);  // only recorded
    PlanResult& result = decision.plan;
    world_.recorder_.plan(now, uav, f.outcome, result, decision.policy_work, elapsed_ms);
    if (result.status == PlanStatus::kKeepPlan) return false;  // fly on as claimed
    if (result.status == PlanStatus::kKeepRoute) {
      f.autopilot.pursuit = PathPursuit();
      return true;
    }
    // A fallback with no path keeps flying the last plan if there is one, else the mission.
    if (result.path_m.empty()) return false;
    std::vector<Vec2> path{f.pose().position};
    path.insert(path.end(), result.path_m.begin(), result.path_m.end());
    if (world_.recorder_.tracing()) {
      world_.recorder_.plan_flown(now, uav, result.status, path,
                                  std::move(result.dangerous_cells_by_step));
    }
    f.autopilot.pursuit = PathPursuit(std::move(path));
    return true;  // its claim changed with its plan
  }

 private:
  FlyingUav& flight(std::size_t track) { return world_.flights_[world_.flight_of_track_[track]]; }
  World& world_;
};

World::World(Scenario scenario, Preset preset, const PlannerFactory& make_planner,
             const SimOptions& options)
    : scenario_(std::move(scenario)),
      preset_(std::move(preset)),
      earth_(scenario_.north_west.value_or(kTestbedNorthWest), scenario_.field.size_m),
      controller_(ControllerSettings{preset_.detect, preset_.sim.step_s,
                                     preset_.sim.acceptance_radius_m, options.planning_threads,
                                     options.record_trace ? preset_.sim.trace_danger_steps : 0}),
      judge_(make_crash_judge(preset_.sim, preset_.detect, earth_)),
      recorder_(options.planner_name, preset_.sim.crash_rule, scenario_.uavs.size(),
                options.record_trace, preset_.sim.tick_s),
      ticks_per_step_(std::max(1, int(std::lround(preset_.sim.step_s / preset_.sim.tick_s)))),
      max_ticks_(std::int64_t(std::ceil(preset_.sim.max_time_s / preset_.sim.tick_s - 1e-9))) {
  const SimParams& sim = preset_.sim;
  for (const auto& m : scenario_.uavs) {
    FlyingUav f(m, make_planner());
    f.cooperative = m.cooperative;
    f.autopilot.pose = {m.start, !m.heading_rad && sim.start_north ? 0.0 : m.initial_heading_rad()};
    f.autopilot.leg_from = m.start;
    f.autopilot.earth = earth_;
    f.position_at_last_step = m.start;
    f.cell_at_last_step = scenario_.field.cell_of(m.start);
    f.outcome.id = m.id;
    f.outcome.cooperative = m.cooperative;
    f.outcome.waypoints_total = int(m.waypoints.size());
    f.outcome.straight_length_m = m.straight_length_m();
    flights_.push_back(std::move(f));
  }
  if (!flights_.empty()) {
    if (const VelocityPolicy* policy = flights_.front().planner.velocity_policy()) {
      recorder_.counts_policy_work(std::string(policy->work_unit()));
    }
  }
  record_samples(0.0);
}

World::~World() = default;

bool World::any_airborne() const {
  return std::any_of(flights_.begin(), flights_.end(),
                     [](const FlyingUav& f) { return f.airborne; });
}

bool World::over() const { return finished_ || tick_ >= max_ticks_ || !any_airborne(); }

void World::step() { step({}); }

void World::step(std::span<const std::optional<Steering>> steering) {
  if (over()) return;
  judge_step();
  sense();
  // Conflicts are counted here, at the decision step, except under a rule that counts them at
  // every tick (the test bed's evaluator).
  if (!judge_->conflicts_per_tick()) {
    recorder_.conflicts(written_time_s(tick_), picture_.alerts.conflicts);
  }
  decide(steering);
  if (!any_airborne()) {
    finished_ = true;
    return;
  }
  for (int k = 0; k < ticks_per_step_ && tick_ < max_ticks_; ++k) {
    act();
    judge_tick();
    ++tick_;
    record_samples(written_time_s(tick_));
    if (!any_airborne()) break;
  }
}

// The crash rule's look at the step, from the UAVs' positions and the cells they were in at
// the last one.
void World::judge_step() {
  std::vector<CellVisit> visits;
  for (std::size_t i = 0; i < flights_.size(); ++i) {
    const FlyingUav& f = flights_[i];
    if (!f.airborne) continue;
    visits.push_back(
        {i, scenario_.field.cell_of(f.pose().position), f.cell_at_last_step, f.pose().position});
  }
  crash(written_time_s(tick_), judge_->at_step(visits));
}

// Velocity from the last movement (SPEC 3); at time 0 there is none, so the heading.
void World::sense() {
  const bool first = tick_ == 0;
  const SimParams& sim = preset_.sim;
  picture_ = AirPicture{};
  flight_of_track_.clear();
  for (std::size_t i = 0; i < flights_.size(); ++i) {
    FlyingUav& f = flights_[i];
    if (!f.airborne) continue;
    const Pose& pose = f.pose();
    const Vec2 v = first ? heading_unit(pose.heading_rad) * f.mission->spec.speed_mps
                         : (pose.position - f.position_at_last_step) / sim.step_s;
    picture_.add({pose.position, v}, i, f.cooperative);
    flight_of_track_.push_back(i);
    f.position_at_last_step = pose.position;
    f.cell_at_last_step = scenario_.field.cell_of(pose.position);
  }
  picture_.see(preset_.detect);
}

// Every cooperative airborne UAV is a pilot; a non-cooperative one flies its mission whatever
// comes.
void World::decide(std::span<const std::optional<Steering>> steering) {
  std::vector<Pilot> pilots;
  for (std::size_t t = 0; t < flight_of_track_.size(); ++t) {
    const std::size_t i = flight_of_track_[t];
    FlyingUav& f = flights_[i];
    f.autopilot.steering = i < steering.size() ? steering[i] : std::nullopt;
    if (f.autopilot.steering) {
      f.autopilot.pursuit = PathPursuit();  // the steering is flown, not a plan
      continue;
    }
    if (!f.cooperative || f.autopilot.finished(*f.mission)) continue;
    const auto& waypoints = f.mission->waypoints;
    const std::size_t next = f.autopilot.next_waypoint;
    pilots.push_back({t, &f.planner, &f.avoidance, f.pose(), f.mission->spec, waypoints[next],
                      std::span<const Vec2>(waypoints).subspan(next + 1)});
  }
  Pilots driver(*this);
  controller_.decide(time_s(), picture_, pilots, scenario_.field, driver);
}

// One tick: every UAV flies from the same old state.
void World::act() {
  const Field& field = scenario_.field;
  const SimParams& sim = preset_.sim;
  before_.resize(flights_.size());
  for (std::size_t i = 0; i < flights_.size(); ++i) {
    FlyingUav& f = flights_[i];
    before_[i] = f.pose();
    if (!f.airborne) continue;
    FlownTick flown = f.autopilot.fly(field, *f.mission, sim);
    if (sim.kinematics != TickKinematics::kTestbed && !field.contains(flown.pose.position)) {
      flown.pose.position = field.clamp(flown.pose.position);
      recorder_.boundary_clamp();
    }
    f.outcome.distance_flown_m += f.autopilot.distance_to(flown.pose.position, field, sim);
    f.autopilot.pose = flown.pose;
  }
}

// The tick's crashes and conflicts, the waypoints reached (before or after them, as the rule
// orders it), and the missions finished.
void World::judge_tick() {
  const double end = written_time_s(tick_ + 1);
  if (judge_->waypoints_first()) reach_waypoints(end);
  TickMotion motion;
  for (std::size_t i = 0; i < flights_.size(); ++i) {
    if (flights_[i].airborne) motion.add(i, before_[i].position, flights_[i].pose().position);
  }
  const TickVerdict verdict = judge_->over_tick(motion);
  if (judge_->conflicts_per_tick()) recorder_.conflicts(end, verdict.conflicts);
  crash(end, verdict.crashes);
  if (!judge_->waypoints_first()) reach_waypoints(end);

  for (auto& f : flights_) {
    if (!f.airborne || !f.autopilot.finished(*f.mission)) continue;
    f.airborne = false;
    f.outcome.completed = true;
    f.outcome.completion_time_s = end;
  }
}

void World::reach_waypoints(double time_s) {
  for (auto& f : flights_) {
    if (!f.airborne) continue;
    while (const auto miss = f.autopilot.advance(scenario_.field, *f.mission, preset_.sim)) {
      ++f.outcome.waypoints_reached;
      f.outcome.waypoint_passes.push_back({time_s, *miss});
      if (!preset_.sim.reach_all) break;
    }
  }
}

// Every contact is a crash event; the UAVs in them leave the airspace together, after all of
// them are recorded.
void World::crash(double time_s, const std::vector<PairContact>& contacts) {
  for (const PairContact& c : contacts) {
    const FlyingUav& a = flights_[c.a];
    const FlyingUav& b = flights_[c.b];
    recorder_.crash(time_s, a.mission->id, b.mission->id,
                    (a.pose().position + b.pose().position) * 0.5, c.distance_m);
  }
  for (const PairContact& c : contacts) {
    for (const std::size_t i : {c.a, c.b}) {
      FlyingUav& f = flights_[i];
      if (f.crashed) continue;
      f.crashed = true;
      f.airborne = false;
      f.outcome.crashed = true;
      f.outcome.crash_time_s = time_s;
    }
  }
}

void World::record_samples(double time_s) {
  if (!recorder_.tracing()) return;
  for (std::size_t i = 0; i < flights_.size(); ++i) {
    recorder_.sample(time_s, i, flights_[i].pose(), flights_[i].phase());
  }
}

// A cooperative UAV's claim: its autopilot flown ahead from where it is, as it will fly unless
// it re-plans (guidance, turn rate, field edge and waypoints as in act()), sampled every
// decision step.
Intent World::claimed_path(const FlyingUav& f) const {
  const UavMission& m = *f.mission;
  const SimParams& sim = preset_.sim;
  Autopilot ahead = f.autopilot;
  Intent out;
  out.path_m.push_back(ahead.pose.position);
  const auto ticks = std::int64_t(std::ceil(sim.intent_horizon_s / sim.tick_s - 1e-9));
  double length_m = 0.0;
  std::int64_t k = 1;
  for (; k <= ticks; ++k) {
    FlownTick flown = ahead.fly(scenario_.field, m, sim);
    flown.pose.position = scenario_.field.clamp(flown.pose.position);
    ahead.pose = flown.pose;
    ahead.advance(scenario_.field, m, sim);
    if (k % ticks_per_step_ == 0 || ahead.finished(m)) {
      length_m += distance(out.path_m.back(), ahead.pose.position);
      out.path_m.push_back(ahead.pose.position);
    }
    if (ahead.finished(m)) break;
  }
  // The speed along the samples' chords, so that position_at() keeps to the clock.
  out.speed_mps = length_m / (double(std::min(k, ticks)) * sim.tick_s);
  return out;
}

RunOutput World::finish() {
  std::vector<UavOutcome> outcomes;
  outcomes.reserve(flights_.size());
  for (FlyingUav& f : flights_) outcomes.push_back(std::move(f.outcome));
  auto [metrics, trace] =
      recorder_.finish(std::move(outcomes), written_time_s(tick_), judge_->least_separation_m());
  finished_ = true;
  return {std::move(metrics), std::move(trace)};
}

}  // namespace uavca
