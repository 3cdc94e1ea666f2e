#include "sim/simulator.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <memory>
#include <mutex>
#include <thread>
#include <tuple>
#include <utility>

#include "core/angle.hpp"
#include "core/limits.hpp"
#include "detect/conflict_detector.hpp"
#include "sim/autopilot.hpp"
#include "sim/crash_check.hpp"
#include "sim/guidance.hpp"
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

namespace {

// One UAV during a run.
struct Flight {
  const UavMission* mission = nullptr;
  std::unique_ptr<PathPlanner> planner;
  Autopilot autopilot;
  Vec2 position_at_last_step;
  bool airborne = true;  // false once crashed or done: it has left the airspace
  bool crashed = false;
  AvoidanceHold hold;
  bool cooperative = true;
  int steps_since_plan = std::numeric_limits<int>::max() / 2;
  Cell cell_at_last_step;
  UavOutcome outcome;

  [[nodiscard]] bool avoiding() const { return hold.active(); }
  [[nodiscard]] const Pose& pose() const { return autopilot.pose; }
  [[nodiscard]] Vec2 waypoint() const { return mission->waypoints[autopilot.next_waypoint]; }
};

class Run {
 public:
  Run(const Scenario& scenario, const Preset& preset, const PlannerFactory& make_planner,
      const SimOptions& options)
      : scenario_(scenario),
        sim_(preset.sim),
        detect_(preset.detect),
        earth_(scenario.north_west.value_or(kTestbedNorthWest), scenario.field.size_m),
        planning_threads_(std::max(1, options.planning_threads)) {
    metrics_.planner = options.planner_name;
    metrics_.crash_rule = sim_.crash();
    metrics_.uav_count = int(scenario.uavs.size());
    metrics_.min_separation_m = std::numeric_limits<double>::infinity();
    for (const auto& m : scenario.uavs) {
      Flight f;
      f.mission = &m;
      f.planner = make_planner();
      f.cooperative = m.cooperative;
      f.autopilot.pose = {m.start,
                          !m.heading_rad && sim_.start_north ? 0.0 : m.initial_heading_rad()};
      f.autopilot.leg_from = m.start;
      f.autopilot.earth = earth_;
      f.position_at_last_step = m.start;
      f.cell_at_last_step = scenario.field.cell_of(m.start);
      f.outcome.id = m.id;
      f.outcome.cooperative = m.cooperative;
      f.outcome.waypoints_total = int(m.waypoints.size());
      f.outcome.straight_length_m = m.straight_length_m();
      flights_.push_back(std::move(f));
    }
    if (options.record_trace) {
      trace_.emplace();
      trace_->tick_s = sim_.tick_s;
      trace_->samples.resize(flights_.size());
    }
  }

  RunOutput run() {
    const int ticks_per_step = std::max(1, int(std::lround(sim_.step_s / sim_.tick_s)));
    const auto max_ticks = std::int64_t(std::ceil(sim_.max_time_s / sim_.tick_s - 1e-9));
    const int replan_steps =
        std::max(1, int(std::ceil(detect_.replan_period_s / sim_.step_s - 1e-9)));
    std::int64_t tick = 0;
    record_samples(0.0);
    for (; tick < max_ticks && any_airborne(); ++tick) {
      const double now = double(tick) * sim_.tick_s;
      if (tick % ticks_per_step == 0) decide(now, tick == 0, replan_steps);
      if (!any_airborne()) break;
      fly(now);
      record_samples(double(tick + 1) * sim_.tick_s);
    }
    metrics_.duration_s = double(tick) * sim_.tick_s;
    return finish();
  }

 private:
  bool any_airborne() const {
    return std::any_of(flights_.begin(), flights_.end(),
                       [](const Flight& f) { return f.airborne; });
  }

