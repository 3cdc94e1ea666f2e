#include "environment.hpp"

#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "core/angle.hpp"
#include "core/error.hpp"
#include "detect/conflict_detector.hpp"
#include "detect/cpa.hpp"
#include "io/result_json.hpp"
#include "json_bridge.hpp"
#include "numpy_arrays.hpp"
#include "run_bindings.hpp"
#include "sim/simulator.hpp"

namespace py = pybind11;

namespace uavca::python {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// The agent as its UAV's planner (Control::kAvoiding): asked while the UAV avoids, it answers
// with the agent's action for the step, held as long as the registered policies hold theirs.
class ActionPolicy final : public VelocityPolicy {
 public:
  static constexpr double kHoldSteps = 3.0;
  ActionPolicy(std::shared_ptr<const std::vector<double>> actions, ActionKind kind)
      : actions_(std::move(actions)), kind_(kind) {}
  PolicyResult command(const PolicyRequest& r) override {
    const double a = r.own_id < actions_->size() ? (*actions_)[r.own_id] : std::nan("");
    if (std::isnan(a)) return {VelocityCommand::to_goal(), 1};
    const double hold_s = kHoldSteps * r.step_s;
    return {kind_ == ActionKind::kHeading ? VelocityCommand::heading(a, hold_s)
                                          : VelocityCommand::turn(a, hold_s),
            1};
  }
  [[nodiscard]] std::string_view work_unit() const override { return "actions"; }

 private:
  std::shared_ptr<const std::vector<double>> actions_;
  ActionKind kind_;
};

}  // namespace

Environment::Environment(Preset preset, PlannerFactory planner, std::string planner_name,
                         EnvironmentSettings settings)
    : preset_(std::move(preset)),
      planner_(std::move(planner)),
      planner_name_(std::move(planner_name)),
      settings_(settings) {
  if (settings_.intruder_slots < 0 || settings_.intruder_slots > 64) {
    throw InputError("intruders must be from 0 to 64, got " +
                     std::to_string(settings_.intruder_slots));
  }
  if (settings_.max_steps < 0) throw InputError("max_steps must be 0 (none) or more");
  if (settings_.control == Control::kAvoiding) {
    asked_actions_ = std::make_shared<std::vector<double>>();
    const std::shared_ptr<const std::vector<double>> actions = asked_actions_;
    const ActionKind kind = settings_.action;
    planner_ = [actions, kind] { return Planner(std::make_unique<ActionPolicy>(actions, kind)); };
    planner_name_ = "agents";
  }
}

const World& Environment::world() const {
  if (!world_) throw std::logic_error("the environment has not been reset");
  return *world_;
}

py::tuple Environment::reset(const Scenario& given) {
  flown_ = preset_;
  std::vector<std::string> notes;
  const Scenario scenario = flown_scenario(given, flown_, "scenario", notes);
  check_run_limits(scenario.uavs.size(), scenario.field, flown_.sim, false);
  world_ = std::make_unique<World>(scenario, flown_, planner_, SimOptions{planner_name_, false});
  final_.reset();
  agents_.clear();
  for (std::size_t i = 0; i < scenario.uavs.size(); ++i) {
    if (scenario.uavs[i].cooperative) agents_.push_back(i);
  }
  remaining_before_.assign(agents_.size(), 0.0);
  flown_before_.assign(agents_.size(), 0.0);
  gone_.assign(agents_.size(), 0);
  for (std::size_t j = 0; j < agents_.size(); ++j) {
    remaining_before_[j] = remaining_m(world_->flights()[agents_[j]]);
  }
  steps_ = 0;
  truncated_ = false;
  std::vector<char> in_conflict;
  return py::make_tuple(observe(&in_conflict), notes);
}

double Environment::remaining_m(const FlyingUav& f) const {
  const auto& wps = f.mission->waypoints;
  const std::size_t next = f.autopilot.next_waypoint;
  if (next >= wps.size()) return 0.0;
  double left = distance(f.pose().position, wps[next]);
  for (std::size_t k = next + 1; k < wps.size(); ++k) left += distance(wps[k - 1], wps[k]);
  return left;
}

