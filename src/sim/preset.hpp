#pragma once
// A preset: every parameter of a run but the planner's own. `thesis` is the default; any
// parameter can then be changed by name (`--set lookahead_s=20`).
#include <span>
#include <string>
#include <vector>

#include "detect/conflict_detector.hpp"
#include "sim/sim_params.hpp"
#include "world/generator.hpp"

namespace uavca {

struct Preset {
  std::string name = "thesis";
  WorldDefaults world;
  DetectParams detect;
  SimParams sim;
  GeneratorParams generator;
  // Planner parameters the preset sets, for each planner that has them, before any --set: the
  // form a preset's planners fly (the A* searches' motion and dangerous grids, for `compare`).
  std::vector<ParamOverride> planner_defaults;
  // The keys set over the preset's own values (--set), in order: a scenario file's value yields
  // to these, and only to these (io/scenario_json.hpp).
  std::vector<std::string> given;

  // Applies one override if it names a parameter of the preset, and counts it as given; false if
  // it names none (it may be a planner's). A bad value throws InputError naming the key.
  bool apply(const ParamOverride& o);
  [[nodiscard]] std::vector<ParamInfo> describe() const;
};

[[nodiscard]] std::vector<std::string> preset_names();
// Throws InputError for an unknown name.
[[nodiscard]] Preset preset_by_name(std::string_view name);

}  // namespace uavca
