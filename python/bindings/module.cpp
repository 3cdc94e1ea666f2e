// uavca._uavca: the engine as a Python extension. The public module is python/uavca/, which
// wraps these in Python's idiom (dicts, DataFrames, keyword arguments); everything here runs the
// command line's own code (app/): the same options resolved, the same readers, the same runs.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "catalogue.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "environment.hpp"
#include "io/course_file.hpp"
#include "io/scenario_json.hpp"
#include "json_bridge.hpp"
#include "numpy_arrays.hpp"
#include "python_planner.hpp"
#include "run_bindings.hpp"
#include "run_options.hpp"
#include "world/generator.hpp"

namespace py = pybind11;

namespace uavca::python {
namespace {

Preset preset_of(const std::string& preset, const std::vector<std::string>& sets) {
  return run_options(preset, sets).resolve(nullptr);
}

// What a written scenario holds: the module's scenarios are always what save() would write, so
// that one flown here and the same one flown by `uavca simulate` from its file are the same.
Scenario as_written(const Scenario& s, std::string_view source) {
  return parse_scenario(scenario_to_json(s), WorldDefaults{}, source);
}

template <class F>
py::array_t<double> per_uav(const Scenario& s, F value) {
  py::array_t<double> a(py::ssize_t(s.uavs.size()));
  for (std::size_t i = 0; i < s.uavs.size(); ++i) a.mutable_at(i) = value(s.uavs[i]);
  return a;
}

void bind_scenario(py::module_& m) {
  py::class_<Scenario>(m, "Scenario", R"(The field and every UAV's mission (SPEC 8's scenario file).

Made by uavca.generate, Scenario.load, or uavca.Scenario.build (lists or numpy arrays); read
and checked as the command line reads a scenario file.)")
      .def_static(
          "_from_document",
          [](py::handle document, const std::string& source, const std::string& preset,
             const std::vector<std::string>& sets) {
            const Preset p = preset_of(preset, sets);
            const nlohmann::json doc = to_json(document, "scenario");
            return as_written(parse_scenario_document(doc, p.world, source, p.given), source);
          },
          py::arg("document"), py::arg("source"), py::arg("preset"), py::arg("sets"))
      .def_static(
          "_load",
          [](const std::string& path, const std::string& preset,
             const std::vector<std::string>& sets, bool planner_keys) {
            std::vector<ParamOverride> planner_overrides;
            const Preset p =
                run_options(preset, sets).resolve(planner_keys ? &planner_overrides : nullptr);
            return read_scenario_file(path, p.world, p.given);
          },
          py::arg("path"), py::arg("preset"), py::arg("sets"), py::arg("planner_keys"))
      .def_static(
          "from_json",
          [](const std::string& text, const std::string& source) {
            return parse_scenario(text, WorldDefaults{}, source);
          },
          py::arg("text"), py::arg("source") = "<json>",
          "A scenario from the text of a scenario file.")
      .def(
          "to_json", [](const Scenario& s) { return scenario_to_json(s); },
          "The scenario as the text of its file.")
      .def(
          "_save",
          [](const Scenario& s, const std::string& path) {
            check_writable(path);
            write_file_atomically(path, scenario_to_json(s));
          },
          py::arg("path"), "Writes the scenario file (JSON), as `uavca generate -o` does.")
      .def(
          "first",
          [](const Scenario& s, std::size_t n) {
            if (n < 1 || n > s.uavs.size()) {
              throw InputError("first(" + std::to_string(n) + "): the scenario has " +
                               std::to_string(s.uavs.size()) + " UAVs");
            }
            Scenario out = s;
            out.uavs.resize(n);
            return out;
          },
          py::arg("n"),
          "The scenario of its first n UAVs (a generated scenario's n-UAV one: SPEC 2).")
      .def("__len__", [](const Scenario& s) { return s.uavs.size(); })
      .def("__repr__",
           [](const Scenario& s) {
             return "<uavca.Scenario: " + std::to_string(s.uavs.size()) + " UAVs in a " +
                    format_number(s.field.size_m) + " m field>";
           })
      .def("__eq__", [](const Scenario& a,
                        const Scenario& b) { return scenario_to_json(a) == scenario_to_json(b); })
      .def_property_readonly(
          "field_m", [](const Scenario& s) { return s.field.size_m; },
          "Side of the square field, metres.")
      .def_property_readonly("cell_m", [](const Scenario& s) { return s.field.cell_m; })
      .def_property_readonly("ids",
                             [](const Scenario& s) {
                               std::vector<std::string> ids;
                               for (const auto& u : s.uavs) ids.push_back(u.id);
                               return ids;
                             })
      .def_property_readonly(
          "starts",
          [](const Scenario& s) {
            std::vector<Vec2> starts;
            for (const auto& u : s.uavs) starts.push_back(u.start);
            return points(starts);
          },
          "(n, 2) array: every UAV's start, metres east and north of the south-west corner.")
      .def_property_readonly(
          "waypoints",
          [](const Scenario& s) {
            py::list list;
            for (const auto& u : s.uavs) list.append(points(u.waypoints));
            return list;
          },
          "A list of (k, 2) arrays, one per UAV.")
      .def_property_readonly(
          "headings_deg",
          [](const Scenario& s) {
            return per_uav(s, [](const UavMission& u) {
              return u.heading_rad ? *u.heading_rad * 180.0 / M_PI : std::nan("");
            });
          },
          "Every UAV's starting heading, degrees clockwise from north; NaN: toward its first "
          "waypoint.")
      .def_property_readonly("speeds_mps",
                             [](const Scenario& s) {
                               return per_uav(s,
                                              [](const UavMission& u) { return u.spec.speed_mps; });
                             })
      .def_property_readonly("max_turn_rates_dps",
                             [](const Scenario& s) {
                               return per_uav(s, [](const UavMission& u) {
                                 return u.spec.max_turn_rate_rad_s * 180.0 / M_PI;
                               });
                             })
      .def_property_readonly("cooperative", [](const Scenario& s) {
        std::vector<bool> c;
        for (const auto& u : s.uavs) c.push_back(u.cooperative);
        return c;
      });
}

}  // namespace

PYBIND11_MODULE(_uavca, m) {
  m.doc() = "uavca's engine (the public module is `uavca`).";
  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  static py::exception<WriteError> write_error(m, "WriteError", PyExc_OSError);
  static py::exception<PlannerError> planner_error(m, "PlannerError", PyExc_ValueError);
  // The translators are the module's own, since pybind's default would make every one a
  // RuntimeError.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      PyErr_SetString(input_error.ptr(), e.what());
    } catch (const WriteError& e) {
      PyErr_SetString(write_error.ptr(), e.what());
    } catch (const PlannerError& e) {
      PyErr_SetString(planner_error.ptr(), e.what());
    }
  });

  bind_scenario(m);

  m.def(
      "_generate",
      [](int uavs, std::optional<double> field_m, std::optional<double> density_per_km2,
         std::uint64_t seed, const std::string& preset, const std::vector<std::string>& sets) {
        const Preset p = preset_of(preset, sets);
        if (uavs < 1) throw InputError("uavs must be at least 1, got " + std::to_string(uavs));
        double field = field_m.value_or(500.0);
        if (density_per_km2) {
          if (field_m) throw InputError("give field_m or density_per_km2, not both");
          if (!(*density_per_km2 > 0.0) || !std::isfinite(*density_per_km2)) {
            throw InputError("density_per_km2 must be a positive number");
          }
          field = std::round(1000.0 * std::sqrt(double(uavs) / *density_per_km2));
        }
        if (!(field > 0.0) || !std::isfinite(field)) {
          throw InputError("field_m must be a positive number, got " + format_number(field));
        }
        const Scenario s =
            generate_scenario({field, p.world.cell_m}, p.world.uav_spec(), uavs, seed, p.generator);
        return as_written(s, "generate");
      },
      py::arg("uavs"), py::arg("field_m"), py::arg("density_per_km2"), py::arg("seed"),
      py::arg("preset"), py::arg("sets"));

  m.def("_planners", [] { return to_python(app::planners_json()); });
  m.def(
      "_params",
      [](const std::string& preset, const std::vector<std::string>& sets) {
        return to_python(app::params_json(run_options(preset, sets)));
      },
      py::arg("preset"), py::arg("sets"));

  bind_runs(m);
  bind_environment(m);
}

}  // namespace uavca::python