// What every agent sees: the tracks the detector will see at the next decision step (velocity
// from the last movement; at time 0, along the heading), its goal, and its k nearest intruders
// in alert range with their closest approach.
py::array_t<double> Environment::observe(std::vector<char>* in_conflict) const {
  const World& w = world();
  const auto flights = w.flights();
  const bool first = w.time_s() == 0.0;
  const double step_s = flown_.sim.step_s;
  std::vector<Track> tracks;
  std::vector<std::size_t> track_of(flights.size(), SIZE_MAX);
  for (std::size_t i = 0; i < flights.size(); ++i) {
    const FlyingUav& f = flights[i];
    if (!f.airborne) continue;
    const Vec2 v = first ? heading_unit(f.pose().heading_rad) * f.mission->spec.speed_mps
                         : (f.pose().position - f.position_at_last_step) / step_s;
    track_of[i] = tracks.size();
    tracks.push_back({f.pose().position, v});
  }
  const AlertPicture alerts = alert_picture(tracks, flown_.detect);
  const int k = settings_.intruder_slots;
  const auto agents = py::ssize_t(agents_.size());
  py::array_t<double> obs({agents, py::ssize_t(observation_size())});
  auto o = obs.mutable_unchecked<2>();
  std::fill(obs.mutable_data(), obs.mutable_data() + obs.size(), 0.0);
  in_conflict->assign(agents_.size(), 0);
  std::vector<std::pair<double, std::size_t>> near;
  for (py::ssize_t j = 0; j < agents; ++j) {
    const FlyingUav& f = flights[agents_[std::size_t(j)]];
    const std::size_t t = track_of[agents_[std::size_t(j)]];
    if (t == SIZE_MAX || f.autopilot.finished(*f.mission)) continue;
    const Pose& pose = f.pose();
    const Vec2 goal = f.mission->waypoints[f.autopilot.next_waypoint];
    const Vec2 to_goal = in_own_frame(pose.heading_rad, goal - pose.position);
    o(j, 0) = to_goal.x;
    o(j, 1) = to_goal.y;
    o(j, 2) = distance(goal, pose.position);
    o(j, 3) = pose.position.x;
    o(j, 4) = pose.position.y;
    o(j, 5) = std::sin(pose.heading_rad);
    o(j, 6) = std::cos(pose.heading_rad);
    o(j, 7) = double(f.mission->waypoints.size() - f.autopilot.next_waypoint);
    o(j, 8) = alerts.threat[t] ? 1.0 : 0.0;
    o(j, 9) = f.avoidance.avoiding() ? 1.0 : 0.0;
    o(j, 10) = f.mission->spec.speed_mps;
    (*in_conflict)[std::size_t(j)] = alerts.threat[t];
    near.clear();
    for (const std::size_t b : alerts.in_alert[t]) {
      near.push_back({distance(tracks[b].position_m, pose.position), b});
    }
    const auto slots = std::min<std::size_t>(std::size_t(k), near.size());
    std::partial_sort(near.begin(), near.begin() + std::ptrdiff_t(slots), near.end());
    for (std::size_t s = 0; s < slots; ++s) {
      const Track& them = tracks[near[s].second];
      const Vec2 at = them.position_m - pose.position;
      const Vec2 closing = them.velocity_mps - tracks[t].velocity_mps;
      const double tau =
          std::clamp(closest_approach(tracks[t], them).tau_s, 0.0, flown_.detect.lookahead_s);
      const Vec2 own_at = in_own_frame(pose.heading_rad, at);
      const Vec2 own_closing = in_own_frame(pose.heading_rad, closing);
      const py::ssize_t c = kOwnFeatures + py::ssize_t(s) * kSlotFeatures;
      o(j, c + 0) = 1.0;
      o(j, c + 1) = own_at.x;
      o(j, c + 2) = own_at.y;
      o(j, c + 3) = own_closing.x;
      o(j, c + 4) = own_closing.y;
      o(j, c + 5) = tau;
      o(j, c + 6) = norm(at + closing * tau);
    }
  }
  return obs;
}

