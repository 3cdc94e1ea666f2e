#include "python_planner.hpp"

#include <pybind11/numpy.h>

#include <cmath>
#include <memory>
#include <string_view>
#include <utility>
#include <vector>

#include "core/params.hpp"
#include "numpy_arrays.hpp"
#include "world/kinematics.hpp"

namespace py = pybind11;

namespace uavca::python {
namespace {

// The longest hold a decision may ask for: a command is flown as points along it, so a hold is
// bounded as a path is.
constexpr double kMaxHold_s = 300.0;

using Shared = std::shared_ptr<py::object>;

// The user's object, shared by every UAV's instance; released with the GIL taken, whichever
// thread lets it go last.
Shared share(py::object object) {
  return Shared(new py::object(std::move(object)), [](py::object* o) {
    py::gil_scoped_acquire gil;
    delete o;
  });
}

// What a Python planner is handed: numpy arrays of the UAV, its goal and its intruders.
py::dict observation(const PolicyRequest& s) {
  const auto n = py::ssize_t(s.intruders.size());
  py::array_t<double> own_frame({n, py::ssize_t(4)});
  py::array_t<double> world({n, py::ssize_t(4)});
  py::array_t<std::int64_t> ids(n);
  py::array_t<bool> cooperative(n);
  auto o = own_frame.mutable_unchecked<2>();
  auto w = world.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < n; ++i) {
    const Track& t = s.intruders[std::size_t(i)];
    const Vec2 at = in_own_frame(s.own.heading_rad, t.position_m - s.own.position);
    const Vec2 closing = in_own_frame(s.own.heading_rad, t.velocity_mps - s.own_velocity_mps);
    o(i, 0) = at.x;
    o(i, 1) = at.y;
    o(i, 2) = closing.x;
    o(i, 3) = closing.y;
    w(i, 0) = t.position_m.x;
    w(i, 1) = t.position_m.y;
    w(i, 2) = t.velocity_mps.x;
    w(i, 3) = t.velocity_mps.y;
    ids.mutable_at(i) = std::size_t(i) < s.intruder_ids.size()
                            ? std::int64_t(s.intruder_ids[std::size_t(i)])
                            : std::int64_t(-1);
    cooperative.mutable_at(i) = std::size_t(i) < s.intruder_intents.size()
                                    ? s.intruder_intents[std::size_t(i)].cooperative()
                                    : true;
  }
  py::dict d;
  d["uav"] = s.own_id;
  d["time_s"] = s.now_s;
  d["step_s"] = s.step_s;
  d["position_m"] = vector2(s.own.position);
  d["heading_rad"] = s.own.heading_rad;
  d["velocity_mps"] = vector2(s.own_velocity_mps);
  d["speed_mps"] = s.spec.speed_mps;
  d["max_turn_rate_rad_s"] = s.spec.max_turn_rate_rad_s;
  d["goal_m"] = vector2(s.goal_m);
  d["goal_own_m"] = vector2(in_own_frame(s.own.heading_rad, s.goal_m - s.own.position));
  d["later_waypoints_m"] = points(s.later_waypoints);
  d["intruders"] = own_frame;
  d["intruders_world"] = world;
  d["intruder_ids"] = ids;
  d["intruder_cooperative"] = cooperative;
  return d;
}

class Answer {
 public:
  Answer(const std::string& planner, std::uint64_t uav, double now_s, const char* method)
      : where_("planner '" + planner + "' (Python), UAV " + std::to_string(uav) + " at " +
               format_number(now_s) + " s: " + method + "() returned ") {}
  [[noreturn]] void fail(const std::string& what) const { throw PlannerError(where_ + what); }

 private:
  std::string where_;
};

double finite(const Answer& answer, py::handle value, const char* what) {
  double v = 0.0;
  try {
    v = py::cast<double>(value);
  } catch (const py::cast_error&) {
    answer.fail(std::string("a ") + what + " that is not a number (" +
                py::repr(value).cast<std::string>() + ")");
  }
  if (!std::isfinite(v)) answer.fail(std::string("a ") + what + " of " + format_number(v));
  return v;
}

double hold(const Answer& answer, py::handle value, double step_s) {
  if (value.is_none()) return step_s;
  const double h = finite(answer, value, "hold_s");
  if (!(h > 0.0) || h > kMaxHold_s) {
    answer.fail("a hold_s of " + format_number(h) + " s: a hold is more than 0 and at most " +
                format_number(kMaxHold_s) + " s");
  }
  return h;
}

VelocityCommand read_command(const Answer& answer, py::handle value, const UavSpec& spec,
                             double step_s) {
  if (value.is_none()) return VelocityCommand::to_goal();
  const auto turn = [&](py::handle rate, py::handle held) {
    const double r = finite(answer, rate, "turn rate");
    if (std::abs(r) > spec.max_turn_rate_rad_s * (1.0 + 1e-9)) {
      answer.fail("a turn rate of " + format_number(r) + " rad/s, beyond the UAV's " +
                  format_number(spec.max_turn_rate_rad_s) + " rad/s");
    }
    return VelocityCommand::turn(r, hold(answer, held, step_s));
  };
  const auto heading = [&](py::handle h, py::handle held) {
    return VelocityCommand::heading(finite(answer, h, "heading"), hold(answer, held, step_s));
  };
  // A uavca.Command (python/uavca/planning.py), or anything shaped as one.
  if (py::hasattr(value, "kind") && py::hasattr(value, "hold_s")) {
    const std::string kind = py::str(value.attr("kind")).cast<std::string>();
    if (kind == "to_goal") return VelocityCommand::to_goal();
    if (kind == "heading") return heading(value.attr("heading_rad"), value.attr("hold_s"));
    if (kind == "turn") return turn(value.attr("turn_rate_rad_s"), value.attr("hold_s"));
    answer.fail("a command of kind '" + kind + "' (to_goal, heading or turn)");
  }
  if (py::isinstance<py::dict>(value)) {
    const py::dict d = value.cast<py::dict>();
    const py::object held = d.contains("hold_s") ? py::object(d["hold_s"]) : py::none();
    const bool has_heading = d.contains("heading_rad"), has_turn = d.contains("turn_rate_rad_s");
    if (has_heading != has_turn) {
      return has_heading ? heading(d["heading_rad"], held) : turn(d["turn_rate_rad_s"], held);
    }
    answer.fail("a dict with " + std::string(has_heading ? "both" : "neither") +
                " of heading_rad and turn_rate_rad_s");
  }
  if (py::isinstance<py::bool_>(value) || py::isinstance<py::str>(value) ||
      !(py::isinstance<py::float_>(value) || py::isinstance<py::int_>(value) ||
        py::hasattr(value, "__float__"))) {
    answer.fail(py::repr(value).cast<std::string>() +
                "; a decision is None (fly to the goal), a heading in radians, a uavca.Command "
                "or a dict with heading_rad or turn_rate_rad_s (and hold_s)");
  }
  return VelocityCommand::heading(finite(answer, value, "heading"), step_s);
}

class PythonPolicy final : public VelocityPolicy {
 public:
  PythonPolicy(Shared object, std::string name)
      : object_(std::move(object)), name_(std::move(name)) {}

