// The independent checker (src/check) against the simulator: it agrees on the traces of several
// planners and presets, crashes and conflicts included, and it catches doctored traces.
#include "check/trace_check.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>

#include "core/error.hpp"
#include "io/trace_json.hpp"
#include "planners/registry.hpp"
#include "sim/simulator.hpp"
#include "world/generator.hpp"

namespace uavca {
namespace {

using nlohmann::json;

struct Flown {
  json trace;
  RunMetrics metrics;
};

Flown fly(const std::string& preset_name, const std::string& planner, int uavs, double field_m,
          std::uint64_t seed, const std::vector<ParamOverride>& sets = {}) {
  Preset preset = preset_by_name(preset_name);
  for (const auto& o : sets) EXPECT_TRUE(preset.apply(o)) << o.key;
  const Scenario s = generate_scenario({field_m, preset.world.cell_m}, preset.world.uav_spec(),
                                       uavs, seed, preset.generator);
  RunOutput out = simulate(s, preset, find_planner(planner)->configure({}), {planner, true});
  return {json::parse(trace_to_json(s, preset, out.metrics, *out.trace)), out.metrics};
}

std::string listing(const TraceCheck& c) {
  std::string out;
  for (const auto& d : c.disagreements) out += to_text(d) + "\n";
  return out;
}

bool names(const TraceCheck& c, const std::string& metric_part) {
  return std::any_of(c.disagreements.begin(), c.disagreements.end(), [&](const Disagreement& d) {
    return d.metric.find(metric_part) != std::string::npos;
  });
}

struct Case {
  std::string preset;
  std::string planner;
  std::vector<ParamOverride> sets;
};

TEST(TraceCheck, AgreesWithTheSimulatorOnEveryPlannerAndPreset) {
  const std::vector<Case> cases = {
      {"thesis", "none", {}},
      {"thesis", "astar-conservative", {}},
      {"thesis", "astar-aggressive", {}},
      {"thesis", "orca", {}},
      {"thesis", "sipp", {}},
      {"thesis", "apf", {}},
      {"thesis", "pca", {}},
      {"thesis", "none", {{"crash_rule", "cell"}}},
      {"thesis", "astar-conservative", {{"crash_rule", "cell"}}},
      {"auburn", "none", {}},
      {"auburn", "sipp", {}},
  };
  std::int64_t crashes = 0, conflicts = 0, predicted = 0, runs = 0;
  bool cell_crash = false, sampled_crash = false;
  for (const Case& c : cases) {
    for (const std::uint64_t seed : {3u, 5u, 11u}) {
      const Flown f = fly(c.preset, c.planner, 16, 500.0, seed, c.sets);
      const TraceCheck check = check_trace(f.trace, "trace");
      EXPECT_TRUE(check.agrees()) << c.preset << " " << c.planner << " seed " << seed << " "
                                  << f.trace["metrics"]["crash_rule"] << ":\n"
                                  << listing(check);
      EXPECT_EQ(check.crash_events, std::size_t(f.metrics.crashes));
      EXPECT_GT(check.ticks, 0u);
      crashes += f.metrics.crashes;
      conflicts += f.metrics.conflicts;
      predicted += std::int64_t(check.predicted_pairs);
      cell_crash |= f.metrics.crash_rule == CrashRule::kCell && f.metrics.crashes > 0;
      sampled_crash |= f.metrics.crash_rule == CrashRule::kSampled && f.metrics.crashes > 0;
      ++runs;
    }
  }
  // The runs above hold what the checker must see: crashes (under the cell and the sampled rule
  // too), conflicts and predicted conflicts.
  EXPECT_GT(crashes, 0);
  EXPECT_GT(conflicts, 0);
  EXPECT_GT(predicted, 0);
  EXPECT_TRUE(cell_crash);
  EXPECT_TRUE(sampled_crash);
  EXPECT_EQ(runs, 33);
}

// A run of 16 UAVs with the baseline: crashes and conflicts, and the checker agrees.
json baseline_trace() {
  const Flown f = fly("thesis", "none", 16, 500.0, 3);
  EXPECT_TRUE(check_trace(f.trace, "trace").agrees());
  return f.trace;
}

// Two UAVs both flying, well apart, at tick k (far from either's end).
std::tuple<std::size_t, std::size_t, std::size_t> apart_pair(const json& trace) {
  const auto& uavs = trace["uavs"];
  for (std::size_t a = 0; a < uavs.size(); ++a) {
    for (std::size_t b = a + 1; b < uavs.size(); ++b) {
      const std::size_t n =
          std::min(uavs[a]["samples"]["t"].size(), uavs[b]["samples"]["t"].size());
      if (n < 100) continue;
      const std::size_t k = n / 2;
      const double dx =
          uavs[a]["samples"]["x"][k].get<double>() - uavs[b]["samples"]["x"][k].get<double>();
      const double dy =
          uavs[a]["samples"]["y"][k].get<double>() - uavs[b]["samples"]["y"][k].get<double>();
      if (std::hypot(dx, dy) > 60.0) return {a, b, k};
    }
  }
  ADD_FAILURE() << "no pair apart";
  return {0, 1, 1};
}

TEST(TraceCheck, CatchesASampleMovedOntoAnotherUav) {
  json trace = baseline_trace();
  const auto [a, b, k] = apart_pair(trace);
  auto& sa = trace["uavs"][a]["samples"];
  const auto& sb = trace["uavs"][b]["samples"];
  sa["x"][k] = sb["x"][k].get<double>() + 1.0;
  sa["y"][k] = sb["y"][k].get<double>();
  const TraceCheck check = check_trace(trace, "doctored");
  EXPECT_FALSE(check.agrees());
  EXPECT_TRUE(names(check, "crash ")) << listing(check);
  EXPECT_TRUE(names(check, "min_separation_m")) << listing(check);
  EXPECT_TRUE(names(check, "distance_per_tick_m")) << listing(check);
  EXPECT_TRUE(names(check, "distance_flown_m")) << listing(check);
}

TEST(TraceCheck, CatchesATurnSharperThanAllowed) {
  json trace = baseline_trace();
  auto& h = trace["uavs"][0]["samples"]["heading_deg"];
  ASSERT_GT(h.size(), 20u);
  // 2.2 deg a tick is allowed (22 deg/s x 0.1 s): one heading 5 deg off turns more than that
  // into it and out of it.
  h[10] = h[10].get<double>() + 5.0;
  const TraceCheck check = check_trace(trace, "doctored");
  EXPECT_TRUE(names(check, "uavs[u0].turn_deg_per_tick")) << listing(check);
  // The heading no longer matches where the UAV flew after either.
  EXPECT_TRUE(names(check, "uavs[u0].sideways_per_tick_m")) << listing(check);
}

TEST(TraceCheck, CatchesChangedRecordedMetrics) {
  const json original = baseline_trace();
  ASSERT_GT(original["metrics"]["crashes"].get<int>(), 0);
  {
    json trace = original;
    trace["metrics"]["crashes"] = trace["metrics"]["crashes"].get<int>() + 1;
    const TraceCheck check = check_trace(trace, "doctored");
    ASSERT_EQ(check.disagreements.size(), 1u) << listing(check);
    EXPECT_EQ(check.disagreements[0].metric, "crashes");
    EXPECT_EQ(check.disagreements[0].recorded,
              std::to_string(original["metrics"]["crashes"].get<int>() + 1));
  }
  {
    json trace = original;
    trace["metrics"]["crash_events"].erase(0);
    const TraceCheck check = check_trace(trace, "doctored");
    EXPECT_TRUE(names(check, "crash u")) << listing(check);
  }
  {
    json trace = original;
    trace["metrics"]["conflicts"] = trace["metrics"]["conflicts"].get<int>() + 1;
    EXPECT_TRUE(names(check_trace(trace, "doctored"), "conflicts"));
  }
  {
    json trace = original;
    trace["metrics"]["min_separation_m"] =
        trace["metrics"]["min_separation_m"].get<double>() + 0.01;
    EXPECT_TRUE(names(check_trace(trace, "doctored"), "min_separation_m"));
  }
  {
    json trace = original;
    auto& u = trace["metrics"]["uavs"][1];
    u["distance_flown_m"] = u["distance_flown_m"].get<double>() + 0.05;
    EXPECT_TRUE(names(check_trace(trace, "doctored"), "uavs[u1].distance_flown_m"));
  }
  {
    // The pooled ratio is checked against the samples' totals; a trace from before it, without
    // the key, is not faulted for lacking it.
    json trace = original;
    ASSERT_TRUE(trace["metrics"]["deviation_ratio_pooled"].is_number());
    trace["metrics"]["deviation_ratio_pooled"] =
        trace["metrics"]["deviation_ratio_pooled"].get<double>() + 0.001;
    const TraceCheck check = check_trace(trace, "doctored");
    ASSERT_EQ(check.disagreements.size(), 1u) << listing(check);
    EXPECT_EQ(check.disagreements[0].metric, "deviation_ratio_pooled");
    trace["metrics"].erase("deviation_ratio_pooled");
    EXPECT_TRUE(check_trace(trace, "older").agrees()) << listing(check_trace(trace, "older"));
  }
  {
    // A UAV that never avoids although a conflict is predicted.
    json trace = original;
    bool changed = false;
    for (auto& u : trace["uavs"]) {
      for (auto& p : u["samples"]["phase"]) {
        if (p == "avoiding") {
          p = "cruise";
          changed = true;
        }
      }
    }
    ASSERT_TRUE(changed);
    EXPECT_TRUE(names(check_trace(trace, "doctored"), ".phase at t=")) << "no avoidance check";
  }
}

TEST(TraceCheck, CatchesAClosestApproachTheSamplesDoNotShow) {
  const json original = baseline_trace();
  ASSERT_TRUE(original["closest_approach"].is_object());
  {
    // Farther than the samples show: some pair comes closer.
    json trace = original;
    trace["closest_approach"]["distance_m"] =
        trace["closest_approach"]["distance_m"].get<double>() + 0.01;
    const TraceCheck check = check_trace(trace, "doctored");
    EXPECT_TRUE(names(check, "closest_approach.distance_m")) << listing(check);
    EXPECT_TRUE(names(check, "closest_approach (pair and tick)")) << listing(check);
  }
  {
    // The right distance, claimed of a pair that is not that close then.
    json trace = original;
    const std::string a = trace["closest_approach"]["uav_a"].get<std::string>();
    const std::string other = a == "u0" ? "u1" : "u0";
    trace["closest_approach"][trace["closest_approach"]["uav_b"] == other ? "uav_b" : "uav_a"] =
        trace["closest_approach"]["uav_b"] == other ? a : other;
    const TraceCheck check = check_trace(trace, "doctored");
    EXPECT_TRUE(names(check, "closest_approach (pair and tick)")) << listing(check);
  }
  {
    json trace = original;
    trace["closest_approach"]["position_m"][0] =
        trace["closest_approach"]["position_m"][0].get<double>() + 1.0;
    const TraceCheck check = check_trace(trace, "doctored");
    ASSERT_EQ(check.disagreements.size(), 1u) << listing(check);
    EXPECT_EQ(check.disagreements[0].metric, "closest_approach.position_m");
  }
  {
    json trace = original;
    trace["closest_approach"] = nullptr;
    EXPECT_TRUE(names(check_trace(trace, "doctored"), "closest_approach")) << "null accepted";
  }
  {
    // A version 1 trace has none, and nothing is asked of it.
    json trace = original;
    trace.erase("closest_approach");
    trace["version"] = 1;
    EXPECT_TRUE(check_trace(trace, "version 1").agrees());
  }
}

// An A* run: UAVs avoid, so there are planner calls, and its waypoints are recorded.
json astar_trace() {
  const Flown f = fly("thesis", "astar-conservative", 16, 500.0, 5);
  const TraceCheck check = check_trace(f.trace, "trace");
  EXPECT_TRUE(check.agrees()) << listing(check);
  return f.trace;
}

TEST(TraceCheck, CatchesAWaypointCountedWhereItWasNotFlownNear) {
  const json original = astar_trace();
  // The first UAV with two waypoint passes or more.
  std::size_t u = 0;
  while (u < original["metrics"]["uavs"].size() &&
         original["metrics"]["uavs"][u]["waypoint_passes"].size() < 2) {
    ++u;
  }
  ASSERT_LT(u, original["metrics"]["uavs"].size());
  const double tick = original["tick_s"].get<double>();
  const std::string id = original["uavs"][u]["id"].get<std::string>();
  {
    // Counted 5 s early: too far from it then, and the check names it.
    json trace = original;
    auto& pass = trace["metrics"]["uavs"][u]["waypoint_passes"][1];
    pass["time_s"] = pass["time_s"].get<double>() - 50 * tick;
    const TraceCheck check = check_trace(trace, "doctored");
    EXPECT_TRUE(names(check, "uavs[" + id + "].waypoint_passes[1] at t=")) << listing(check);
  }
  {
    // Counted one tick late: the tick it surely counted at went by without it. (A pass within
    // a millimetre of the acceptance radius may go either way, so one clear of it.)
    json trace = original;
    auto& passes = trace["metrics"]["uavs"][u]["waypoint_passes"];
    std::size_t k = 0;
    while (k < passes.size() && passes[k]["miss_m"].get<double>() > 9.99) ++k;
    ASSERT_LT(k, passes.size());
    passes[k]["time_s"] = passes[k]["time_s"].get<double>() + tick;
    const TraceCheck check = check_trace(trace, "doctored");
    EXPECT_TRUE(names(check, "uavs[" + id + "].waypoint_passes[" + std::to_string(k) + "] at t="))
        << listing(check);
  }
  {
    json trace = original;
    auto& pass = trace["metrics"]["uavs"][u]["waypoint_passes"][0];
    pass["miss_m"] = pass["miss_m"].get<double>() + 0.01;
    EXPECT_TRUE(names(check_trace(trace, "doctored"), "waypoint_passes[0].miss_m"));
  }
  {
    json trace = original;
    trace["metrics"]["uavs"][u]["waypoint_passes"].erase(1);
    EXPECT_TRUE(names(check_trace(trace, "doctored"), "uavs[" + id + "].waypoint"));
  }
}

TEST(TraceCheck, CatchesPlannerCallsThatDoNotAddUp) {
  const json original = astar_trace();
  ASSERT_GT(original["planner_calls"].size(), 10u);
  {
    json trace = original;
    trace["planner_calls"].erase(3);
    const TraceCheck check = check_trace(trace, "doctored");
    EXPECT_TRUE(names(check, "planner_calls")) << listing(check);
  }
  {
    // A call made a fallback: the UAV's and the run's fallbacks no longer add up.
    json trace = original;
    for (auto& c : trace["planner_calls"]) {
      if (c[2] == "keep_plan" || c[2] == "planned") {
        c[2] = "no_path";
        break;
      }
    }
    const TraceCheck check = check_trace(trace, "doctored");
    EXPECT_TRUE(names(check, "fallbacks")) << listing(check);
  }
  {
    // A call half a decision step late.
    json trace = original;
    trace["planner_calls"][0][0] = trace["planner_calls"][0][0].get<double>() + 0.5;
    EXPECT_TRUE(names(check_trace(trace, "doctored"), "planner call at t="));
  }
}

TEST(TraceCheck, MalformedTracesAreInputErrors) {
  EXPECT_THROW((void)check_trace_text("not json", "a"), InputError);
  EXPECT_THROW((void)check_trace_text("{\"format\": \"other\"}", "b"), InputError);
  json trace = baseline_trace();
  trace["uavs"][0]["samples"]["x"].erase(3);
  EXPECT_THROW((void)check_trace(trace, "c"), InputError);
  trace = baseline_trace();
  trace.erase("metrics");
  try {
    (void)check_trace(trace, "d.json");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("d.json"), std::string::npos) << e.what();
  }
}

// The checker shares nothing with what it checks: none of its sources includes a header of the
// simulator, the detector, the planners or the world model (the CMake file checks its links).
TEST(TraceCheck, IncludesNothingOfTheSimulator) {
  const std::regex forbidden(R"(#include\s*"(sim|detect|plan|planners|world|study|io|link)/)");
  for (const char* file : {"check/trace_check.hpp", "check/trace_check.cpp"}) {
    std::ifstream in(std::string(UAVCA_SOURCE_DIR) + "/src/" + file);
    ASSERT_TRUE(in) << file;
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_FALSE(std::regex_search(text.str(), forbidden)) << file;
  }
}

}  // namespace
}  // namespace uavca
