#pragma once
// The one explicit registry of planners: every planner is created by name from here, and the
// registry lists itself (with every parameter, its unit, range and default) for
// `uavca planners`, the comparison study, the help text and the report's colours. Adding a
// planner is its folder under src/planners/ and one entry here (docs/adding-a-planner.md).
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "core/params.hpp"
#include "plan/planner.hpp"

namespace uavca {

// What a planner may need of the machine, handed in by the command line (app/), so that no
// library code reads the environment: where a planner may cache what it solves offline (the mdp
// planner's policy; none: solved in memory for each configuration).
struct PlannerContext {
  std::optional<std::filesystem::path> cache_dir;
};

struct PlannerEntry {
  std::string name;
  std::string summary;
  std::string source;  // the paper or thesis section it implements
  // Which front its instances sit behind: what its factory makes (plan/planner.hpp's Planner).
  PlannerFamily family = PlannerFamily::kPathPlanner;
  // A velocity policy's VelocityPolicy::work_unit (what the results' policy_work counts); empty
  // for a path planner, whose work is the search nodes it expands.
  std::string work_unit;
  // plans_independently of its instances, said here so that a listing need not make one (the
  // registry test checks that family, work unit and this agree with what its factory makes).
  bool plans_independently = false;
  std::string colour;  // "#rrggbb": the report's colour for it, the same in every figure
  std::vector<ParamInfo> params;
  // Names its parameters are also known by, each with the one it stands for: the bare A* keys
  // of earlier versions (`alpha` for `astar.alpha`).
  std::vector<std::pair<std::string, std::string>> aliases;
  // Whether `key` (a name or an alias) is one of its parameters.
  std::function<bool(std::string_view key)> accepts;
  // Checks the overrides, by their names (unknown key or bad value: InputError naming it), and
  // returns a factory.
  std::function<PlannerFactory(std::span<const ParamOverride>, const PlannerContext&)> make;

  // As make, aliases first turned into the names they stand for.
  [[nodiscard]] PlannerFactory configure(std::span<const ParamOverride> overrides,
                                         const PlannerContext& context = {}) const;
};

[[nodiscard]] const std::vector<PlannerEntry>& planner_registry();
// nullptr when no planner has that name.
[[nodiscard]] const PlannerEntry* find_planner(std::string_view name);
// The registered names, comma-separated, for error messages.
[[nodiscard]] std::string planner_names();
// The name a planner parameter's key stands for: an alias's name (`alpha`: `astar.alpha`), any
// other key itself. A study records its planner parameters by these names.
[[nodiscard]] std::string canonical_planner_key(std::string_view key);
// The names of the planners that plan independently, comma-separated (the --threads help).
[[nodiscard]] std::string independent_planner_names();

}  // namespace uavca