  // One decision step: crash check of the cell rule, conflict count, detection and planning,
  // all from the same snapshot.
  void decide(double now, bool first, int replan_steps) {
    const Field& field = scenario_.field;
    if (sim_.crash() == CrashRule::kCell) cell_crashes(now);

    std::vector<std::size_t> airborne;
    std::vector<Track> tracks;
    for (std::size_t i = 0; i < flights_.size(); ++i) {
      Flight& f = flights_[i];
      if (!f.airborne) continue;
      // Velocity from the last movement (SPEC 3); at time 0 there is none, so the heading.
      const Pose& pose = f.pose();
      const Vec2 v = first ? heading_unit(pose.heading_rad) * f.mission->spec.speed_mps
                           : (pose.position - f.position_at_last_step) / sim_.step_s;
      airborne.push_back(i);
      tracks.push_back({pose.position, v});
      f.position_at_last_step = pose.position;
      f.cell_at_last_step = field.cell_of(pose.position);
    }

    const AlertPicture picture = alert_picture(tracks, detect_);
    const auto& threat = picture.threat;
    const auto& in_alert = picture.in_alert;
    // Conflicts are counted here, at the decision step, except under the evaluator's sampled
    // rule, which counts them at every update (fly()).
    if (sim_.crash() != CrashRule::kSampled) count_conflicts(now, picture.conflicts);

    // What each UAV shares of its intent, made when an intruder's planner first asks for it
    // and made again when the UAV re-plans: a UAV planning later in the step sees the fresh
    // claim (prioritised planning in the scenario's order).
    std::vector<std::optional<Intent>> intents(airborne.size());
    const auto intent_of = [&](std::size_t b, bool with_path) -> Intent {
      const Flight& other = flights_[airborne[b]];
      if (!with_path || !other.cooperative) return {other.cooperative, {}, 0.0};
      if (!intents[b]) intents[b] = claimed_path(other);
      return *intents[b];
    };
    const double traffic_density_per_km2 =
        double(airborne.size()) / (field.size_m * field.size_m / 1e6);
    // The re-plans of this step, asked in the scenario's order. A planner that reads claimed
    // paths sees the claims made earlier in the step, so those are asked one after another,
    // each result applied before the next request is made; the others read nothing another
    // UAV's plan changes, so their requests are all made first, asked at once on
    // planning_threads_ threads, and their results applied in the same order: the same run.
    std::vector<Replan> replans;
    const auto ask = [&](Replan& r) {
      const auto started = std::chrono::steady_clock::now();
      r.result = flights_[airborne[r.own]].planner->plan(r.request);
      r.elapsed_ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started)
              .count();
    };
    for (std::size_t a = 0; a < airborne.size(); ++a) {
      Flight& f = flights_[airborne[a]];
      if (!f.cooperative) continue;  // it flies its mission whatever comes
      const bool was_avoiding = f.avoiding();
      if (!f.hold.update(now, threat[a] != 0, !in_alert[a].empty(), detect_)) {
        f.autopilot.pursuit = PathPursuit();
        continue;
      }
      if (!was_avoiding) f.steps_since_plan = replan_steps;  // plan at once when avoidance starts
      if (++f.steps_since_plan < replan_steps) continue;
      f.steps_since_plan = 0;

      const bool with_paths = f.planner->reads_claimed_paths();
      const bool in_order = with_paths || !f.planner->plans_independently();
      // The earlier re-plans first, so that this request sees the claims they make.
      if (in_order) apply_pending(replans, airborne, now, intents, ask);
      Replan r;
      r.own = a;
      for (const std::size_t b : in_alert[a]) {
        r.intruders.push_back(tracks[b]);
        r.intruder_intents.push_back(intent_of(b, with_paths));
        r.intruder_ids.push_back(airborne[b]);
      }
      PlanRequest& request = r.request;
      request.field = &field;
      request.now_s = now;
      request.step_s = sim_.step_s;
      request.own = f.pose();
      request.own_velocity_mps = tracks[a].velocity_mps;
      request.spec = f.mission->spec;
      request.goal_m = f.waypoint();
      request.later_waypoints =
          std::span<const Vec2>(f.mission->waypoints).subspan(f.autopilot.next_waypoint + 1);
      request.acceptance_radius_m = sim_.acceptance_radius_m;
      if (with_paths) request.own_intent = intent_of(a, true);
      request.traffic_density_per_km2 = traffic_density_per_km2;
      request.explain_steps = trace_ ? sim_.trace_danger_steps : 0;
      replans.push_back(std::move(r));
      if (in_order) apply_pending(replans, airborne, now, intents, ask);
    }
    apply_pending(replans, airborne, now, intents, ask);
  }

