// The planner registry: names, parameters with defaults and ranges, checked configuration.
#include "planners/registry.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "core/angle.hpp"
#include "core/error.hpp"
#include "support/planner_context.hpp"

namespace uavca {
namespace {

std::set<std::string> param_names(const PlannerEntry& e) {
  std::set<std::string> names;
  for (const auto& p : e.params) names.insert(p.name);
  return names;
}

TEST(Registry, ListsTheThreePlannersInOrder) {
  const auto& reg = planner_registry();
  ASSERT_GE(reg.size(), 3u);
  EXPECT_EQ(reg[0].name, "none");
  EXPECT_EQ(reg[1].name, "astar-conservative");
  EXPECT_EQ(reg[2].name, "astar-aggressive");
  for (const auto& e : reg) {
    EXPECT_FALSE(e.summary.empty()) << e.name;
    EXPECT_FALSE(e.source.empty()) << e.name;
    EXPECT_EQ(find_planner(e.name), &e);
  }
  EXPECT_EQ(find_planner("astar"), nullptr);
  EXPECT_EQ(find_planner(""), nullptr);
  const std::string names = planner_names();
  for (const char* n : {"none", "astar-conservative", "astar-aggressive"}) {
    EXPECT_NE(names.find(n), std::string::npos) << names;
  }
}

// What the registry says of each planner is what its instances do, and every planner has a
// colour of its own for the report's figures.
TEST(Registry, SaysOfEachPlannerWhatItIs) {
  std::set<std::string> colours;
  for (const auto& e : planner_registry()) {
    EXPECT_EQ(e.colour.size(), 7u) << e.name;
    EXPECT_EQ(e.colour.find_first_not_of("#0123456789abcdef"), std::string::npos) << e.name;
    EXPECT_TRUE(colours.insert(e.colour).second) << e.name << " shares " << e.colour;
    // The mdp planner's policy from the tests' cache, solved there once.
    const Planner made = e.configure({}, testing_support::test_planner_context())();
    EXPECT_EQ(made.plans_independently(), e.plans_independently) << e.name;
    // The family it is listed in is the front its factory's planners sit behind, and a velocity
    // policy's work unit is what its instances count.
    EXPECT_EQ(made.family(), e.family) << e.name;
    EXPECT_EQ(made.path_planner() != nullptr, e.family == PlannerFamily::kPathPlanner) << e.name;
    EXPECT_EQ(made.velocity_policy() != nullptr, e.family == PlannerFamily::kVelocityPolicy)
        << e.name;
    EXPECT_EQ(made.velocity_policy() ? std::string(made.velocity_policy()->work_unit()) : "",
              e.work_unit)
        << e.name;
  }
  const std::string independent = independent_planner_names();
  EXPECT_NE(independent.find("astar-conservative"), std::string::npos);
  EXPECT_EQ(independent.find("cooperative"), std::string::npos) << "it reads the claims";
  EXPECT_EQ(find_planner("orca")->family, PlannerFamily::kVelocityPolicy);
  EXPECT_EQ(find_planner("sipp")->family, PlannerFamily::kPathPlanner);
}

TEST(Registry, EveryParameterHasADefaultRangeAndDoc) {
  for (const auto& e : planner_registry()) {
    for (const auto& p : e.params) {
      EXPECT_FALSE(p.name.empty()) << e.name;
      EXPECT_FALSE(p.value.empty()) << e.name << "." << p.name;
      EXPECT_FALSE(p.range.empty()) << e.name << "." << p.name;
      EXPECT_FALSE(p.doc.empty()) << e.name << "." << p.name;
      EXPECT_TRUE(e.accepts(p.name)) << e.name << "." << p.name;
    }
  }
}

TEST(Registry, ParametersOfEachPlanner) {
  const PlannerEntry& none = *find_planner("none");
  EXPECT_TRUE(none.params.empty());
  EXPECT_FALSE(none.accepts("alpha"));

  // Each heuristic's own weights (Eq. 3.4 and 3.5), and the search's shared parameters.
  const PlannerEntry& cons = *find_planner("astar-conservative");
  const std::set<std::string> cons_names = param_names(cons);
  for (const char* n : {"alpha", "beta", "lambda_cells", "approach_gain", "retreat_gain",
                        "behind_gain", "right_of_way_gain", "danger_model", "danger_radius_cells",
                        "danger_clearance_m", "node_budget"}) {
    EXPECT_TRUE(cons_names.count(std::string("astar.") + n)) << n;
  }
  EXPECT_FALSE(cons.accepts("aggressive_k"));

  const PlannerEntry& aggr = *find_planner("astar-aggressive");
  const std::set<std::string> aggr_names = param_names(aggr);
  for (const char* n : {"aggressive_k", "danger_model", "danger_radius_cells", "danger_clearance_m",
                        "node_budget"}) {
    EXPECT_TRUE(aggr_names.count(std::string("astar.") + n)) << n;
  }
  for (const char* n : {"alpha", "beta", "lambda_cells", "approach_gain"}) {
    EXPECT_FALSE(aggr.accepts(n)) << n;
  }

  // The documented defaults: alpha:beta 5:1, k 1.
  const auto value_of = [](const PlannerEntry& e, const std::string& name) {
    for (const auto& p : e.params) {
      if (p.name == name) return p.value;
    }
    return std::string("(missing)");
  };
  EXPECT_EQ(value_of(cons, "astar.alpha"), "5");
  EXPECT_EQ(value_of(cons, "astar.beta"), "1");
  EXPECT_GE(std::stoi(value_of(cons, "astar.node_budget")), 1);
  EXPECT_EQ(value_of(aggr, "astar.aggressive_k"), "1");
}

// Every key names its planner (SPEC 8's one --set list for a study of many planners): each is
// `<prefix>.<name>`, and a prefix is the planner's own or, for the planners built on the thesis's
// search, `astar.`.
TEST(Registry, EveryKeyIsPrefixedWithItsPlanner) {
  for (const auto& e : planner_registry()) {
    const bool astar = e.name.starts_with("astar-");
    for (const auto& p : e.params) {
      const bool prefixed = p.name.starts_with(e.name + ".") ||
                            (astar && p.name.starts_with("astar.")) ||
                            (e.name == "astar-adaptive" && p.name.starts_with("adaptive."));
      EXPECT_TRUE(prefixed) << e.name << ": " << p.name;
    }
  }
}

// The bare A* keys of earlier versions (`alpha`, `node_budget`) still work, as aliases of the
// prefixed ones: the same planner either way, listed, and named canonically wherever a study
// records them.
TEST(Registry, TheBareAstarKeysAreAliasesOfThePrefixedOnes) {
  EXPECT_EQ(canonical_planner_key("alpha"), "astar.alpha");
  EXPECT_EQ(canonical_planner_key("node_budget"), "astar.node_budget");
  EXPECT_EQ(canonical_planner_key("aggressive_k"), "astar.aggressive_k");
  EXPECT_EQ(canonical_planner_key("astar.alpha"), "astar.alpha");
  EXPECT_EQ(canonical_planner_key("dijkstra.node_budget"), "dijkstra.node_budget");
  EXPECT_EQ(canonical_planner_key("apf.influence_m"), "apf.influence_m");
  EXPECT_EQ(canonical_planner_key("lookahead_s"), "lookahead_s");  // not a planner's

  for (const char* name : {"astar-conservative", "astar-aggressive", "astar-adaptive"}) {
    const PlannerEntry& e = *find_planner(name);
    ASSERT_FALSE(e.aliases.empty()) << name;
    for (const auto& [alias, canonical] : e.aliases) {
      EXPECT_EQ("astar." + alias, canonical);
      EXPECT_TRUE(e.accepts(alias)) << name << ": " << alias;
      EXPECT_TRUE(e.accepts(canonical)) << name << ": " << canonical;
    }
  }
  // Dijkstra's keys are its own: A*'s bare node_budget is A*'s, not Dijkstra's.
  EXPECT_TRUE(find_planner("dijkstra")->aliases.empty());
  EXPECT_FALSE(find_planner("dijkstra")->accepts("node_budget"));

  // Set by either name, the planner is the same: a budget of one node exhausts it.
  const Field field{500.0, 5.0};
  PlanRequest r;
  r.field = &field;
  r.own = {{102.5, 252.5}, 0.5 * kPi};
  r.own_velocity_mps = {5.0, 0.0};
  r.goal_m = {402.5, 402.5};
  for (const char* key : {"node_budget", "astar.node_budget"}) {
    const std::vector<ParamOverride> o{{key, "1"}};
    auto planner = find_planner("astar-conservative")->configure(o)();
    EXPECT_EQ(planner.path_planner()->plan(r).status, PlanStatus::kBudgetExhausted) << key;
  }
}

TEST(Registry, ConfigureMakesAFreshPlannerPerCall) {
  for (const auto& e : planner_registry()) {
    const PlannerFactory make = e.configure({});
    ASSERT_TRUE(make) << e.name;
    const auto instance = [](const Planner& p) -> const void* {
      return p.path_planner() ? static_cast<const void*>(p.path_planner()) : p.velocity_policy();
    };
    const Planner a = make();
    const Planner b = make();
    ASSERT_NE(instance(a), nullptr) << e.name;
    EXPECT_NE(instance(a), instance(b)) << e.name;
  }
}

TEST(Registry, ConfigureRejectsUnknownKeysAndBadValues) {
  const PlannerEntry& cons = *find_planner("astar-conservative");
  const PlannerEntry& aggr = *find_planner("astar-aggressive");
  const PlannerEntry& none = *find_planner("none");
  const auto rejects = [](const PlannerEntry& e, const char* key, const char* value) {
    const std::vector<ParamOverride> o{{key, value}};
    try {
      (void)e.configure(o);
    } catch (const InputError& err) {
      EXPECT_NE(std::string(err.what()).find(key), std::string::npos) << err.what();
      return true;
    }
    return false;
  };
  EXPECT_TRUE(rejects(cons, "alpah", "5"));
  EXPECT_TRUE(rejects(cons, "aggressive_k", "1"));  // the other heuristic's parameter
  EXPECT_TRUE(rejects(cons, "alpha", "-1"));
  EXPECT_TRUE(rejects(cons, "alpha", "nan"));
  EXPECT_TRUE(rejects(cons, "beta", "many"));
  EXPECT_TRUE(rejects(cons, "node_budget", "0"));
  EXPECT_TRUE(rejects(cons, "node_budget", "1.5"));
  EXPECT_TRUE(rejects(cons, "danger_radius_cells", "-1"));
  EXPECT_TRUE(rejects(cons, "danger_model", "sweep"));
  EXPECT_TRUE(rejects(aggr, "danger_clearance_m", "-1"));
  EXPECT_FALSE(rejects(aggr, "danger_model", "swept"));
  EXPECT_FALSE(rejects(cons, "danger_model", "cell"));
  EXPECT_TRUE(rejects(aggr, "alpha", "5"));
  EXPECT_TRUE(rejects(aggr, "aggressive_k", "-0.5"));
  EXPECT_TRUE(rejects(none, "alpha", "5"));
  EXPECT_FALSE(rejects(cons, "alpha", "4"));
  EXPECT_FALSE(rejects(aggr, "aggressive_k", "2"));
}

// Every parameter of every planner is range-checked: out of its range, not a number, or not
// one of its choices, it is refused with an error that names it.
TEST(Registry, EveryParameterRefusesValuesOutsideItsRange) {
  for (const auto& e : planner_registry()) {
    for (const auto& p : e.params) {
      const bool choice = p.range.find('|') != std::string::npos;
      for (const char* bad : choice ? std::vector<const char*>{"bogus", "-"}
                                    : std::vector<const char*>{"1e300", "-1e300", "nan", "x"}) {
        const std::vector<ParamOverride> o{{p.name, bad}};
        try {
          (void)e.configure(o);
          ADD_FAILURE() << e.name << ": " << p.name << "=" << bad << " was accepted";
        } catch (const InputError& err) {
          EXPECT_NE(std::string(err.what()).find(p.name), std::string::npos) << err.what();
        }
      }
      // The default itself is accepted.
      const std::vector<ParamOverride> ok{{p.name, p.value}};
      EXPECT_NO_THROW((void)e.configure(ok)) << e.name << ": " << p.name << "=" << p.value;
    }
  }
}

TEST(Registry, TheComparisonPlannersAreRegistered) {
  for (const char* name : {"astar-adaptive", "apf", "force-field", "dsas"}) {
    const PlannerEntry* e = find_planner(name);
    ASSERT_NE(e, nullptr) << name;
    EXPECT_FALSE(e->params.empty()) << name;
    const Planner made = e->configure({})();
    EXPECT_TRUE(made.path_planner() || made.velocity_policy()) << name;
  }
  // Their own parameters carry the planner's name, so one --set list can serve a study of all.
  EXPECT_TRUE(find_planner("dsas")->accepts("dsas.min_leg_m"));
  EXPECT_TRUE(find_planner("apf")->accepts("apf.influence_m"));
  EXPECT_FALSE(find_planner("apf")->accepts("dsas.min_leg_m"));
  // The adaptive planner takes its threshold and both heuristics' parameters.
  const PlannerEntry& adaptive = *find_planner("astar-adaptive");
  for (const char* key :
       {"adaptive.density_threshold_per_km2", "astar.alpha", "alpha", "astar.aggressive_k"}) {
    EXPECT_TRUE(adaptive.accepts(key)) << key;
  }
}

PlanRequest far_goal_request(const Field& field) {
  PlanRequest r;
  r.field = &field;
  r.own = {{102.5, 252.5}, 0.5 * kPi};
  r.own_velocity_mps = {5.0, 0.0};
  r.goal_m = {402.5, 402.5};
  return r;
}

TEST(Registry, ConfiguredParametersReachThePlanner) {
  const Field field{500.0, 5.0};
  for (const char* name : {"astar-conservative", "astar-aggressive"}) {
    const std::vector<ParamOverride> o{{"node_budget", "1"}};
    auto planner = find_planner(name)->configure(o)();
    EXPECT_EQ(planner.path_planner()->plan(far_goal_request(field)).status,
              PlanStatus::kBudgetExhausted)
        << name;
    auto unlimited = find_planner(name)->configure({})();
    EXPECT_EQ(unlimited.path_planner()->plan(far_goal_request(field)).status, PlanStatus::kPlanned)
        << name;
  }
}

TEST(Registry, NoneKeepsTheRoute) {
  const Field field{500.0, 5.0};
  auto planner = find_planner("none")->configure({})();
  const PlanResult r = planner.path_planner()->plan(far_goal_request(field));
  EXPECT_EQ(r.status, PlanStatus::kKeepRoute);
  EXPECT_TRUE(r.path_m.empty());
  EXPECT_FALSE(is_fallback(r.status));
}

}  // namespace
}  // namespace uavca
