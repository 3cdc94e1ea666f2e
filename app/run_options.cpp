#include "run_options.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <iostream>

#include "core/angle.hpp"
#include "core/error.hpp"
#include "io/course_file.hpp"
#include "planners/mdp/policy_file.hpp"
#include "planners/registry.hpp"
#include "sim/simulator.hpp"
#include "sim/testbed_geometry.hpp"
#include "world/short_legs.hpp"

namespace uavca::app {

void RunOptions::add_to(CLI::App& command) {
  std::string names;
  for (const auto& n : preset_names()) names += (names.empty() ? "" : ", ") + n;
  command.add_option("--preset", preset, "parameter preset: one of " + names)
      ->capture_default_str();
  command.add_option("--set", sets,
                     "override a parameter: --set key=value (repeatable); "
                     "`uavca params` and `uavca planners` list them (the A* planners' keys are "
                     "astar.*; their bare names, as in astar.alpha's alpha, still work)");
}

Preset RunOptions::resolve(std::vector<ParamOverride>* planner_overrides) const {
  Preset p = preset_by_name(preset);
  std::vector<std::pair<std::string, std::string>> spelt;  // planner keys as given, and values
  for (const auto& text : sets) {
    const ParamOverride o = parse_override(text);
    if (p.apply(o)) continue;
    if (planner_overrides == nullptr) {
      throw InputError("unknown parameter '" + o.key + "' (see `uavca params`)");
    }
    // A planner's key by the name it stands for, so that a study records `astar.alpha` however
    // it was spelt; the same parameter under both spellings, with two values, is ambiguous.
    const std::string name = canonical_planner_key(o.key);
    for (const auto& [earlier, value] : spelt) {
      if (canonical_planner_key(earlier) == name && earlier != o.key && value != o.value) {
        throw InputError("--set " + earlier + "=" + value + " and --set " + o.key + "=" + o.value +
                         " set the same parameter (" + name + ") to two values");
      }
    }
    spelt.push_back({o.key, o.value});
    planner_overrides->push_back({name, o.value});
  }
  // The parameters' own ranges are what is physically sensible; what the machine can hold is
  // the limits' to say (core/limits.hpp), with how to raise them.
  check_run_limits(0, {p.world.field_size_m, p.world.cell_m}, p.sim, false);
  return p;
}

std::vector<std::string> adopt_run_world(const Scenario& scenario, Preset& preset,
                                         const std::string& source) {
  std::vector<std::string> notes;
  WorldDefaults flown = preset.world;
  flown.field_size_m = scenario.field.size_m;
  flown.cell_m = scenario.field.cell_m;
  if (!scenario.uavs.empty()) {
    flown.speed_mps = scenario.uavs.front().spec.speed_mps;
    // In degrees as the file or the preset wrote it, not the round trip through radians.
    const double dps = degrees_as_given(scenario.uavs.front().spec.max_turn_rate_rad_s);
    if (std::abs(dps - preset.world.max_turn_rate_dps) > 1e-9 * dps) flown.max_turn_rate_dps = dps;
  }
  std::string differs;
  for (const ParamInfo& ours : WorldDefaults::table().describe(preset.world)) {
    const std::string theirs = WorldDefaults::table().value_text(flown, ours.name);
    if (theirs == ours.value) continue;
    if (!differs.empty()) differs += ", ";
    differs += ours.name + " " + theirs + " (preset " + preset.name + ": " + ours.value + ")";
  }
  // Said when a preset was chosen: the thesis's world is what a file states of itself.
  if (!differs.empty() && preset.name != "thesis") {
    notes.push_back(source + " states " + differs +
                    "; the file's values are flown (--set KEY=VALUE flies another)");
  }
  const bool literal_step =
      preset.sim.kinematics == TickKinematics::kTestbed && preset.sim.testbed_literal_step;
  if (literal_step && std::any_of(scenario.uavs.begin(), scenario.uavs.end(), [](const auto& m) {
        return m.spec.speed_mps != kTestbedSpeed_mps;
      })) {
    notes.push_back(
        "kinematics=testbed with testbed_literal_step steps every plane's "
        "longitude as at the test bed's " +
        format_number(kTestbedSpeed_mps) +
        " m/s whatever its speed, as the test bed does (--set "
        "testbed_literal_step=false steps it at its own)");
  }
  if (const std::string legs = describe_short_legs(scenario, preset.sim.acceptance_radius_m);
      !legs.empty()) {
    notes.push_back(source + ": " + legs);
  }
  preset.world = flown;
  return notes;
}

Scenario read_run_scenario(const std::string& file, Preset& preset) {
  Scenario scenario = read_scenario_file(file, preset.world, preset.given);
  for (const std::string& note : adopt_run_world(scenario, preset, file)) {
    std::cerr << "uavca: " << note << "\n";
  }
  return scenario;
}

PlannerContext planner_context() {
  return {policy_cache_dir([](const char* name) { return std::getenv(name); })};
}

std::vector<std::pair<std::string, PlannerFactory>> configure_planners(
    const std::vector<std::string>& names, const std::vector<ParamOverride>& overrides,
    const std::vector<ParamOverride>& preset_defaults) {
  std::vector<std::pair<std::string, PlannerFactory>> factories;
  std::vector<bool> used(overrides.size(), false);
  for (const auto& name : names) {
    const PlannerEntry* entry = find_planner(name);
    if (entry == nullptr) {
      throw InputError("unknown planner '" + name + "' (known: " + planner_names() + ")");
    }
    std::vector<ParamOverride> mine;
    for (const ParamOverride& d : preset_defaults) {
      if (entry->accepts(d.key)) mine.push_back(d);
    }
    for (std::size_t i = 0; i < overrides.size(); ++i) {
      if (!entry->accepts(overrides[i].key)) continue;
      mine.push_back(overrides[i]);
      used[i] = true;
    }
    factories.emplace_back(name, entry->configure(mine, planner_context()));
  }
  for (std::size_t i = 0; i < overrides.size(); ++i) {
    if (used[i]) continue;
    // A key of a planner not being flown is not unknown: say whose it is.
    std::string owners;
    for (const auto& e : planner_registry()) {
      if (!e.accepts(overrides[i].key)) continue;
      if (!owners.empty()) owners += ", ";
      owners += e.name;
    }
    if (!owners.empty()) {
      std::string flown;
      for (const auto& name : names) flown += (flown.empty() ? "" : ", ") + name;
      throw InputError("parameter '" + overrides[i].key + "' is a parameter of " + owners +
                       ", which this run does not fly (it flies " + flown + ")");
    }
    throw InputError("unknown parameter '" + overrides[i].key +
                     "' (see `uavca params` and `uavca planners`)");
  }
  return factories;
}

GeoOrigin parse_origin(const std::string& text) {
  const auto comma = text.find(',');
  double lat = 0.0, lon = 0.0;
  const auto number = [](std::string_view s, double& v) {
    // Spaces around a number are a typist's ("32.6, -85.49"), not an error.
    while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
    while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    return !s.empty() && ec == std::errc() && end == s.data() + s.size();
  };
  if (comma == std::string::npos || !number(std::string_view(text).substr(0, comma), lat) ||
      !number(std::string_view(text).substr(comma + 1), lon) || std::abs(lat) > 90.0 ||
      std::abs(lon) > 180.0) {
    throw InputError("--origin '" + text +
                     "': expected LAT,LON in degrees (the field's south-west corner)");
  }
  return {lat, lon};
}

}  // namespace uavca::app
