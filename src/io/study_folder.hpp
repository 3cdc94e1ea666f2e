#pragma once
// The files of a study folder besides its store (docs: README "Studies"): study.json (the
// settings, the grid and what the registry says of each planner, for the report), the trace of
// the trajectory figure's run in traces/, and the replays of the notable runs in replays/ with
// their list replays.json. Every file is written whole or not at all.
#include <filesystem>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "study/flown_again.hpp"
#include "study/study_store.hpp"

namespace uavca {

// What the registry says of a planner, for the report (its family and colour) and its reader.
struct PlannerAbout {
  std::string name;
  std::string family;
  std::string colour;
  std::string source;
};

// DIR/study.json: `settings_json` (study/study_settings.hpp) with the grid, the planners and
// their `about`, and `trajectory` (a file name inside DIR, or empty) for the report.
void write_study_json(const std::filesystem::path& dir, const StudySpec& spec,
                      const std::string& settings_json, const std::vector<PlannerAbout>& about,
                      const std::string& trajectory);

// DIR/traces/<run id>.json, the run's trace; returns its file name inside DIR.
[[nodiscard]] std::string write_trajectory_trace(const std::filesystem::path& dir,
                                                 const FlownAgain& flown, const Preset& preset);

// DIR/replays/<run id>.html for each run (flown again by `fly` only when its replay is not
// there yet), and DIR/replays.json listing them all.
void write_replays(const std::filesystem::path& dir, std::span<const NotableRun> runs,
                   const std::function<FlownAgain(const RunKey&)>& fly, const Preset& preset);

}  // namespace uavca
