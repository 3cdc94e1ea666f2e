#include "planners/registry.hpp"

#include <algorithm>

#include "planners/apf/apf_planner.hpp"
#include "planners/apf/force_field_planner.hpp"
#include "planners/astar/adaptive_planner.hpp"
#include "planners/astar/astar_planner.hpp"
#include "planners/cooperative/cooperative_planner.hpp"
#include "planners/dijkstra/dijkstra_planner.hpp"
#include "planners/dsas/dsas_planner.hpp"
#include "planners/mdp/mdp_planner.hpp"
#include "planners/milp/milp_planner.hpp"
#include "planners/none/straight_planner.hpp"
#include "planners/orca/orca_planner.hpp"
#include "planners/pca/pca_planner.hpp"
#include "planners/sipp/sipp_planner.hpp"

namespace uavca {

namespace {

// What the registry says of an entry besides its parameters.
PlannerEntry with(PlannerEntry e, PlannerFamily family, bool independent, std::string colour) {
  e.family = family;
  e.plans_independently = independent;
  e.colour = std::move(colour);
  return e;
}
// A velocity policy, and what its policy_work counts.
PlannerEntry velocity_policy(PlannerEntry e, std::string work_unit, bool independent,
                             std::string colour) {
  e.work_unit = std::move(work_unit);
  return with(std::move(e), PlannerFamily::kVelocityPolicy, independent, std::move(colour));
}
constexpr auto kPath = PlannerFamily::kPathPlanner;

// The bare names of the A* keys (`alpha` for `astar.alpha`), which earlier versions used.
std::vector<std::pair<std::string, std::string>> bare_astar_aliases(
    const std::vector<ParamInfo>& params) {
  std::vector<std::pair<std::string, std::string>> aliases;
  for (const ParamInfo& p : params) {
    if (p.name.starts_with(kAstarPrefix)) {
      aliases.emplace_back(p.name.substr(kAstarPrefix.size()), p.name);
    }
  }
  return aliases;
}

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
  e.aliases = bare_astar_aliases(e.params);
  e.accepts = [&table](std::string_view key) { return table.has(canonical_planner_key(key)); };
  e.make = [kind, &table](std::span<const ParamOverride> overrides,
                          const PlannerContext&) -> PlannerFactory {
    AstarParams params;
    for (const auto& o : overrides) table.set(params, o.key, o.value);
    return [kind, params] { return std::make_unique<AstarPlanner>(kind, params); };
  };
  return e;
}

// A planner whose parameters are one table: the overrides are checked by the table, and one
// planner is made up front so that a planner that checks combinations of values (its
// constructor throws InputError) fails before any run starts.
template <class Instance, class Params>
PlannerEntry table_entry(std::string name, std::string summary, std::string source) {
  const auto& table = Params::table();
  PlannerEntry e;
  e.name = std::move(name);
  e.summary = std::move(summary);
  e.source = std::move(source);
  e.params = table.describe(Params{});
  e.accepts = [&table](std::string_view key) { return table.has(key); };
  e.make = [&table](std::span<const ParamOverride> overrides,
                    const PlannerContext&) -> PlannerFactory {
    Params params;
    for (const auto& o : overrides) table.set(params, o.key, o.value);
    (void)Instance(params);
    return [params] { return std::make_unique<Instance>(params); };
  };
  return e;
}

PlannerEntry adaptive_entry() {
  PlannerEntry e = table_entry<AdaptivePlanner, AdaptiveParams>(
      "astar-adaptive",
      "the thesis's future work (ch. 5): the aggressive A* below a traffic density threshold, "
      "the conservative one from it (A* parameters as for both)",
      "thesis 5");
  // The A* parameters of both heuristics apply to both searches.
  const auto& conservative = AstarParams::table(HeuristicKind::kConservative);
  const auto& aggressive = AstarParams::table(HeuristicKind::kAggressive);
  for (const auto* t : {&conservative, &aggressive}) {
    for (const auto& info : t->describe(AstarParams{})) {
      const bool listed = std::any_of(e.params.begin(), e.params.end(),
                                      [&](const ParamInfo& p) { return p.name == info.name; });
      if (!listed) e.params.push_back(info);
    }
  }
  e.aliases = bare_astar_aliases(e.params);
  e.accepts = [&](std::string_view bare_or_not) {
    const std::string key = canonical_planner_key(bare_or_not);
    return AdaptiveParams::table().has(key) || conservative.has(key) || aggressive.has(key);
  };
  e.make = [&](std::span<const ParamOverride> overrides, const PlannerContext&) -> PlannerFactory {
    AdaptiveParams params;
    for (const auto& o : overrides) {
      if (AdaptiveParams::table().has(o.key))
        AdaptiveParams::table().set(params, o.key, o.value);
      else if (conservative.has(o.key))
        conservative.set(params.astar, o.key, o.value);
      else
        aggressive.set(params.astar, o.key, o.value);
    }
    return [params] { return std::make_unique<AdaptivePlanner>(params); };
  };
  return e;
}

// The MDP's planners share one policy, solved or read from the context's cache folder once per
// configuration.
PlannerEntry mdp_entry() {
  const auto& table = MdpParams::table();
  PlannerEntry e;
  e.name = "mdp";
  e.summary =
      "Markov decision process: a pairwise encounter model (relative position and heading, "
      "intruder heading noise) solved offline by value iteration into a cached policy "
      "(`uavca mdp-solve`), the intruders' values summed online";
  e.source = "Temizer, Kochenderfer, Kaelbling et al., AIAA GNC 2010; thesis 2.2.1";
  e.params = table.describe(MdpParams{});
  e.accepts = [&table](std::string_view key) { return table.has(key); };
  e.make = [&table](std::span<const ParamOverride> overrides,
                    const PlannerContext& context) -> PlannerFactory {
    MdpParams params;
    for (const auto& o : overrides) table.set(params, o.key, o.value);
    return make_mdp_factory(params, context.cache_dir);
  };
  return e;
}

PlannerEntry none_entry() {
  PlannerEntry e;
  e.name = "none";
  e.summary = "no avoidance: straight to the waypoints (the baseline)";
  e.source = "baseline";
  e.accepts = [](std::string_view) { return false; };
  e.make = [](std::span<const ParamOverride> overrides, const PlannerContext&) -> PlannerFactory {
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
  static const std::vector<PlannerEntry> registry{
      with(none_entry(), kPath, true, "#555555"),
      with(astar_entry(HeuristicKind::kConservative), kPath, true, "#1f77b4"),
      with(astar_entry(HeuristicKind::kAggressive), kPath, true, "#d62728"),
      with(adaptive_entry(), kPath, false, "#2ca02c"),
      with(table_entry<DijkstraPlanner, DijkstraParams>(
               "dijkstra",
               "the thesis's space-time grid and dangerous grids searched with the zero "
               "heuristic: Dijkstra's algorithm, the baseline of what the heuristics buy",
               "thesis 2.5.1; Dijkstra, Numer. Math. 1 1959, doi:10.1007/BF01386390"),
           kPath, true, "#7b4173"),
      with(table_entry<MilpPlanner, MilpParams>(
               "milp",
               "receding-horizon mixed-integer linear programming: velocity polygon, bounded "
               "turns, big-M separation from each intruder's prediction, solved by COIN-OR CBC "
               "under node and time limits (milp.cooperative: nearest intruders planned jointly)",
               "Richards and How, ACC 2002, doi:10.1109/ACC.2002.1023918; Schouwenaars et al., "
               "ECC 2001; thesis 2.3.1"),
           kPath, false, "#9467bd"),
      velocity_policy(
          table_entry<ApfPlanner, ApfParams>(
              "apf",
              "artificial potential fields: unit attraction to the next waypoint, FIRAS "
              "repulsion at the closest approach within 8 s, right-of-way tie-break",
              "Khatib, IJRR 5(1) 1986, doi:10.1177/027836498600500106; thesis 2.4"),
          "force terms", false, "#ff7f0e"),
      velocity_policy(
          table_entry<ForceFieldPlanner, ForceFieldParams>(
              "force-field",
              "force field method: elliptical fields along each UAV's velocity reaching further "
              "ahead, the own field growing near its waypoint",
              "thesis 2.4.2 (Liu, Wang and Dissanayake)"),
          "force terms", false, "#8c564b"),
      with(table_entry<DsasPlanner, DsasParams>(
               "dsas",
               "dynamic sparse A*: space-time search over flyable legs (minimum length, maximum "
               "turn) that keep the separation from each intruder's constant-velocity "
               "prediction; re-planned every decision step",
               "Szczerba et al., IEEE TAES 36(3) 2000, doi:10.1109/7.869509; thesis 2.5, 4.6"),
           kPath, true, "#e377c2"),
      velocity_policy(
          table_entry<OrcaPlanner, OrcaParams>(
              "orca",
              "optimal reciprocal collision avoidance: ORCA half-planes of the nearest "
              "intruders, exact 2-D LP with the 3-D fallback, the velocity then projected onto "
              "what a fixed-wing UAV flies (constant speed, heading within one step's turn)",
              "van den Berg, Guy, Lin and Manocha, ISRR 2009 (2011), "
              "doi:10.1007/978-3-642-19457-3_1"),
          "half-planes", true, "#17becf"),
      velocity_policy(
          table_entry<PcaPlanner, PcaParams>(
              "pca",
              "geometric resolution at the point of closest approach: grow the miss vector past "
              "the separation (half each for a cooperative pair), then turn back to the route",
              "Krozel and Peters 1997; Park 2008; thesis 2.1.2"),
          "closest approaches", false, "#bcbd22"),
      velocity_policy(mdp_entry(), "value backups", false, "#393b79"),
      with(table_entry<SippPlanner, SippParams>(
               "sipp",
               "safe interval path planning on a flyable lattice (16 headings, straight or turn "
               "at the turn-rate limit, no waiting) against each intruder's predicted swept disc",
               "Phillips and Likhachev, ICRA 2011, doi:10.1109/ICRA.2011.5980306"),
           kPath, true, "#ad494a"),
      with(table_entry<CooperativePlanner, CooperativeParams>(
               "cooperative",
               "shared intent: each UAV claims the path it will fly and plans with SIPP, in the "
               "scenario's priority order, around the paths already claimed (reservation table)",
               "prioritised planning (Erdmann and Lozano-Perez 1987; Silver 2005) with SIPP"),
           kPath, false, "#e7ba52"),
  };
  return registry;
}

PlannerFactory PlannerEntry::configure(std::span<const ParamOverride> overrides,
                                       const PlannerContext& context) const {
  std::vector<ParamOverride> named(overrides.begin(), overrides.end());
  for (ParamOverride& o : named) {
    for (const auto& [alias, name] : aliases) {
      if (o.key == alias) o.key = name;
    }
  }
  return make(named, context);
}

std::string canonical_planner_key(std::string_view key) {
  for (const auto& e : planner_registry()) {
    for (const auto& [alias, name] : e.aliases) {
      if (alias == key) return name;
    }
  }
  return std::string(key);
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

std::string independent_planner_names() {
  std::string names;
  for (const auto& e : planner_registry()) {
    if (!e.plans_independently) continue;
    if (!names.empty()) names += ", ";
    names += e.name;
  }
  return names;
}

}  // namespace uavca
