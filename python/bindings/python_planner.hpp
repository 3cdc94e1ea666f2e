#pragma once
// A planner written in Python, flown like a registered one: an object with decide(observation)
// is a velocity policy, one with plan(request) a path planner (plan/planner.hpp's two fronts).
// The simulator asks it as it asks any planner, with the GIL taken for the call only, so a run
// of built-in planners never holds it. What it answers is checked: a command or path that is
// not a finite one of the documented shapes is a PlannerError naming the planner, the UAV and
// the time, never a crash; an exception it raises reaches the caller as it was raised.
#include <pybind11/pybind11.h>

#include <stdexcept>
#include <string>

#include "plan/planner.hpp"

namespace uavca::python {

// What a Python planner answered that no UAV can fly.
class PlannerError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct PythonPlanner {
  std::string name;  // its `name` attribute, else its class's name in lower case
  PlannerFamily family = PlannerFamily::kVelocityPolicy;
  PlannerFactory make;
};

// Whether `object` is a planner written in Python (it has decide or plan).
[[nodiscard]] bool is_python_planner(pybind11::handle object);
// TypeError when it has neither method or both.
[[nodiscard]] PythonPlanner python_planner(pybind11::object object);

}  // namespace uavca::python
