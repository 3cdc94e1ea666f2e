// uavca simulate: one run of a scenario per planner, its metrics, and optionally its trace.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "io/course_file.hpp"
#include "io/replay_html.hpp"
#include "io/result_json.hpp"
#include "io/scenario_json.hpp"
#include "io/trace_json.hpp"
#include "option_checks.hpp"
#include "planners/registry.hpp"
#include "run_options.hpp"
#include "sim/metric_columns.hpp"
#include "sim/score_sheet.hpp"
#include "sim/simulator.hpp"

namespace uavca::app {
namespace {

struct SimulateOptions {
  std::string file;
  std::vector<std::string> planners{"astar-conservative"};
  bool json = false;
  bool score = false;
  std::string trace;
  std::string html;
  int threads = 1;  // planning threads (SimOptions::planning_threads)
  RunOptions run;
};

std::string cell_text(const nlohmann::json& v) {
  if (v.is_null()) return "-";
  if (v.is_number_float()) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3f", v.get<double>());
    return buf;
  }
  return v.dump();
}

void print_table(const std::vector<nlohmann::json>& results) {
  std::printf("%-24s", "metric");
  for (const auto& r : results) std::printf(" %20s", r["planner"].get<std::string>().c_str());
  std::printf("\n");
  // Every run metric of the schema but the crash rule, which is said once below.
  for (const RunColumn& c : run_metric_columns()) {
    if (c.json_key.empty() || c.json_key == "crash_rule") continue;
    const std::string key(c.json_key);
    std::printf("%-24s", key.c_str());
    for (const auto& r : results) std::printf(" %20s", cell_text(r[key]).c_str());
    std::printf("\n");
  }
  std::printf("crash rule: %s\n", results.front()["crash_rule"].get<std::string>().c_str());
}

nlohmann::json score_to_json(const ScoreSheet& s) {
  nlohmann::json planes = nlohmann::json::array();
  for (const auto& p : s.planes) {
    planes.push_back({{"id", p.id},
                      {"distance_travelled_m", p.distance_travelled_m},
                      {"minimum_travel_m", p.minimum_travel_m},
                      {"waypoints_achieved", p.waypoints_achieved},
                      {"time_of_death_s", p.time_of_death_s ? nlohmann::json(*p.time_of_death_s)
                                                            : nlohmann::json(nullptr)}});
  }
  return {{"planes", planes},
          {"waypoints_achieved", s.waypoints_achieved},
          {"conflicts", s.conflicts},
          {"collisions", s.collisions},
          {"score", s.score}};
}

// The evaluator's sheet, laid out as the test bed's `.score` files are: a line per plane, then
// the totals.
void print_score(const std::string& planner, const ScoreSheet& s) {
  std::printf("\nscore sheet (AU_UAV_ROS evaluator), planner %s\n", planner.c_str());
  std::printf("%-10s %22s %18s %20s %16s\n", "plane", "distance_travelled_m", "minimum_travel_m",
              "waypoints_achieved", "time_of_death_s");
  for (const auto& p : s.planes) {
    char death[32] = "-";
    if (p.time_of_death_s) std::snprintf(death, sizeof death, "%.1f", *p.time_of_death_s);
    std::printf("%-10s %22.3f %18.3f %20d %16s\n", p.id.c_str(), p.distance_travelled_m,
                p.minimum_travel_m, p.waypoints_achieved, death);
  }
  std::printf("waypoints achieved %d (x %d), conflicts %lld (x %d), collisions %d: score %lld\n",
              s.waypoints_achieved, kPointsPerWaypoint, static_cast<long long>(s.conflicts),
              kPointsPerConflict, s.collisions, static_cast<long long>(s.score));
}

int run_simulate(const SimulateOptions& o) {
  std::vector<ParamOverride> planner_overrides;
  Preset preset = o.run.resolve(&planner_overrides);
  const Scenario scenario = read_run_scenario(o.file, preset);

  // Check every planner and its parameters before running anything.
  const auto runs = configure_planners(o.planners, planner_overrides, preset.planner_defaults);
  // With several planners, one file each: t.json becomes t.none.json, t.orca.json. All are
  // checked before anything flies.
  const auto file_for = [&](const std::string& file, const std::string& planner) {
    if (file.empty() || runs.size() == 1) return file;
    const std::filesystem::path p(file);
    return (p.parent_path() / (p.stem().string() + "." + planner + p.extension().string()))
        .string();
  };
  for (const std::string* file : {&o.trace, &o.html}) {
    for (const auto& [name, factory] : runs) {
      if (!file->empty()) check_writable(file_for(*file, name));
    }
  }
  const bool record = !o.trace.empty() || !o.html.empty();

  std::vector<nlohmann::json> results;
  std::vector<std::pair<std::string, ScoreSheet>> scores;
  for (const auto& [name, factory] : runs) {
    const RunOutput out = simulate(scenario, preset, factory, {name, record, o.threads});
    results.push_back(metrics_to_json(out.metrics));
    if (o.score) {
      scores.emplace_back(name, score_sheet(out.metrics));
      results.back()["score"] = score_to_json(scores.back().second);
    }
    if (out.trace) {
      const std::string trace = trace_to_json(scenario, preset, out.metrics, *out.trace);
      const std::string trace_file = file_for(o.trace, name);
      const std::string html_file = file_for(o.html, name);
      if (!trace_file.empty()) write_file_atomically(trace_file, trace);
      if (!html_file.empty()) {
        const ReplayPage page = replay_html(trace, o.file);
        write_file_atomically(html_file, page.html);
        if (page.thinned()) {
          std::cerr << html_file << ": " << page.note(kReplayBudgetBytes)
                    << " (uavca replay --max-mb 0 on the --trace keeps all)\n";
        }
      }
      if (runs.size() > 1) {
        std::cerr << "simulate: " << name << "'s run in"
                  << (trace_file.empty() ? "" : " " + trace_file)
                  << (html_file.empty() ? "" : " " + html_file) << "\n";
      }
    }
  }
  if (o.json) {
    std::cout << (results.size() == 1 ? results.front() : nlohmann::json(results)).dump(2) << "\n";
  } else {
    print_table(results);
    for (const auto& [name, sheet] : scores) print_score(name, sheet);
  }
  return 0;
}

}  // namespace

