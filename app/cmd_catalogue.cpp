// uavca planners / uavca params: the registries, listed.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "catalogue.hpp"
#include "commands.hpp"
#include "planners/registry.hpp"
#include "run_options.hpp"

namespace uavca::app {
namespace {

nlohmann::json param_list_json(const std::vector<ParamInfo>& params) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& p : params) {
    list.push_back({{"name", p.name},
                    {"unit", p.unit},
                    {"range", p.range},
                    {"default", p.value},
                    {"doc", p.doc}});
  }
  return list;
}

// {"alpha": "astar.alpha", ...}: each alias and the name it stands for.
nlohmann::json alias_json(const std::vector<std::pair<std::string, std::string>>& aliases) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [alias, name] : aliases) out[alias] = name;
  return out;
}

// The name column as wide as the longest name, so that a long key does not push its row out of
// line with the header.
int name_width(const std::vector<ParamInfo>& params) {
  std::size_t width = 24;
  for (const auto& p : params) width = std::max(width, p.name.size());
  return int(width);
}

void print_params(const std::vector<ParamInfo>& params, const char* value_header) {
  const int w = name_width(params);
  std::printf("    %-*s %-10s %-8s %-18s %s\n", w, "parameter", value_header, "unit", "range",
              "meaning");
  for (const auto& p : params) {
    std::printf("    %-*s %-10s %-8s %-18s %s\n", w, p.name.c_str(), p.value.c_str(),
                p.unit.c_str(), p.range.c_str(), p.doc.c_str());
  }
}

int run_planners(bool json) {
  if (json) {
    std::cout << planners_json().dump(2) << "\n";
    return 0;
  }
  for (const auto& e : planner_registry()) {
    const std::string counting = e.work_unit.empty() ? "" : ", counting " + e.work_unit;
    std::printf("%s (%s%s%s)\n  %s [%s]\n", e.name.c_str(),
                std::string(to_string(e.family)).c_str(), counting.c_str(),
                e.plans_independently ? ", plans independently" : "", e.summary.c_str(),
                e.source.c_str());
    if (e.params.empty()) {
      std::printf("    (no parameters)\n");
    } else {
      print_params(e.params, "default");
    }
    if (!e.aliases.empty()) {
      std::printf(
          "    (its keys also answer to their bare names, as earlier versions spelt them: "
          "%s for %s)\n",
          e.aliases.front().first.c_str(), e.aliases.front().second.c_str());
    }
    std::printf("\n");
  }
  return 0;
}

int run_params(const RunOptions& run, bool json) {
  if (json) {
    std::cout << params_json(run).dump(2) << "\n";
    return 0;
  }
  const Preset preset = run.resolve(nullptr);
  std::printf("preset %s\n", preset.name.c_str());
  print_params(preset.describe(), "value");
  return 0;
}

}  // namespace

nlohmann::json planners_json() {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& e : planner_registry()) {
    list.push_back(
        {{"name", e.name},
         {"summary", e.summary},
         {"source", e.source},
         {"family", std::string(to_string(e.family))},
         // What its results' policy_work counts; null for a path planner.
         {"work_unit", e.work_unit.empty() ? nlohmann::json() : nlohmann::json(e.work_unit)},
         {"plans_independently", e.plans_independently},
         {"colour", e.colour},
         {"params", param_list_json(e.params)},
         {"aliases", alias_json(e.aliases)}});
  }
  return list;
}

nlohmann::json params_json(const RunOptions& run) {
  const Preset preset = run.resolve(nullptr);
  return {{"preset", preset.name}, {"params", param_list_json(preset.describe())}};
}

void add_catalogue(CLI::App& app, Action& action) {
  auto* planners = app.add_subcommand(
      "planners", "List every planner: its name, what it is, and its parameters with defaults.");
  auto planners_json = std::make_shared<bool>(false);
  planners->add_flag("--json", *planners_json, "print JSON");
  planners->callback([planners_json, &action] {
    action = [planners_json] { return run_planners(*planners_json); };
  });

  auto* params = app.add_subcommand(
      "params",
      "List the simulation parameters of a preset (what --set can change besides a "
      "planner's own), with their values.");
  auto run = std::make_shared<RunOptions>();
  auto params_json_flag = std::make_shared<bool>(false);
  params->add_flag("--json", *params_json_flag, "print JSON");
  run->add_to(*params);
  params->callback([run, params_json_flag, &action] {
    action = [run, params_json_flag] { return run_params(*run, *params_json_flag); };
  });
}

}  // namespace uavca::app