py::tuple Environment::step(
    py::array_t<double, py::array::c_style | py::array::forcecast> actions) {
  if (!world_) throw std::logic_error("the environment has not been reset");
  World& w = *world_;
  if (over()) throw InputError("the episode is over: reset() starts another");
  if (actions.ndim() != 1 || actions.shape(0) != py::ssize_t(agents_.size())) {
    throw InputError("actions: expected an array of " + std::to_string(agents_.size()) +
                     " (one per possible agent, NaN to fly the mission), got shape (" +
                     (actions.ndim() ? std::to_string(actions.shape(0)) : std::string()) + ")");
  }
  const auto a = actions.unchecked<1>();
  std::vector<std::optional<Steering>> steering(w.flights().size());
  if (asked_actions_) asked_actions_->assign(w.flights().size(), std::nan(""));
  for (std::size_t j = 0; j < agents_.size(); ++j) {
    const double act = a(py::ssize_t(j));
    if (gone_[j] || std::isnan(act)) continue;
    const FlyingUav& f = w.flights()[agents_[j]];
    const std::string who = "actions[" + std::to_string(j) + "] (agent " + f.mission->id + ")";
    if (settings_.action == ActionKind::kHeading) {
      if (!(std::abs(act) <= kTwoPi)) {
        throw InputError(who + ": a heading of " + format_number(act) +
                         " rad, outside [-2 pi, 2 pi] (NaN flies the mission)");
      }
      if (asked_actions_) {
        (*asked_actions_)[agents_[j]] = wrap_two_pi(act);
      } else {
        steering[agents_[j]] = Steering::heading(wrap_two_pi(act));
      }
    } else {
      const double limit = f.mission->spec.max_turn_rate_rad_s;
      if (!(std::abs(act) <= limit * (1.0 + 1e-12))) {
        throw InputError(who + ": a turn rate of " + format_number(act) +
                         " rad/s, beyond its limit of " + format_number(limit) +
                         " rad/s (NaN flies the mission)");
      }
      if (asked_actions_) {
        (*asked_actions_)[agents_[j]] = std::clamp(act, -limit, limit);
      } else {
        steering[agents_[j]] = Steering::turn(std::clamp(act, -limit, limit));
      }
    }
  }
  {
    py::gil_scoped_release release;  // a planner written in Python takes it back to decide
    if (asked_actions_) {
      w.step();  // the agents answer as their UAVs' planners, when asked
    } else {
      w.step(steering);
    }
  }
  ++steps_;
  std::vector<char> in_conflict;
  py::array_t<double> obs = observe(&in_conflict);
  const auto agents = py::ssize_t(agents_.size());
  py::array_t<double> rewards(agents);
  py::array_t<bool> terminated(agents), truncated(agents);
  const bool out_of_time = w.over() || (settings_.max_steps > 0 && steps_ >= settings_.max_steps);
  const RewardWeights& weights = settings_.rewards;
  for (std::size_t j = 0; j < agents_.size(); ++j) {
    const FlyingUav& f = w.flights()[agents_[j]];
    double reward = 0.0;
    bool ends = false, cut = false;
    if (!gone_[j]) {
      const double remaining = f.outcome.completed ? 0.0 : remaining_m(f);
      const double progress = remaining_before_[j] - remaining;
      const double flown = f.outcome.distance_flown_m - flown_before_[j];
      reward = weights.progress * progress + weights.deviation * std::max(0.0, flown - progress) +
               weights.conflict * double(in_conflict[j]) + (f.crashed ? weights.crash : 0.0) +
               (f.outcome.completed ? weights.completion : 0.0);
      remaining_before_[j] = remaining;
      flown_before_[j] = f.outcome.distance_flown_m;
      ends = f.crashed || f.outcome.completed;
      cut = !ends && out_of_time;
      gone_[j] = ends || cut ? 1 : 0;
    }
    rewards.mutable_at(py::ssize_t(j)) = reward;
    terminated.mutable_at(py::ssize_t(j)) = ends;
    truncated.mutable_at(py::ssize_t(j)) = cut;
  }
  truncated_ = truncated_ || out_of_time;
  return py::make_tuple(obs, rewards, terminated, truncated);
}