void add_simulate(CLI::App& app, Action& action) {
  auto o = std::make_shared<SimulateOptions>();
  auto* cmd = app.add_subcommand(
      "simulate",
      "Fly a scenario with a planner and print the metrics. Several "
      "planners (--planner a,b or repeated) run the same scenario side by side.");
  cmd->add_option("file", o->file, "scenario file (JSON, or a test bed's .course file)")
      ->required();
  cmd->add_option("--planner", o->planners, "planner name(s); `uavca planners` lists them")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_flag("--json", o->json, "print one JSON object (an array for several planners)");
  cmd->add_flag("--score", o->score,
                "also the AU_UAV_ROS evaluator's score sheet: 5 a waypoint, -1 a conflict");
  cmd->add_option("--trace", o->trace,
                  "write every UAV's flown trajectory (docs/trace-format.md); with several "
                  "planners one file each, t.json as t.none.json, t.orca.json");
  cmd->add_option("--html", o->html,
                  "write the run as a self-contained HTML replay (several planners: one each, "
                  "as --trace)");
  cmd->add_option("--threads", o->threads,
                  "ask the re-plans of a decision step on this many threads at once, for the "
                  "planners that plan independently (" +
                      independent_planner_names() +
                      "); the metrics are the same whatever the count, but for the planning "
                      "times")
      ->check(whole_number(1, 1024));
  o->run.add_to(*cmd);
  cmd->callback([o, &action] { action = [o] { return run_simulate(*o); }; });
}

}  // namespace uavca::app
