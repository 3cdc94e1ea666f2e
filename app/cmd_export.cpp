// uavca export / import: missions as ArduPilot's `QGC WPL 110` files, for Mission Planner,
// QGroundControl and the autopilot itself, and such files back as a scenario.
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <memory>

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
  RunOptions run;
};

int run_export(const ExportOptions& o) {
  Preset preset = o.run.resolve(nullptr);
  if (o.format == "kml") {
    // A run's flown tracks: FILE is a trace, -o the KML file.
    const std::string kml =
        trace_to_kml(read_text_file(o.file), parse_origin(o.origin), o.altitude_m, o.start, o.file);
    write_file_atomically(o.out, kml);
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

int run_import(const ImportOptions& o) {
  const Preset preset = o.run.resolve(nullptr);
  const GeoOrigin origin = parse_origin(o.origin);
  check_writable(o.out);
  Scenario scenario{{o.field_m, preset.world.cell_m}, {}};
  for (const auto& file : o.files) {
    UavMission m = parse_qgc_wpl(read_text_file(file), origin, file);
    m.id = fs::path(file).stem().string();
    m.spec = preset.world.uav_spec();
    scenario.uavs.push_back(std::move(m));
  }
  // Through the scenario reader, so that the import is held to every rule a scenario file is
  // (points in the field, unique ids).
  const std::string json = scenario_to_json(scenario);
  (void)parse_scenario(json, preset.world, o.out);
  write_file_atomically(o.out, json);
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
  e->run.add_to(*cmd);
  cmd->callback([e, &action] { action = [e] { return run_export(*e); }; });

  auto i = std::make_shared<ImportOptions>();
  auto* imp = app.add_subcommand(
      "import",
      "Read ArduPilot mission files (QGC WPL 110), one UAV each (its id the file's name), into "
      "a scenario file.");
  imp->add_option("files", i->files, "mission files (.waypoints)")->required();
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
