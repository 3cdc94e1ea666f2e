#pragma once
// The one explicit registry of planners: every planner is created by name from here, and the
// registry lists itself (with every parameter, its unit, range and default) for
// `uavca planners`. Adding a planner is adding one entry.
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/params.hpp"
#include "plan/planner.hpp"

namespace uavca {

struct PlannerEntry {
  std::string name;
  std::string summary;
  std::string source;  // the paper or thesis section it implements
  std::vector<ParamInfo> params;
  std::function<bool(std::string_view key)> accepts;
  // Checks the overrides (unknown key or bad value: InputError naming it) and returns a factory.
  std::function<PlannerFactory(std::span<const ParamOverride>)> configure;
};

[[nodiscard]] const std::vector<PlannerEntry>& planner_registry();
// nullptr when no planner has that name.
[[nodiscard]] const PlannerEntry* find_planner(std::string_view name);
// The registered names, comma-separated, for error messages.
[[nodiscard]] std::string planner_names();

}  // namespace uavca
