// uavca detect: what the conflict detector sees at time 0.
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "core/angle.hpp"
#include "detect/conflict_detector.hpp"
#include "io/course_file.hpp"
#include "io/scenario_json.hpp"
#include "run_options.hpp"

namespace uavca::app {
namespace {

struct DetectOptions {
  std::string file;
  bool json = false;
  bool all = false;
  RunOptions run;
};

int run_detect(const DetectOptions& o) {
  Preset preset = o.run.resolve(nullptr);
  const Scenario s = read_run_scenario(o.file, preset);
  std::vector<Track> tracks;
  for (const auto& m : s.uavs) {
    tracks.push_back({m.start, heading_unit(m.initial_heading_rad()) * m.spec.speed_mps});
  }
  const auto pairs = predict_pairs(tracks, preset.detect);
  nlohmann::json list = nlohmann::json::array();
  for (const auto& p : pairs) {
    if (!o.all && !p.conflict) continue;
    list.push_back({{"uav_a", s.uavs[p.own].id},
                    {"uav_b", s.uavs[p.intruder].id},
                    {"tau_s", p.cpa.tau_s},
                    {"miss_distance_m", p.cpa.miss_distance_m},
                    {"range_m", p.cpa.range_m},
                    {"conflict", p.conflict},
                    {"in_alert_range", p.in_alert}});
  }
  if (o.json) {
    nlohmann::json doc = {{"time_s", 0.0},
                          {"lookahead_s", preset.detect.lookahead_s},
                          {"conflict_distance_m", preset.detect.conflict_distance_m},
                          {"alert_range_m", preset.detect.alert_range_m},
                          {"pairs", pairs.size()},
                          {"conflicts", std::move(list)}};
    std::cout << doc.dump(2) << "\n";
    return 0;
  }
  std::printf(
      "%zu UAVs, %zu pairs; conflict: 0 <= tau <= %.1f s and miss < %.1f m (or range < it)\n",
      s.uavs.size(), pairs.size(), preset.detect.lookahead_s, preset.detect.conflict_distance_m);
  std::printf("%-12s %-12s %10s %12s %10s %9s %6s\n", "uav_a", "uav_b", "tau_s", "miss_m",
              "range_m", "conflict", "alert");
  for (const auto& row : list) {
    std::printf("%-12s %-12s %10.2f %12.2f %10.2f %9s %6s\n",
                row["uav_a"].get<std::string>().c_str(), row["uav_b"].get<std::string>().c_str(),
                row["tau_s"].get<double>(), row["miss_distance_m"].get<double>(),
                row["range_m"].get<double>(), row["conflict"].get<bool>() ? "yes" : "no",
                row["in_alert_range"].get<bool>() ? "yes" : "no");
  }
  if (list.empty()) std::printf("(no predicted conflict)\n");
  return 0;
}

}  // namespace

void add_detect(CLI::App& app, Action& action) {
  auto o = std::make_shared<DetectOptions>();
  auto* cmd = app.add_subcommand(
      "detect",
      "Print the predicted conflicts between the scenario's UAVs as they stand at time 0 "
      "(pair, tau, miss distance, current range), as the detector sees them.");
  cmd->add_option("file", o->file, "scenario file (JSON, or the test bed's .course)")->required();
  cmd->add_flag("--json", o->json, "print one JSON object");
  cmd->add_flag("--all", o->all, "list every pair, not only those in conflict");
  o->run.add_to(*cmd);
  cmd->callback([o, &action] { action = [o] { return run_detect(*o); }; });
}

}  // namespace uavca::app