  PolicyResult command(const PolicyRequest& r) override {
    py::gil_scoped_acquire gil;
    const py::object answer = object_->attr("decide")(observation(r));
    return {read_command(Answer(name_, r.own_id, r.now_s, "decide"), answer, r.spec, r.step_s), 1};
  }
  [[nodiscard]] std::string_view work_unit() const override { return "decisions"; }

 private:
  Shared object_;
  std::string name_;
};

class PythonPathPlanner final : public PathPlanner {
 public:
  PythonPathPlanner(Shared object, std::string name)
      : object_(std::move(object)), name_(std::move(name)) {}

  PlanResult plan(const PlanRequest& r) override {
    py::gil_scoped_acquire gil;
    py::dict request = observation(policy_request(r));
    request["field_m"] = r.field != nullptr ? r.field->size_m : 0.0;
    request["cell_m"] = r.field != nullptr ? r.field->cell_m : 0.0;
    request["acceptance_radius_m"] = r.acceptance_radius_m;
    request["traffic_density_per_km2"] = r.traffic_density_per_km2;
    const py::object answer = object_->attr("plan")(request);
    const Answer said(name_, r.own_id, r.now_s, "plan");
    PlanResult result;
    if (answer.is_none()) return result;  // kKeepRoute: fly the mission
    const auto refuse = [&](const std::string& what) {
      said.fail(what +
                "; a path is an (n, 2) array of points in metres, n >= 1, or None to fly the "
                "mission");
    };
    // numpy would read a string or a dict as an array of one object.
    if (py::isinstance<py::str>(answer) || py::isinstance<py::dict>(answer)) {
      refuse(py::repr(answer).cast<std::string>());
    }
    const auto path =
        py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(answer);
    if (!path) {
      PyErr_Clear();
      refuse(py::repr(answer).cast<std::string>());
    }
    if (path.ndim() != 2 || path.shape(1) != 2 || path.shape(0) < 1) {
      std::string shape;
      for (py::ssize_t i = 0; i < path.ndim(); ++i) {
        if (i > 0) shape += ", ";
        shape += std::to_string(path.shape(i));
      }
      refuse("an array of shape (" + shape + ")");
    }
    const auto p = path.unchecked<2>();
    for (py::ssize_t i = 0; i < p.shape(0); ++i) {
      const Vec2 point{p(i, 0), p(i, 1)};
      if (!std::isfinite(point.x) || !std::isfinite(point.y)) {
        said.fail("a path whose point " + std::to_string(i) + " is (" + format_number(point.x) +
                  ", " + format_number(point.y) + ")");
      }
      result.path_m.push_back(point);
    }
    result.status = PlanStatus::kPlanned;
    return result;
  }

 private:
  Shared object_;
  std::string name_;
};

std::string name_of(py::handle object) {
  if (py::hasattr(object, "name") && py::isinstance<py::str>(object.attr("name"))) {
    return object.attr("name").cast<std::string>();
  }
  std::string name = py::str(py::type::of(object).attr("__name__")).cast<std::string>();
  for (char& c : name) c = char(std::tolower(static_cast<unsigned char>(c)));
  return name;
}

}  // namespace

bool is_python_planner(py::handle object) {
  return py::hasattr(object, "decide") || py::hasattr(object, "plan");
}

PythonPlanner python_planner(py::object object) {
  const bool decides = py::hasattr(object, "decide"), plans = py::hasattr(object, "plan");
  if (decides == plans) {
    throw py::type_error(
        std::string("a planner is a registered planner's name (uavca.planners()) or an object "
                    "with a decide(observation) method (a velocity policy) or a plan(request) "
                    "method (a path planner); this ") +
        py::str(py::type::of(object).attr("__name__")).cast<std::string>() + " has " +
        (decides ? "both" : "neither"));
  }
  PythonPlanner p;
  p.name = name_of(object);
  p.family = decides ? PlannerFamily::kVelocityPolicy : PlannerFamily::kPathPlanner;
  const Shared shared = share(std::move(object));
  const std::string name = p.name;
  if (decides) {
    p.make = [shared, name] { return Planner(std::make_unique<PythonPolicy>(shared, name)); };
  } else {
    p.make = [shared, name] { return Planner(std::make_unique<PythonPathPlanner>(shared, name)); };
  }
  return p;
}

}  // namespace uavca::python
