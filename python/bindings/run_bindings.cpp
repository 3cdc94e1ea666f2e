#include "run_bindings.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <optional>
#include <string>
#include <vector>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "io/replay_html.hpp"
#include "io/result_json.hpp"
#include "io/scenario_json.hpp"
#include "io/trace_json.hpp"
#include "json_bridge.hpp"
#include "python_planner.hpp"
#include "run_options.hpp"
#include "sim/simulator.hpp"
#include "study_command.hpp"

namespace py = pybind11;

namespace uavca::python {
namespace {}  // namespace

FlownPlanner flown_planner(py::handle planner, const std::vector<ParamOverride>& overrides,
                           const Preset& preset) {
  if (py::isinstance<py::str>(planner)) {
    const std::string name = planner.cast<std::string>();
    auto configured = app::configure_planners({name}, overrides, preset.planner_defaults);
    return {name, std::move(configured.front().second)};
  }
  PythonPlanner p = python_planner(py::reinterpret_borrow<py::object>(planner));
  if (!overrides.empty()) {
    throw InputError("parameter '" + overrides.front().key +
                     "' is not the simulation's, and a planner written in Python takes its "
                     "parameters itself");
  }
  return {p.name, std::move(p.make)};
}

app::RunOptions run_options(const std::string& preset, const std::vector<std::string>& sets) {
  app::RunOptions run;
  run.preset = preset;
  run.sets = sets;
  return run;
}

Scenario flown_scenario(const Scenario& scenario, Preset& preset, const std::string& source,
                        std::vector<std::string>& notes) {
  Scenario flown = preset.given.empty() ? scenario
                                        : parse_scenario(scenario_to_json(scenario), preset.world,
                                                         source, preset.given);
  for (std::string& note : app::adopt_run_world(flown, preset, source)) {
    notes.push_back(std::move(note));
  }
  return flown;
}

namespace {

// Every UAV's trajectory as numpy arrays: (T, 4) of time_s, x_m, y_m, heading_rad, and its
// phase at each sample (sim/trace.hpp's UavPhase: 0 cruise, 1 avoiding, 2 crashed, 3 done).
py::tuple trajectories(const Trace& trace) {
  py::list tracks, phases;
  for (const auto& samples : trace.samples) {
    py::array_t<double> t({py::ssize_t(samples.size()), py::ssize_t(4)});
    py::array_t<std::uint8_t> p(py::ssize_t(samples.size()));
    auto tm = t.mutable_unchecked<2>();
    auto pm = p.mutable_unchecked<1>();
    for (std::size_t i = 0; i < samples.size(); ++i) {
      tm(i, 0) = samples[i].time_s;
      tm(i, 1) = samples[i].position_m.x;
      tm(i, 2) = samples[i].position_m.y;
      tm(i, 3) = samples[i].heading_rad;
      pm(i) = std::uint8_t(samples[i].phase);
    }
    tracks.append(t);
    phases.append(p);
  }
  return py::make_tuple(tracks, phases);
}

py::dict simulate_binding(const Scenario& given_scenario, py::handle planner,
                          const std::string& preset_name, const std::vector<std::string>& sets,
                          int threads, bool record, const std::string& trace_path,
                          const std::string& html_path, const std::string& source) {
  std::vector<ParamOverride> overrides;
  Preset preset = run_options(preset_name, sets).resolve(&overrides);
  if (threads < 1 || threads > 1024) {
    throw InputError("threads must be from 1 to 1024, got " + std::to_string(threads));
  }
  std::vector<std::string> notes;
  const Scenario scenario = flown_scenario(given_scenario, preset, source, notes);
  const FlownPlanner flown = flown_planner(planner, overrides, preset);
  if (!trace_path.empty()) check_writable(trace_path);
  if (!html_path.empty()) check_writable(html_path);
  const bool tracing = record || !trace_path.empty() || !html_path.empty();

  RunOutput out;
  {
    py::gil_scoped_release release;
    out = simulate(scenario, preset, flown.make, {flown.name, tracing, threads});
    if (out.trace && (!trace_path.empty() || !html_path.empty())) {
      const std::string trace = trace_to_json(scenario, preset, out.metrics, *out.trace);
      if (!trace_path.empty()) write_file_atomically(trace_path, trace);
      if (!html_path.empty()) write_file_atomically(html_path, replay_html(trace, source).html);
    }
  }
  py::dict result;
  result["metrics"] = to_python(metrics_to_json(out.metrics));
  result["notes"] = notes;
  if (out.trace && record) {
    const py::tuple t = trajectories(*out.trace);
    result["trajectories"] = t[0];
    result["phases"] = t[1];
  }
  return result;
}

py::tuple study_binding(py::list planners, std::optional<std::vector<int>> uavs,
                        std::optional<std::vector<double>> fields, std::optional<int> scenarios,
                        std::optional<std::uint64_t> seed, std::optional<int> jobs,
                        std::optional<std::string> out, const std::string& shard,
                        const std::string& courses, bool report, bool check,
                        const std::string& preset, const std::vector<std::string>& sets) {
  app::StudyOptions o;
  o.run = run_options(preset, sets);
  o.exit_on_interrupt = false;
  o.report = report;
  o.check = check;
  o.shard = shard;
  o.courses = courses;
  if (planners.size() > 0) {
    o.planners_given = true;
    o.spec.planners.clear();
    for (const auto& p : planners) {
      if (py::isinstance<py::str>(p)) {
        o.spec.planners.push_back(p.cast<std::string>());
        continue;
      }
      PythonPlanner python = python_planner(py::reinterpret_borrow<py::object>(p));
      o.spec.planners.push_back(python.name);
      o.external_planners.push_back(
          {python.name, std::move(python.make), python.family, "written in Python"});
    }
  }
  if (uavs) {
    o.uavs_given = true;
    o.spec.uav_counts = *uavs;
    o.grid_options_given.push_back("uavs");
  }
  if (fields) {
    o.spec.fields_m = *fields;
    o.grid_options_given.push_back("fields");
  }
  if (scenarios) {
    o.spec.scenarios = *scenarios;
    o.grid_options_given.push_back("scenarios");
  }
  if (seed) {
    o.spec.seed = *seed;
    o.grid_options_given.push_back("seed");
  }
  if (jobs) o.jobs = *jobs;
  if (out) {
    o.out_given = true;
    o.out = *out;
  }
  // Ctrl-C reaches Python between batches: the study stops there, what is stored stays.
  o.poll = [] {
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  };
  int status = 0;
  {
    py::gil_scoped_release release;
    status = app::run_study_command(o);
  }
  return py::make_tuple(status, o.out);
}

}  // namespace

void bind_runs(py::module_& m) {
  m.def("_simulate", &simulate_binding, py::arg("scenario"), py::arg("planner"), py::arg("preset"),
        py::arg("sets"), py::arg("threads"), py::arg("record"), py::arg("trace"), py::arg("html"),
        py::arg("source"));
  m.def("_study", &study_binding, py::arg("planners"), py::arg("uavs"), py::arg("fields"),
        py::arg("scenarios"), py::arg("seed"), py::arg("jobs"), py::arg("out"), py::arg("shard"),
        py::arg("courses"), py::arg("report"), py::arg("check"), py::arg("preset"),
        py::arg("sets"));
}

}  // namespace uavca::python
