// uavca export / import: missions as ArduPilot's `QGC WPL 110` files, for Mission Planner,
// QGroundControl and the autopilot itself, and such files back as a scenario.
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <set>

#include "commands.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "io/course_file.hpp"
#include "io/kml.hpp"
#include "io/qgc_wpl.hpp"
#include "io/scenario_json.hpp"
#include "io/trace_json.hpp"
#include "option_checks.hpp"
#include "run_options.hpp"
#include "world/turning_points.hpp"

namespace uavca::app {
namespace {

namespace fs = std::filesystem;

struct ExportOptions {
  std::string file;
  std::string format = "qgc-wpl";
  std::string origin;
  double altitude_m = 100.0;
  double tolerance_m = 2.0;
  std::string start = "2026-01-01T00:00:00Z";
  std::string out;
  bool replace = false;
  RunOptions run;
};

// The mission files of `extension` in `dir` that an export of `uavs` would not write: left
// there, a later `import dir/*.waypoints` would read them as UAVs of this scenario.
std::vector<fs::path> other_missions(const fs::path& dir, const std::string& extension,
                                     const std::vector<UavMission>& uavs) {
  std::set<std::string> ours;
  for (const auto& m : uavs) ours.insert(m.id + extension);
  std::vector<fs::path> out;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const fs::path& f = entry.path();
    if (entry.is_regular_file(ec) && f.extension() == extension &&
        !ours.count(f.filename().string())) {
      out.push_back(f);
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string some_names(const std::vector<fs::path>& files) {
  std::string out;
  for (std::size_t i = 0; i < files.size() && i < 3; ++i) {
    out += (i ? ", " : "") + files[i].filename().string();
  }
  return files.size() > 3 ? out + ", ..." : out;
}

int run_export(const ExportOptions& o) {
  Preset preset = o.run.resolve(nullptr);
  if (o.format == "kml") {
    // A run's flown tracks: FILE is a trace, -o the KML file.
    const std::string text = read_text_file(o.file);
    if (!is_trace(text)) {
      throw InputError("--format kml draws a run's flown tracks, so FILE must be a trace, and '" +
                       o.file + "' is not one; write one with: uavca simulate " + o.file +
                       " --trace t.json");
    }
    check_writable(o.out);
    const FlownRun run = read_flown_run(text, o.file);
    write_file_atomically(
        o.out, trace_to_kml(text, parse_origin(o.origin), o.altitude_m, o.start, o.file));
    std::fprintf(stderr, "export: %zu flown tracks and %zu crashes as KML in %s\n", run.uavs.size(),
                 run.crashes.size(), o.out.c_str());
    return 0;
  }
  if (o.format != "qgc-wpl" && o.format != "plan" && o.format != "course") {
    throw InputError("--format '" + o.format + "': known formats: qgc-wpl, plan, kml, course");
  }
  const bool plan = o.format == "plan";
  const std::string extension = plan ? ".plan" : ".waypoints";
  const GeoOrigin origin = parse_origin(o.origin);
  // FILE is a scenario (its missions), or a trace: then what each UAV flew, avoidance
  // included, as the waypoints that reproduce it (the track's turning points).
  const std::string text = read_text_file(o.file);
  Scenario scenario;
  if (is_trace(text)) {
    if (!(o.tolerance_m > 0.0)) throw InputError("--tolerance must be positive");
    const FlownRun flown = read_flown_run(text, o.file);
    scenario.field = {flown.field_m, preset.world.cell_m};
    for (const FlownTrack& track : flown.uavs) {
      if (track.position_m.size() < 2) continue;  // it never flew
      const std::vector<Vec2> points = turning_points(track.position_m, o.tolerance_m);
      UavMission m;
      m.id = track.id;
      m.spec = preset.world.uav_spec();
      m.start = points.front();
      m.waypoints.assign(points.begin() + 1, points.end());
      scenario.uavs.push_back(std::move(m));
    }
  } else {
    scenario = read_run_scenario(o.file, preset);
  }
  if (o.format == "course") {
    // One file, -o, for the test bed or a study over a folder of courses.
    write_file_atomically(o.out, course_to_text(scenario, origin, o.altitude_m));
    std::fprintf(stderr, "export: %zu planes as a course in %s\n", scenario.uavs.size(),
                 o.out.c_str());
    return 0;
  }
  std::error_code ec;
  if (fs::exists(o.out, ec) && !fs::is_directory(o.out, ec)) {
    throw InputError("cannot write into '" + o.out + "': it is a file, not a folder");
  }
  // A folder that is not there yet is made, with its parents, as `mkdir -p` would.
  if (!fs::is_directory(o.out, ec) && (fs::create_directories(o.out, ec), ec)) {
    throw InputError("cannot make the folder '" + o.out + "': " + ec.message());
  }
  // Every file checked before any is written, so a bad folder leaves nothing half-done.
  for (const auto& m : scenario.uavs) check_writable(fs::path(o.out) / (m.id + extension));
  const std::vector<fs::path> others = other_missions(o.out, extension, scenario.uavs);
  if (!others.empty() && !o.replace) {
    throw InputError("'" + o.out + "' already holds " + std::to_string(others.size()) + " " +
                     extension + " file" + (others.size() > 1 ? "s" : "") +
                     " this export does not write (" + some_names(others) +
                     "), which an import of the folder would read as UAVs too; export into "
                     "another folder, or give --replace to remove them");
  }
  for (const auto& f : others) fs::remove(f, ec);
  if (!others.empty()) {
    std::fprintf(stderr, "export: removed %zu earlier mission file%s from %s (%s)\n", others.size(),
                 others.size() > 1 ? "s" : "", o.out.c_str(), some_names(others).c_str());
  }
  for (const auto& m : scenario.uavs) {
    write_file_atomically(fs::path(o.out) / (m.id + extension),
                          plan ? mission_to_qgc_plan(m, origin, o.altitude_m, m.spec.speed_mps)
                               : mission_to_qgc_wpl(m, origin, o.altitude_m));
  }
  std::fprintf(stderr, "export: %zu missions (%s) in %s\n", scenario.uavs.size(),
               plan ? "QGroundControl .plan" : "QGC WPL 110", o.out.c_str());
  return 0;
}

struct ImportOptions {
  std::vector<std::string> files;
  std::string origin;
  double field_m = 500.0;
  std::string out;
  RunOptions run;
};

// Natural order: "u2" before "u10", as a person numbers UAVs (the shell sorts u1, u10, u2).
bool natural_less(const std::string& a, const std::string& b) {
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (std::isdigit(static_cast<unsigned char>(a[i])) &&
        std::isdigit(static_cast<unsigned char>(b[j]))) {
      std::size_t ie = i, je = j;
      while (ie < a.size() && std::isdigit(static_cast<unsigned char>(a[ie]))) ++ie;
      while (je < b.size() && std::isdigit(static_cast<unsigned char>(b[je]))) ++je;
      std::string_view x(a.data() + i, ie - i), y(b.data() + j, je - j);
      while (x.size() > 1 && x.front() == '0') x.remove_prefix(1);
      while (y.size() > 1 && y.front() == '0') y.remove_prefix(1);
      if (x.size() != y.size()) return x.size() < y.size();
      if (x != y) return x < y;
      i = ie;
      j = je;
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i;
      ++j;
    }
  }
  return a.size() - i < b.size() - j;
}

int run_import(const ImportOptions& o) {
  const Preset preset = o.run.resolve(nullptr);
  const GeoOrigin origin = parse_origin(o.origin);
  check_writable(o.out);
  std::vector<std::string> files = o.files;
  std::stable_sort(files.begin(), files.end(), [](const std::string& a, const std::string& b) {
    return natural_less(fs::path(a).stem().string(), fs::path(b).stem().string());
  });
  Scenario scenario{{o.field_m, preset.world.cell_m}, {}};
  std::map<std::string, std::string> file_of_id;
  for (const auto& file : files) {
    UavMission m = parse_qgc_wpl(read_text_file(file), origin, file);
    m.id = fs::path(file).stem().string();
    m.spec = preset.world.uav_spec();
    if (const auto [at, fresh] = file_of_id.emplace(m.id, file); !fresh) {
      throw InputError(file + ": its UAV would be '" + m.id + "', as is " + at->second +
                       "'s (a UAV is named by its file)");
    }
    // Each mission through the scenario reader on its own, so that a rule it breaks (a point
    // outside the field) is reported against its file.
    const Scenario one{scenario.field, {m}};
    (void)parse_scenario(scenario_to_json(one), preset.world, file);
    scenario.uavs.push_back(std::move(m));
  }
  const std::string json = scenario_to_json(scenario);
  (void)parse_scenario(json, preset.world, o.out);
  write_file_atomically(o.out, json);
  std::fprintf(stderr, "import: %zu UAVs (%s ... %s) in %s\n", scenario.uavs.size(),
               scenario.uavs.front().id.c_str(), scenario.uavs.back().id.c_str(), o.out.c_str());
  return 0;
}

}  // namespace

void add_export(CLI::App& app, Action& action) {
  auto e = std::make_shared<ExportOptions>();
  auto* cmd = app.add_subcommand(
      "export",
      "Write each UAV's mission as an ArduPilot mission file (QGC WPL 110: home, then "
      "NAV_WAYPOINT items at a relative altitude), one FOLDER/<id>.waypoints per UAV, or as "
      "QGroundControl's .plan.");
  cmd->add_option("file", e->file,
                  "scenario file (JSON, or a test bed's .course file), or a trace (its UAVs' "
                  "flown tracks as missions; with kml, the tracks and crashes)")
      ->required();
  cmd->add_option(
         "--format", e->format,
         "qgc-wpl (ArduPilot's .waypoints), plan (QGroundControl's .plan JSON) or kml "
         "(Google Earth: a trace's flown tracks and crashes, into the file -o) or course (the "
         "AU_UAV_ROS test bed's course file, into the file -o)")
      ->capture_default_str();
  cmd->add_option("--origin", e->origin, "LAT,LON of the field's south-west corner, degrees")
      ->required();
  cmd->add_option("--altitude", e->altitude_m, "waypoint altitude above home, metres")
      ->check(number_in(-1e4, 1e5))
      ->capture_default_str();
  cmd->add_option("--tolerance", e->tolerance_m,
                  "a trace's missions: how far, in metres, the flown track may stray from the "
                  "legs between the waypoints that reproduce it")
      ->capture_default_str();
  cmd->add_option("--start", e->start, "with kml: the UTC instant of the run's time 0")
      ->capture_default_str();
  cmd->add_option("-o,--out", e->out,
                  "folder to write the mission files into (kml, course: the file)")
      ->required();
  cmd->add_flag("--replace", e->replace,
                "remove the folder's mission files of the same format that this export does not "
                "write (without it, such files are refused)");
  e->run.add_to(*cmd);
  cmd->callback([e, &action] { action = [e] { return run_export(*e); }; });

  auto i = std::make_shared<ImportOptions>();
  auto* imp = app.add_subcommand(
      "import",
      "Read ArduPilot mission files (QGC WPL 110), one UAV each (its id the file's name), into "
      "a scenario file.");
  imp->add_option("files", i->files,
                  "mission files (.waypoints), taken in natural order of their names (u2 before "
                  "u10)")
      ->required();
  imp->add_option("--origin", i->origin, "LAT,LON of the field's south-west corner, degrees")
      ->required();
  imp->add_option("--field", i->field_m, "side of the square field, metres")
      ->check(number_in(1.0, 1e6))
      ->capture_default_str();
  imp->add_option("-o,--out", i->out, "scenario file to write (JSON)")->required();
  i->run.add_to(*imp);
  imp->callback([i, &action] { action = [i] { return run_import(*i); }; });
}

}  // namespace uavca::app
