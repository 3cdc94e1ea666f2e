#pragma once
// What every command that runs the world shares: a preset and `--set key=value` overrides,
// split between the preset's parameters and the planner's.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "core/params.hpp"
#include "io/geo_frame.hpp"
#include "plan/planner.hpp"
#include "planners/registry.hpp"
#include "sim/preset.hpp"

namespace uavca::app {

struct RunOptions {
  std::string preset = "thesis";
  std::vector<std::string> sets;

  void add_to(CLI::App& command);
  // The preset with every override that names one of its parameters applied; the others are
  // returned in `planner_overrides` (or rejected as unknown when `allow_planner` is false).
  [[nodiscard]] Preset resolve(std::vector<ParamOverride>* planner_overrides) const;
};

// The scenario file as the run flies it: what the file states, but where --set gave a world
// value (io/scenario_json.hpp: parse_scenario's `given`). `preset.world` is made to say what is
// flown (the field, and the first UAV's speed and turn rate), so that a trace records it; a value
// the file states over the preset's own is said on stderr, once, with how to fly the preset's.
[[nodiscard]] Scenario read_run_scenario(const std::string& file, Preset& preset);
// read_run_scenario's second half, for a scenario read already (with preset.world and
// preset.given): `preset.world` made to say what is flown, and what is worth saying of it
// (`source` names the scenario), one line each, for the caller to say.
[[nodiscard]] std::vector<std::string> adopt_run_world(const Scenario& scenario, Preset& preset,
                                                       const std::string& source);

// What the planners may need of the machine, from the environment: the policy cache folder
// ($UAVCA_CACHE_DIR, $XDG_CACHE_HOME/uavca or $HOME/.cache/uavca).
[[nodiscard]] PlannerContext planner_context();

// Each named planner configured with the preset's planner defaults it has, then the overrides
// it accepts. InputError for an unknown planner, a bad value, or an override that none of them
// accepts (a preset default that a planner lacks is not its concern).
[[nodiscard]] std::vector<std::pair<std::string, PlannerFactory>> configure_planners(
    const std::vector<std::string>& names, const std::vector<ParamOverride>& overrides,
    const std::vector<ParamOverride>& preset_defaults = {});

// `--origin LAT,LON`: the field's south-west corner in degrees; InputError otherwise.
[[nodiscard]] GeoOrigin parse_origin(const std::string& text);

}  // namespace uavca::app
