#include "run_options.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>

#include "core/error.hpp"
#include "planners/mdp/policy_file.hpp"
#include "planners/registry.hpp"
#include "sim/simulator.hpp"

namespace uavca::app {

void RunOptions::add_to(CLI::App& command) {
  command.add_option("--preset", preset, "parameter preset (thesis)")->capture_default_str();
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
    if (!used[i]) {
      throw InputError("unknown parameter '" + overrides[i].key +
                       "' (see `uavca params` and `uavca planners`)");
    }
  }
  return factories;
}

GeoOrigin parse_origin(const std::string& text) {
  const auto comma = text.find(',');
  double lat = 0.0, lon = 0.0;
  const auto number = [](std::string_view s, double& v) {
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    return ec == std::errc() && end == s.data() + s.size();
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