bool Environment::over() const {
  return truncated_ || std::all_of(gone_.begin(), gone_.end(), [](char g) { return g != 0; });
}

double Environment::time_s() const { return to_written_time_s(world().time_s()); }

py::array_t<bool> Environment::alive() const {
  py::array_t<bool> a(py::ssize_t(agents_.size()));
  for (std::size_t j = 0; j < agents_.size(); ++j) a.mutable_at(py::ssize_t(j)) = !gone_[j];
  return a;
}

std::vector<std::string> Environment::agent_ids() const {
  std::vector<std::string> ids;
  for (const std::size_t i : agents_) ids.push_back(world().flights()[i].mission->id);
  return ids;
}

py::dict Environment::infos() const {
  const auto n = py::ssize_t(agents_.size());
  py::array_t<int> reached(n), total(n);
  py::array_t<bool> crashed(n), completed(n);
  py::array_t<double> flown(n);
  for (std::size_t j = 0; j < agents_.size(); ++j) {
    const FlyingUav& f = world().flights()[agents_[j]];
    reached.mutable_at(py::ssize_t(j)) = f.outcome.waypoints_reached;
    total.mutable_at(py::ssize_t(j)) = int(f.mission->waypoints.size());
    crashed.mutable_at(py::ssize_t(j)) = f.crashed;
    completed.mutable_at(py::ssize_t(j)) = f.outcome.completed;
    flown.mutable_at(py::ssize_t(j)) = f.outcome.distance_flown_m;
  }
  py::dict d;
  d["time_s"] = time_s();
  d["waypoints_reached"] = reached;
  d["waypoints_total"] = total;
  d["crashed"] = crashed;
  d["completed"] = completed;
  d["distance_flown_m"] = flown;
  return d;
}

py::tuple Environment::observation_bounds() const {
  const World& w = world();
  const double field = w.scenario().field.size_m;
  const double diagonal = field * std::sqrt(2.0);
  const double range = std::max(flown_.detect.alert_range_m, flown_.detect.conflict_distance_m);
  double fastest = 0.0;
  std::size_t most_waypoints = 0;
  for (const auto& m : w.scenario().uavs) {
    fastest = std::max(fastest, m.spec.speed_mps);
    most_waypoints = std::max(most_waypoints, m.waypoints.size());
  }
  std::vector<double> low{-diagonal, -diagonal, 0.0, 0.0, 0.0, -1.0, -1.0, 0.0, 0.0, 0.0, 0.0};
  std::vector<double> high{diagonal, diagonal, diagonal, field,
                           field,    1.0,      1.0,      double(most_waypoints),
                           1.0,      1.0,      fastest};
  for (int s = 0; s < settings_.intruder_slots; ++s) {
    low.insert(low.end(), {0.0, -range, -range, -2.0 * fastest, -2.0 * fastest, 0.0, 0.0});
    high.insert(high.end(), {1.0, range, range, 2.0 * fastest, 2.0 * fastest,
                             flown_.detect.lookahead_s, range});
  }
  return py::make_tuple(py::array_t<double>(py::ssize_t(low.size()), low.data()),
                        py::array_t<double>(py::ssize_t(high.size()), high.data()));
}