  // One UAV's re-plan in a decision step: its request, the intruders it points into, and what
  // came back.
  struct Replan {
    std::size_t own = 0;  // into the step's airborne UAVs
    std::vector<Track> intruders;
    std::vector<Intent> intruder_intents;
    std::vector<std::uint64_t> intruder_ids;
    PlanRequest request;
    std::optional<PlanResult> result;
    double elapsed_ms = 0.0;
    // Points the request at this re-plan's own intruders (after it has stopped moving).
    void bind() {
      request.intruders = intruders;
      request.intruder_intents = intruder_intents;
      request.intruder_ids = intruder_ids;
    }
  };

  // Asks the planners of the re-plans not yet asked (at once, when there are enough of them to
  // be worth the threads), then applies every result in order and forgets them.
  template <class Ask>
  void apply_pending(std::vector<Replan>& replans, const std::vector<std::size_t>& airborne,
                     double now, std::vector<std::optional<Intent>>& intents, const Ask& ask) {
    // Below this many re-plans in a step, starting threads costs more than it saves.
    constexpr std::size_t kParallelFrom = 32;
    std::vector<Replan*> unasked;
    for (Replan& r : replans) {
      if (r.result) continue;
      r.bind();
      unasked.push_back(&r);
    }
    if (planning_threads_ > 1 && unasked.size() >= kParallelFrom) {
      ask_in_parallel(unasked, ask);
    } else {
      for (Replan* r : unasked) ask(*r);
    }
    for (Replan& r : replans) apply(r, airborne, now, intents);
    replans.clear();
  }

  // The planners of `unasked` on planning_threads_ threads (this one among them), each taking
  // the next unasked re-plan: each call writes only its own Replan, and plans its own UAV.
  template <class Ask>
  void ask_in_parallel(const std::vector<Replan*>& unasked, const Ask& ask) {
    std::atomic<std::size_t> next{0};
    std::mutex failure_mutex;
    std::exception_ptr failure;
    const auto work = [&] {
      for (std::size_t k; (k = next.fetch_add(1)) < unasked.size();) {
        try {
          ask(*unasked[k]);
        } catch (...) {
          const std::lock_guard lock(failure_mutex);
          if (!failure) failure = std::current_exception();
          next = unasked.size();
        }
      }
    };
    {
      std::vector<std::jthread> helpers;
      const auto helper_count = std::min(std::size_t(planning_threads_) - 1, unasked.size() - 1);
      for (std::size_t t = 0; t < helper_count; ++t) helpers.emplace_back(work);
      work();
    }
    if (failure) std::rethrow_exception(failure);
  }

  void apply(Replan& r, const std::vector<std::size_t>& airborne, double now,
             std::vector<std::optional<Intent>>& intents) {
    const std::size_t a = r.own;
    Flight& f = flights_[airborne[a]];
    PlanResult& result = *r.result;
    plan_times_ms_.push_back(r.elapsed_ms);
    ++metrics_.planner_calls;
    ++f.outcome.planner_calls;
    metrics_.nodes_expanded += std::int64_t(result.nodes_expanded);
    if (trace_) trace_->calls.push_back({now, airborne[a], result.status});

    if (is_fallback(result.status)) {
      ++metrics_.fallbacks;
      ++f.outcome.fallbacks;
    }
    if (result.status == PlanStatus::kKeepPlan) {
      // fly on as claimed
    } else if (result.status == PlanStatus::kKeepRoute) {
      f.autopilot.pursuit = PathPursuit();
      intents[a].reset();
    } else if (!result.path_m.empty()) {
      std::vector<Vec2> path{f.pose().position};
      path.insert(path.end(), result.path_m.begin(), result.path_m.end());
      if (trace_) {
        trace_->plans.push_back(
            {now, airborne[a], result.status, path, std::move(result.dangerous_cells_by_step)});
      }
      f.autopilot.pursuit = PathPursuit(std::move(path));
      intents[a].reset();  // its claim changed with its plan
    }
    // A fallback with no path keeps flying the last plan if there is one, else the mission.
  }

