#include "io/study_folder.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "core/atomic_file.hpp"
#include "io/replay_html.hpp"
#include "io/trace_json.hpp"

namespace uavca {
namespace fs = std::filesystem;

namespace {

std::string trace_json_of(const FlownAgain& flown, const Preset& preset) {
  return trace_to_json(flown.scenario, preset, flown.run.metrics, *flown.run.trace);
}

}  // namespace

void write_study_json(const fs::path& dir, const StudySpec& spec, const std::string& settings_json,
                      const std::vector<PlannerAbout>& about, const std::string& trajectory) {
  nlohmann::json doc = nlohmann::json::parse(settings_json);
  if (!trajectory.empty()) doc["trajectory_trace"] = trajectory;
  doc["planners"] = spec.planners;
  nlohmann::json info = nlohmann::json::object();
  for (const auto& a : about) {
    info[a.name] = {{"family", a.family}, {"colour", a.colour}, {"source", a.source}};
  }
  doc["planner_info"] = info;
  if (spec.courses.empty()) {
    doc["uavs"] = spec.uav_counts;
    doc["fields"] = spec.fields_m;
    doc["scenarios"] = spec.scenarios;
  } else {
    // The configurations the courses make; how many courses each holds varies.
    std::vector<int> uavs;
    std::vector<double> fields;
    nlohmann::json names = nlohmann::json::array();
    for (const auto& c : spec.courses) {
      uavs.push_back(int(c.scenario.uavs.size()));
      fields.push_back(c.scenario.field.size_m);
      names.push_back(c.name);
    }
    std::sort(uavs.begin(), uavs.end());
    std::sort(fields.begin(), fields.end());
    uavs.erase(std::unique(uavs.begin(), uavs.end()), uavs.end());
    fields.erase(std::unique(fields.begin(), fields.end()), fields.end());
    doc["uavs"] = uavs;
    doc["fields"] = fields;
    doc["courses"] = names;
    // Where they came from: the folder, and where each course lies on the earth (its header's
    // north-west corner, else its points' bounding box).
    doc["courses_folder"] = spec.courses_folder;
    nlohmann::json origins = nlohmann::json::object();
    for (const auto& c : spec.courses) {
      if (c.scenario.north_west) {
        origins[c.name] = {c.scenario.north_west->lat_deg, c.scenario.north_west->lon_deg};
      }
    }
    doc["course_origins"] = origins;
  }
  write_file_atomically(dir / "study.json", doc.dump(2) + "\n");
}

namespace {

// Removes the files of `extension` in `dir / sub` other than `keep`: what an earlier study in
// the same folder wrote there, which nothing would list any more (only uavca writes there).
void remove_others(const fs::path& dir, const char* sub, const char* extension,
                   const std::set<std::string>& keep) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir / sub, ec)) {
    const fs::path& f = entry.path();
    if (f.extension() == extension && !keep.count(std::string(sub) + "/" + f.filename().string())) {
      fs::remove(f, ec);
    }
  }
}

}  // namespace

std::string write_trajectory_trace(const fs::path& dir, const FlownAgain& flown,
                                   const Preset& preset) {
  fs::create_directories(dir / "traces");
  const std::string name = "traces/" + flown.key.id() + ".json";
  write_file_atomically(dir / name, trace_json_of(flown, preset));
  remove_others(dir, "traces", ".json", {name});
  return name;
}

void write_replays(const fs::path& dir, std::span<const NotableRun> runs,
                   const std::function<FlownAgain(const RunKey&)>& fly, const Preset& preset) {
  fs::create_directories(dir / "replays");
  nlohmann::json list = nlohmann::json::array();
  for (const auto& notable : runs) {
    const RunKey& key = notable.key;
    const std::string file = "replays/" + key.id() + ".html";
    if (!fs::exists(dir / file)) {
      write_file_atomically(dir / file,
                            replay_html(trace_json_of(fly(key), preset), key.id()).html);
    }
    list.push_back({{"run_id", key.id()},
                    {"course", key.course},
                    {"field_m", key.field_m},
                    {"uavs", key.uavs},
                    {"planner", key.planner},
                    {"scenario", key.scenario},
                    {"why", notable.why},
                    {"file", file}});
  }
  write_file_atomically(dir / "replays.json", list.dump(2) + "\n");
  std::set<std::string> listed;
  for (const auto& r : list) listed.insert(r["file"].get<std::string>());
  remove_others(dir, "replays", ".html", listed);
}

}  // namespace uavca
