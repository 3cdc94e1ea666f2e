#include "planners/registry.hpp"

#include "planners/astar/astar_planner.hpp"
#include "planners/none/straight_planner.hpp"

namespace uavca {
namespace {

PlannerEntry astar_entry(HeuristicKind kind) {
  const bool conservative = kind == HeuristicKind::kConservative;
  const auto& table = AstarParams::table(kind);
  PlannerEntry e;
  e.name = conservative ? "astar-conservative" : "astar-aggressive";
  e.summary = conservative
                  ? "space-time A* with dangerous grids and the conservative heuristic (Eq. 3.4): "
                    "intruder-awareness sign tests and rules of the air"
                  : "space-time A* with dangerous grids and the aggressive heuristic (Eq. 3.5 "
                    "corrected: the goal distance outside the danger sum, distances capped)";
  e.source = "thesis 3.2-3.3";
  e.params = table.describe(AstarParams{});
  e.accepts = [&table](std::string_view key) { return table.has(key); };
  e.configure = [kind, &table](std::span<const ParamOverride> overrides) -> PlannerFactory {
    AstarParams params;
    for (const auto& o : overrides) table.set(params, o.key, o.value);
    return [kind, params] { return std::make_unique<AstarPlanner>(kind, params); };
  };
  return e;
}

PlannerEntry none_entry() {
  PlannerEntry e;
  e.name = "none";
  e.summary = "no avoidance: straight to the waypoints (the baseline)";
  e.source = "baseline";
  e.accepts = [](std::string_view) { return false; };
  e.configure = [](std::span<const ParamOverride> overrides) -> PlannerFactory {
    if (!overrides.empty()) {
      std::string what = "unknown parameter '";
      what += overrides.front().key;
      what += "' for planner none";
      throw InputError(what);
    }
    return [] { return std::make_unique<StraightPlanner>(); };
  };
  return e;
}

}  // namespace

const std::vector<PlannerEntry>& planner_registry() {
  static const std::vector<PlannerEntry> registry{none_entry(),
                                                  astar_entry(HeuristicKind::kConservative),
                                                  astar_entry(HeuristicKind::kAggressive)};
  return registry;
}

const PlannerEntry* find_planner(std::string_view name) {
  for (const auto& e : planner_registry()) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

std::string planner_names() {
  std::string names;
  for (const auto& e : planner_registry()) {
    if (!names.empty()) names += ", ";
    names += e.name;
  }
  return names;
}

}  // namespace uavca