  // A cooperative UAV's claim: its autopilot flown ahead from where it is, as it will fly
  // unless it re-plans (guidance, turn rate, field edge and waypoints as in fly()), sampled
  // every decision step.
  [[nodiscard]] Intent claimed_path(const Flight& f) const {
    const UavMission& m = *f.mission;
    Autopilot ahead = f.autopilot;
    Intent out;
    out.path_m.push_back(ahead.pose.position);
    const int ticks_per_step = std::max(1, int(std::lround(sim_.step_s / sim_.tick_s)));
    const auto ticks = std::int64_t(std::ceil(sim_.intent_horizon_s / sim_.tick_s - 1e-9));
    double length_m = 0.0;
    std::int64_t k = 1;
    for (; k <= ticks; ++k) {
      FlownTick flown = ahead.fly(scenario_.field, m, sim_);
      flown.pose.position = scenario_.field.clamp(flown.pose.position);
      ahead.pose = flown.pose;
      ahead.advance(scenario_.field, m, sim_);
      if (k % ticks_per_step == 0 || ahead.finished(m)) {
        length_m += distance(out.path_m.back(), ahead.pose.position);
        out.path_m.push_back(ahead.pose.position);
      }
      if (ahead.finished(m)) break;
    }
    // The speed along the samples' chords, so that position_at() keeps to the clock.
    out.speed_mps = length_m / (double(std::min(k, ticks)) * sim_.tick_s);
    return out;
  }

  // The cell rule's crashes: two UAVs in one cell, or two that swapped cells since the last
  // step. Rather than testing every pair, the airborne UAVs are sorted by (cell, index) and by
  // (last cell, cell, index): a cell's UAVs are then one run of the first list, and the UAVs
  // that moved from cell B to cell A one run of the second, to be matched with each that moved
  // from A to B. The pairs are then taken in the all-pairs loop's order.
  void cell_crashes(double now) {
    const Field& field = scenario_.field;
    struct Moved {
      Cell from;
      Cell to;
      std::size_t index = 0;
    };
    const auto key = [](Cell c) { return std::pair(c.ix, c.iy); };
    const auto moved_less = [&](const Moved& a, const Moved& b) {
      return std::tuple(key(a.from), key(a.to), a.index) <
             std::tuple(key(b.from), key(b.to), b.index);
    };
    std::vector<Moved> now_cells;
    std::vector<Moved> moves;
    for (std::size_t i = 0; i < flights_.size(); ++i) {
      const Flight& f = flights_[i];
      if (!f.airborne) continue;
      const Cell c = field.cell_of(f.pose().position);
      now_cells.push_back({c, c, i});
      if (!(c == f.cell_at_last_step)) moves.push_back({f.cell_at_last_step, c, i});
    }
    std::sort(now_cells.begin(), now_cells.end(), moved_less);
    std::sort(moves.begin(), moves.end(), moved_less);

    std::vector<IndexPair> pairs;
    for (std::size_t a = 0; a < now_cells.size(); ++a) {
      for (std::size_t b = a + 1; b < now_cells.size() && now_cells[b].to == now_cells[a].to; ++b) {
        pairs.push_back({now_cells[a].index, now_cells[b].index});
      }
    }
    for (const Moved& m : moves) {
      // Those that moved the other way: from m's cell to its last one.
      const Moved reverse{m.to, m.from, 0};
      for (auto it = std::lower_bound(moves.begin(), moves.end(), reverse, moved_less);
           it != moves.end() && it->from == m.to && it->to == m.from; ++it) {
        if (m.index < it->index) pairs.push_back({m.index, it->index});
      }
    }
    std::sort(pairs.begin(), pairs.end());

    std::vector<std::size_t> hit;
    for (const auto [i, j] : pairs) {
      add_crash(now, i, j, distance(flights_[i].pose().position, flights_[j].pose().position));
      hit.push_back(i);
      hit.push_back(j);
    }
    remove_crashed(hit, now);
  }