py::tuple Environment::action_bounds() const {
  const auto n = py::ssize_t(agents_.size());
  py::array_t<double> low(n), high(n);
  for (std::size_t j = 0; j < agents_.size(); ++j) {
    const double limit = settings_.action == ActionKind::kHeading
                             ? kTwoPi
                             : world().flights()[agents_[j]].mission->spec.max_turn_rate_rad_s;
    low.mutable_at(py::ssize_t(j)) = -limit;
    high.mutable_at(py::ssize_t(j)) = limit;
  }
  return py::make_tuple(low, high);
}

py::object Environment::metrics() {
  if (!world_) throw std::logic_error("the environment has not been reset");
  if (!over()) return to_python(metrics_to_json(world_->metrics_so_far()));
  if (!final_) final_ = world_->finish().metrics;
  return to_python(metrics_to_json(*final_));
}

namespace {

RewardWeights reward_weights(const py::dict& given) {
  RewardWeights w;
  const std::vector<std::pair<const char*, double*>> terms{{"progress", &w.progress},
                                                           {"deviation", &w.deviation},
                                                           {"conflict", &w.conflict},
                                                           {"crash", &w.crash},
                                                           {"completion", &w.completion}};
  for (const auto& [key, value] : given) {
    const std::string name = py::str(key).cast<std::string>();
    const auto term =
        std::find_if(terms.begin(), terms.end(), [&](const auto& t) { return name == t.first; });
    if (term == terms.end()) {
      throw InputError("rewards: no term '" + name +
                       "' (progress, deviation, conflict, crash, completion)");
    }
    double v = 0.0;
    try {
      v = value.cast<double>();
    } catch (const py::cast_error&) {
      throw InputError("rewards['" + name + "']: expected a number");
    }
    if (!std::isfinite(v)) throw InputError("rewards['" + name + "']: not a finite number");
    *term->second = v;
  }
  return w;
}

}  // namespace

void bind_environment(py::module_& m) {
  py::class_<Environment>(m, "_Environment")
      .def(py::init([](const std::string& preset_name, const std::vector<std::string>& sets,
                       py::handle planner, const std::string& action, const std::string& control,
                       int intruders, const py::dict& rewards, std::int64_t max_steps) {
             std::vector<ParamOverride> overrides;
             Preset preset = run_options(preset_name, sets).resolve(&overrides);
             FlownPlanner flown = flown_planner(planner, overrides, preset);
             EnvironmentSettings settings;
             if (action == "heading") {
               settings.action = ActionKind::kHeading;
             } else if (action == "turn_rate") {
               settings.action = ActionKind::kTurnRate;
             } else {
               throw InputError("action '" + action + "': heading or turn_rate");
             }
             if (control == "always") {
               settings.control = Control::kAlways;
             } else if (control == "avoiding") {
               settings.control = Control::kAvoiding;
               if (!py::isinstance<py::str>(planner) || planner.cast<std::string>() != "none") {
                 throw InputError(
                     "control='avoiding' makes the agents their UAVs' planners; planner= "
                     "does not apply");
               }
             } else {
               throw InputError("control '" + control + "': always or avoiding");
             }
             settings.intruder_slots = intruders;
             settings.rewards = reward_weights(rewards);
             settings.max_steps = max_steps;
             return std::make_unique<Environment>(std::move(preset), std::move(flown.make),
                                                  flown.name, settings);
           }),
           py::arg("preset"), py::arg("sets"), py::arg("planner"), py::arg("action"),
           py::arg("control"), py::arg("intruders"), py::arg("rewards"), py::arg("max_steps"))
      .def("reset", &Environment::reset, py::arg("scenario"))
      .def("step", &Environment::step, py::arg("actions"))
      .def_property_readonly("observation_size", &Environment::observation_size)
      .def("observation_bounds", &Environment::observation_bounds)
      .def("action_bounds", &Environment::action_bounds)
      .def("agent_ids", &Environment::agent_ids)
      .def("alive", &Environment::alive)
      .def("infos", &Environment::infos)
      .def("over", &Environment::over)
      .def("metrics", &Environment::metrics);
}

}  // namespace uavca::python
