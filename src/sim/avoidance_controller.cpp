#include "sim/avoidance_controller.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>

#include "sim/guidance.hpp"

namespace uavca {
namespace {

// One pilot's re-plan in a decision step: its request, the intruders it points into, and what
// came back.
struct Replan {
  const Pilot* pilot = nullptr;
  std::vector<Track> intruders;
  std::vector<Intent> intruder_intents;
  std::vector<std::uint64_t> intruder_ids;
  PlanRequest request;
  std::optional<Decision> result;
  double elapsed_ms = 0.0;
  // Points the request at this re-plan's own intruders (after it has stopped moving).
  void bind() {
    request.intruders = intruders;
    request.intruder_intents = intruder_intents;
    request.intruder_ids = intruder_ids;
  }
  void ask() {
    const auto started = std::chrono::steady_clock::now();
    if (PathPlanner* planner = pilot->planner->path_planner()) {
      result = Decision{planner->plan(request), std::nullopt};
    } else {
      result = command(*pilot->planner->velocity_policy());
    }
    elapsed_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started)
            .count();
  }
  // A velocity policy asked from the request's own state, intruders and goal, and its command
  // turned into the path that flies it.
  [[nodiscard]] Decision command(VelocityPolicy& policy) const {
    const PolicyResult answer = policy.command(policy_request(request));
    Decision d;
    d.plan.status = PlanStatus::kPlanned;
    d.plan.path_m = command_path(answer.command, request.own, request.spec.speed_mps,
                                 request.step_s, request.goal_m);
    d.policy_work = answer.work;
    return d;
  }
};

// The re-plans of `unasked` on `threads` threads (this one among them), each taking the next
// unasked one: each call writes only its own Replan, and plans its own UAV.
void ask_in_parallel(const std::vector<Replan*>& unasked, int threads) {
  std::atomic<std::size_t> next{0};
  std::mutex failure_mutex;
  std::exception_ptr failure;
  const auto work = [&] {
    for (std::size_t k; (k = next.fetch_add(1)) < unasked.size();) {
      try {
        unasked[k]->ask();
      } catch (...) {
        const std::lock_guard lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        next = unasked.size();
      }
    }
  };
  {
    std::vector<std::jthread> helpers;
    const auto helper_count = std::min(std::size_t(threads) - 1, unasked.size() - 1);
    for (std::size_t t = 0; t < helper_count; ++t) helpers.emplace_back(work);
    work();
  }
  if (failure) std::rethrow_exception(failure);
}

}  // namespace

AvoidanceController::AvoidanceController(ControllerSettings settings)
    : settings_(std::move(settings)),
      replan_steps_(
          std::max(1, int(std::ceil(settings_.detect.replan_period_s / settings_.step_s - 1e-9)))) {
  settings_.planning_threads = std::max(1, settings_.planning_threads);
}

void AvoidanceController::decide(double now_s, const AirPicture& picture,
                                 std::span<const Pilot> pilots, const Field& field,
                                 PilotDriver& driver) const {
  const auto& threat = picture.alerts.threat;
  const auto& in_alert = picture.alerts.in_alert;

  // What each UAV shares of its intent, made when an intruder's planner first asks for it and
  // made again when the UAV re-plans: a UAV planning later in the step sees the fresh claim
  // (prioritised planning in the pilots' order).
  std::vector<std::optional<Intent>> claims(picture.tracks.size());
  const auto intent_of = [&](std::size_t b, bool with_path) -> Intent {
    const bool cooperative = picture.cooperative[b] != 0;
    if (!with_path || !cooperative) return {cooperative, {}, 0.0};
    if (!claims[b]) claims[b] = driver.claimed_path(b);
    return *claims[b];
  };
  const double traffic_density_per_km2 =
      double(picture.tracks.size()) / (field.size_m * field.size_m / 1e6);

  // The re-plans of this step, asked in the pilots' order. A planner that reads claimed paths
  // sees the claims made earlier in the step, so those are asked one after another, each
  // result applied before the next request is made; the others read nothing another UAV's plan
  // changes, so their requests are all made first, asked at once on planning_threads threads,
  // and their results applied in the same order: the same decisions.
  std::vector<Replan> replans;
  const auto apply_pending = [&] {
    // Below this many re-plans in a step, starting threads costs more than it saves.
    constexpr std::size_t kParallelFrom = 32;
    std::vector<Replan*> unasked;
    for (Replan& r : replans) {
      if (r.result) continue;
      r.bind();
      unasked.push_back(&r);
    }
    if (settings_.planning_threads > 1 && unasked.size() >= kParallelFrom) {
      ask_in_parallel(unasked, settings_.planning_threads);
    } else {
      for (Replan* r : unasked) r->ask();
    }
    for (Replan& r : replans) {
      if (driver.apply(*r.pilot, *r.result, r.elapsed_ms)) claims[r.pilot->track].reset();
    }
    replans.clear();
  };

  for (const Pilot& pilot : pilots) {
    AvoidanceState& state = *pilot.state;
    const std::size_t a = pilot.track;
    const bool was_avoiding = state.avoiding();
    if (!state.hold.update(now_s, threat[a] != 0, !in_alert[a].empty(), settings_.detect)) {
      driver.cruise(pilot);
      continue;
    }
    if (!was_avoiding) state.steps_since_plan = replan_steps_;  // plan at once when it starts
    if (++state.steps_since_plan < replan_steps_) continue;
    if (!driver.may_plan(pilot)) continue;
    state.steps_since_plan = 0;

    const bool with_paths = pilot.planner->reads_claimed_paths();
    const bool in_order = with_paths || !pilot.planner->plans_independently();
    // The earlier re-plans first, so that this request sees the claims they make.
    if (in_order) apply_pending();
    Replan r;
    r.pilot = &pilot;
    for (const std::size_t b : in_alert[a]) {
      r.intruders.push_back(picture.tracks[b]);
      r.intruder_intents.push_back(intent_of(b, with_paths));
      r.intruder_ids.push_back(picture.ids[b]);
    }
    PlanRequest& request = r.request;
    request.field = &field;
    request.now_s = now_s;
    request.step_s = settings_.step_s;
    request.own = pilot.pose;
    request.own_velocity_mps = picture.tracks[a].velocity_mps;
    request.spec = pilot.spec;
    request.goal_m = pilot.goal_m;
    request.later_waypoints = pilot.later_waypoints;
    if (a < picture.ids.size()) request.own_id = picture.ids[a];
    request.acceptance_radius_m = settings_.acceptance_radius_m;
    if (with_paths) request.own_intent = intent_of(a, true);
    request.traffic_density_per_km2 = traffic_density_per_km2;
    request.explain_steps = settings_.explain_steps;
    replans.push_back(std::move(r));
    if (in_order) apply_pending();
  }
  apply_pending();
}

}  // namespace uavca