  // One tick: every UAV flies from the same old state, then crashes and waypoints are checked.
  void fly(double now) {
    const Field& field = scenario_.field;
    std::vector<Pose> before(flights_.size());
    for (std::size_t i = 0; i < flights_.size(); ++i) {
      Flight& f = flights_[i];
      before[i] = f.pose();
      if (!f.airborne) continue;
      FlownTick flown = f.autopilot.fly(field, *f.mission, sim_);
      if (sim_.tick_kinematics() != TickKinematics::kTestbed &&
          !field.contains(flown.pose.position)) {
        flown.pose.position = field.clamp(flown.pose.position);
        ++metrics_.boundary_clamps;
      }
      f.outcome.distance_flown_m += f.autopilot.distance_to(flown.pose.position, field, sim_);
      f.autopilot.pose = flown.pose;
    }

    const double end = now + sim_.tick_s;
    // AU_UAV_ROS's evaluator (the sampled rule) takes each update in this order: the waypoints
    // reached, then every pair of the planes alive before it, a conflict for each closer than
    // the conflict distance and a collision for each closer than the crash distance, and only
    // then are the planes removed. So a plane's last waypoint and its collision can fall in
    // the same update, and a colliding pair is also a conflict.
    const bool evaluator = sim_.crash() == CrashRule::kSampled;
    if (evaluator) reach_waypoints(end);
    std::vector<std::size_t> hit;
    int conflicts = 0;
    // Broad phase: only pairs closer than the crash distance (under a rule that checks it
    // here), the conflict distance (the evaluator's) or the least separation so far can change
    // anything, so only those are found. They come in the all-pairs loop's order, so the crash
    // events, and every metric, are that loop's.
    TickMotion motion;
    for (std::size_t i = 0; i < flights_.size(); ++i) {
      if (flights_[i].airborne) motion.add(i, before[i].position, flights_[i].pose().position);
    }
    const bool crash_here = sim_.crash() == CrashRule::kDistance || evaluator;
    double floor_m = 0.0;
    if (crash_here) floor_m = sim_.crash_distance_m;
    if (evaluator) floor_m = std::max(floor_m, detect_.conflict_distance_m);
    // The haversine is within a few parts in 10^5 of the local metres (the course geodesy's
    // latitude is 111,200 m a degree, the sphere's 111,195): the broad phase finds every pair
    // it could put inside, and each is measured again by it.
    // The least separation too: the broad phase keeps the local metres' own, and the pairs
    // near it are measured again.
    const bool haversine = sim_.separation_model() == Separation::kHaversine;
    double& least_m = haversine ? planar_least_m_ : metrics_.min_separation_m;
    if (haversine) {
      floor_m = std::max(floor_m, std::isfinite(least_m) ? least_m : 0.0) * 1.001 + 0.01;
    }
    for (auto [pair, d] : tick_close_pairs(sim_.crash(), motion, floor_m, least_m)) {
      if (haversine) {
        d = earth_.distance_m(flights_[pair.first].pose().position,
                              flights_[pair.second].pose().position);
        metrics_.min_separation_m = std::min(metrics_.min_separation_m, d);
      }
      if (evaluator && d < detect_.conflict_distance_m) ++conflicts;
      if (crash_here && d < sim_.crash_distance_m) {
        add_crash(end, pair.first, pair.second, d);
        hit.push_back(pair.first);
        hit.push_back(pair.second);
      }
    }
    count_conflicts(end, conflicts);
    remove_crashed(hit, end);
    if (!evaluator) reach_waypoints(end);

    for (auto& f : flights_) {
      if (!f.airborne || !f.autopilot.finished(*f.mission)) continue;
      f.airborne = false;
      f.outcome.completed = true;
      f.outcome.completion_time_s = end;
    }
  }

  void reach_waypoints(double time) {
    for (auto& f : flights_) {
      if (!f.airborne) continue;
      while (const auto miss = f.autopilot.advance(scenario_.field, *f.mission, sim_)) {
        ++f.outcome.waypoints_reached;
        f.outcome.waypoint_passes.push_back({time, *miss});
        if (!sim_.reach_all) break;
      }
    }
  }

  void count_conflicts(double time, int conflicts) {
    metrics_.conflicts += conflicts;
    if (trace_ && conflicts > 0) trace_->conflicts.push_back({time, conflicts});
  }

  void add_crash(double time, std::size_t i, std::size_t j, double d) {
    const Flight& a = flights_[i];
    const Flight& b = flights_[j];
    metrics_.crash_events.push_back(
        {time, a.mission->id, b.mission->id, (a.pose().position + b.pose().position) * 0.5, d});
  }

  void remove_crashed(std::vector<std::size_t>& hit, double time) {
    for (const std::size_t i : hit) {
      Flight& f = flights_[i];
      if (f.crashed) continue;
      f.crashed = true;
      f.airborne = false;
      f.outcome.crashed = true;
      f.outcome.crash_time_s = time;
    }
  }

