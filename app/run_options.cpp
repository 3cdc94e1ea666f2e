#include "run_options.hpp"

#include "core/error.hpp"

namespace uavca::app {

void RunOptions::add_to(CLI::App& command) {
  command.add_option("--preset", preset, "parameter preset (thesis)")->capture_default_str();
  command.add_option("--set", sets,
                     "override a parameter: --set key=value (repeatable); "
                     "`uavca params` and `uavca planners` list them");
}

Preset RunOptions::resolve(std::vector<ParamOverride>* planner_overrides) const {
  Preset p = preset_by_name(preset);
  for (const auto& text : sets) {
    const ParamOverride o = parse_override(text);
    if (p.apply(o)) continue;
    if (planner_overrides == nullptr) {
      throw InputError("unknown parameter '" + o.key + "' (see `uavca params`)");
    }
    planner_overrides->push_back(o);
  }
  return p;
}

}  // namespace uavca::app