  void record_samples(double time) {
    if (!trace_) return;
    for (std::size_t i = 0; i < flights_.size(); ++i) {
      const Flight& f = flights_[i];
      auto& samples = trace_->samples[i];
      // After a UAV leaves the airspace one last sample marks how it left.
      if (!f.airborne && !samples.empty() &&
          (samples.back().phase == UavPhase::kCrashed || samples.back().phase == UavPhase::kDone)) {
        continue;
      }
      const UavPhase phase = f.crashed      ? UavPhase::kCrashed
                             : !f.airborne  ? UavPhase::kDone
                             : f.avoiding() ? UavPhase::kAvoiding
                                            : UavPhase::kCruise;
      samples.push_back({time, f.pose().position, f.pose().heading_rad, phase});
    }
  }

  RunOutput finish() {
    double ratio_sum = 0.0;
    double time_sum = 0.0;
    for (auto& f : flights_) {
      UavOutcome& o = f.outcome;
      if (o.crashed) ++metrics_.crashed_uavs;
      if (o.completed) {
        ++metrics_.missions_completed;
        time_sum += *o.completion_time_s;
        if (o.straight_length_m > 0.0) {
          // What it was short of its last waypoint on reaching it is added back, so that
          // straight flight scores 1.
          const double short_of_last_m = o.waypoint_passes.back().miss_m;
          o.deviation_ratio = (o.distance_flown_m + short_of_last_m) / o.straight_length_m;
          ratio_sum += *o.deviation_ratio;
          metrics_.deviation_ratio_max =
              std::max(metrics_.deviation_ratio_max.value_or(0.0), *o.deviation_ratio);
        }
      }
      metrics_.uavs.push_back(o);
    }
    metrics_.crashes = int(metrics_.crash_events.size());
    const int ratios =
        int(std::count_if(metrics_.uavs.begin(), metrics_.uavs.end(),
                          [](const UavOutcome& o) { return o.deviation_ratio.has_value(); }));
    if (ratios > 0) metrics_.deviation_ratio_mean = ratio_sum / ratios;
    if (metrics_.missions_completed > 0) {
      metrics_.time_to_complete_s_mean = time_sum / metrics_.missions_completed;
    }
    metrics_.survival_rate =
        metrics_.uav_count > 0
            ? double(metrics_.uav_count - metrics_.crashed_uavs) / metrics_.uav_count
            : 1.0;
    metrics_.plan_time_ms_p50 = percentile(plan_times_ms_, 0.50);
    metrics_.plan_time_ms_p99 = percentile(plan_times_ms_, 0.99);
    metrics_.plan_time_ms_max = percentile(plan_times_ms_, 1.0);
    return {std::move(metrics_), std::move(trace_)};
  }

  const Scenario& scenario_;
  const SimParams& sim_;
  const DetectParams& detect_;
  TestbedGeometry earth_;  // where the field lies, for separation=haversine
  double planar_least_m_ = std::numeric_limits<double>::infinity();  // its broad phase's
  std::vector<Flight> flights_;
  RunMetrics metrics_;
  std::vector<double> plan_times_ms_;
  int planning_threads_ = 1;
  std::optional<Trace> trace_;
};

}  // namespace

void check_run_limits(std::size_t uavs, const Field& field, const SimParams& sim, bool tracing) {
  check_limit(Limit::kUavs, double(uavs), "UAVs in the scenario");
  check_field_limits(field, "the scenario's field");
  check_limit(Limit::kTimeS, sim.max_time_s, "max_time_s");
  const double ticks = std::ceil(sim.max_time_s / sim.tick_s);
  check_limit(Limit::kTicks, ticks, "ticks in a run (max_time_s / tick_s)");
  if (tracing) {
    check_limit(Limit::kTraceSamples, ticks * double(uavs),
                "trace samples (UAVs x ticks, 40 bytes each)");
  }
}

RunOutput simulate(const Scenario& scenario, const Preset& preset,
                   const PlannerFactory& make_planner, const SimOptions& options) {
  check_run_limits(scenario.uavs.size(), scenario.field, preset.sim, options.record_trace);
  return Run(scenario, preset, make_planner, options).run();
}

}  // namespace uavca
