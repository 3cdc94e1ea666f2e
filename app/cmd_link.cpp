// uavca link: the avoidance loop of the thesis's Fig. 3.4 against live MAVLink vehicles, and
// uavca sitl: a scenario played as simulated MAVLink vehicles, so the loop runs on one machine.
#include <atomic>
#include <chrono>
#include <csignal>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "core/error.hpp"
#include "io/course_file.hpp"
#include "io/scenario_json.hpp"
#include "link/avoidance_link.hpp"
#include "link/receive.hpp"
#include "link/simulated_fleet.hpp"
#include "run_options.hpp"

namespace uavca::app {
namespace {

using Clock = std::chrono::steady_clock;
std::atomic<bool> g_interrupted{false};

void on_signal(int) { g_interrupted = true; }

// Seconds since `start` on the clock of the loop: wall time times the speed-up (a scenario
// flown faster than real time, for tests; the link and the vehicles must share it).
double scaled_seconds(Clock::time_point start, double speedup) {
  return std::chrono::duration<double>(Clock::now() - start).count() * speedup;
}
Clock::time_point at_scaled(Clock::time_point start, double seconds, double speedup) {
  return start + std::chrono::duration_cast<Clock::duration>(
                     std::chrono::duration<double>(seconds / speedup));
}

nlohmann::json parse_counters_json(const mavlink::ParseCounters& c) {
  return {{"frames", c.frames},
          {"bad_checksum", c.bad_checksum},
          {"unknown_message", c.unknown_message},
          {"bad_header", c.bad_header},
          {"truncated", c.truncated},
          {"junk_bytes", c.junk_bytes}};
}

void check_positive(double value, const char* option) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw InputError(std::string(option) + " must be a positive number");
  }
}

struct TransferOptions {
  double timeout_s = 1.0;
  int retries = 5;
  void add_to(CLI::App& cmd) {
    cmd.add_option("--timeout", timeout_s,
                   "mission protocol: seconds without an answer before "
                   "sending again")
        ->capture_default_str();
    cmd.add_option("--retries", retries, "mission protocol: sends again before giving up")
        ->capture_default_str();
  }
  [[nodiscard]] mavlink::TransferTiming timing(double speedup) const {
    check_positive(timeout_s, "--timeout");
    if (retries < 0 || retries > 100) throw InputError("--retries must be 0 to 100");
    return {timeout_s * speedup, retries};  // on the loop's scaled clock
  }
};

struct LinkOptions {
  std::string listen;
  std::string planner = "astar-conservative";
  std::string origin;
  double field_m = 2000.0;
  double duration_s = 0.0;
  double idle_exit_s = 0.0;
  double speedup = 1.0;
  TransferOptions transfer;
  RunOptions run;
};

int run_link(const LinkOptions& o) {
  const auto endpoint = mavlink::parse_udp_endpoint(o.listen, "--listen");
  check_positive(o.speedup, "--speedup");
  check_positive(o.field_m, "--field");
  if (o.duration_s < 0 || o.idle_exit_s < 0) {
    throw InputError("--duration and --idle-exit must not be negative");
  }
  std::vector<ParamOverride> planner_overrides;
  mavlink::LinkConfig config;
  config.preset = o.run.resolve(&planner_overrides);
  check_field_limits({o.field_m, config.preset.world.cell_m}, "--field");
  if (!o.origin.empty()) config.origin = parse_origin(o.origin);
  config.field_m = o.field_m;
  config.cell_m = config.preset.world.cell_m;
  config.timing = o.transfer.timing(o.speedup);
  auto planners =
      configure_planners({o.planner}, planner_overrides, config.preset.planner_defaults);

  auto socket = mavlink::UdpSocket::listen(endpoint);
  mavlink::AvoidanceLink link(config, planners.front().second,
                              [&](std::vector<std::uint8_t> bytes) { socket.send(bytes); });
  mavlink::FrameParser parser(&mavlink::known_message);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::cerr << "uavca link: listening on " << endpoint.to_string() << " with " << o.planner << "\n";

  const Clock::time_point start = Clock::now();
  double last_heard_s = 0.0;
  bool heard = false;
  // Wakes every 20 ms of wall time: retries and decision steps are due at most that late.
  while (!g_interrupted) {
    const double now = scaled_seconds(start, o.speedup);
    if (o.duration_s > 0 && now >= o.duration_s) break;
    if (o.idle_exit_s > 0 && heard && now - last_heard_s >= o.idle_exit_s) break;
    mavlink::receive_until(socket, parser, Clock::now() + std::chrono::milliseconds(20),
                           [&](const mavlink::Frame& f) {
                             const double t = scaled_seconds(start, o.speedup);
                             if (f.system_id != 255) {
                               heard = true;
                               last_heard_s = t;
                             }
                             link.on_frame(f, t);
                           });
    link.on_time(scaled_seconds(start, o.speedup));
  }
  const auto c = link.counters();
  nlohmann::json out = {{"planner", o.planner},
                        {"duration_s", scaled_seconds(start, o.speedup)},
                        {"vehicles", c.vehicles},
                        {"traffic", c.traffic},
                        {"decisions", c.decisions},
                        {"plans", c.plans},
                        {"avoidance_uploads", c.avoidance_uploads},
                        {"restores", c.restores},
                        {"uploads_accepted", c.uploads_accepted},
                        {"uploads_failed", c.uploads_failed},
                        {"resends", c.resends},
                        {"outside_field", c.outside_field},
                        {"implausible", c.implausible},
                        {"frames", parse_counters_json(parser.counters())}};
  std::cout << out.dump(2) << "\n";
  return 0;
}

struct SitlOptions {
  std::string vehicles;
  std::string connect;
  std::string origin;
  double speedup = 1.0;
  double altitude_m = 100.0;
  double wait_s = 0.0;
  TransferOptions transfer;
  RunOptions run;
};

int run_sitl(const SitlOptions& o) {
  const auto endpoint = mavlink::parse_udp_endpoint(o.connect, "--connect");
  check_positive(o.speedup, "--speedup");
  if (o.wait_s < 0) throw InputError("--wait must not be negative");
  mavlink::FleetConfig config;
  config.preset = o.run.resolve(nullptr);
  config.altitude_m = float(o.altitude_m);
  config.timing = o.transfer.timing(o.speedup);
  Scenario scenario;
  if (std::filesystem::path(o.vehicles).extension() == ".course") {
    // A course file carries its place on the earth: its north-west corner.
    Course course = parse_course(read_text_file(o.vehicles), config.preset.world, o.vehicles);
    scenario = std::move(course.scenario);
    config.origin = {course.north_west_lat_deg, course.north_west_lon_deg};
    config.origin_at_m = {0.0, scenario.field.size_m};
    if (!o.origin.empty()) throw InputError("--origin: a course file gives its own position");
  } else {
    scenario = read_run_scenario(o.vehicles, config.preset);
    if (o.origin.empty()) {
      throw InputError("--origin LAT,LON is needed to place a JSON scenario on the earth");
    }
    config.origin = parse_origin(o.origin);
  }

  auto socket = mavlink::UdpSocket::connect(endpoint);
  mavlink::SimulatedFleet fleet(scenario, config,
                                [&](std::vector<std::uint8_t> bytes) { socket.send(bytes); });
  mavlink::FrameParser parser(&mavlink::known_message);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::cerr << "uavca sitl: " << scenario.uavs.size() << " vehicles to " << endpoint.to_string()
            << "\n";

  const double tick = config.preset.sim.tick_s;
  const Clock::time_point start = Clock::now();
  // The flight's time 0 comes after the wait: before it the vehicles sit at their starts,
  // announcing themselves, so that a link can have their missions before they move.
  double now = -o.wait_s;
  while (!g_interrupted && now < 0.0) {
    fleet.announce(now);
    now += tick;
    mavlink::receive_until(socket, parser, at_scaled(start, now + o.wait_s, o.speedup),
                           [&](const mavlink::Frame& f) { fleet.on_frame(f, now); });
  }
  now = 0.0;
  while (!g_interrupted && !fleet.finished(now)) {
    fleet.step(now);
    now += tick;
    mavlink::receive_until(socket, parser, at_scaled(start, now + o.wait_s, o.speedup),
                           [&](const mavlink::Frame& f) { fleet.on_frame(f, now); });
  }
  const auto s = fleet.summary();
  nlohmann::json crashes = nlohmann::json::array();
  for (const auto& e : s.crash_events) {
    crashes.push_back(
        {{"time_s", e.time_s}, {"a", e.uav_a}, {"b", e.uav_b}, {"distance_m", e.distance_m}});
  }
  nlohmann::json out = {
      {"vehicles", s.vehicles},
      {"duration_s", s.duration_s},
      {"crashes", s.crashes},
      {"crashed_vehicles", s.crashed_vehicles},
      {"completed", s.completed},
      {"missions_received", s.missions_received},
      {"min_separation_m", std::isfinite(s.min_separation_m) ? nlohmann::json(s.min_separation_m)
                                                             : nlohmann::json(nullptr)},
      {"crash_events", crashes},
      {"frames", parse_counters_json(parser.counters())}};
  std::cout << out.dump(2) << "\n";
  return 0;
}

}  // namespace

void add_link(CLI::App& app, Action& action) {
  auto o = std::make_shared<LinkOptions>();
  auto* cmd = app.add_subcommand(
      "link", "Listen for MAVLink vehicles, detect conflicts and upload avoidance missions");
  cmd->add_option("--listen", o->listen, "udp:HOST:PORT to listen on (udp:127.0.0.1:14550)")
      ->required();
  cmd->add_option("--planner", o->planner, "planner (uavca planners)")->capture_default_str();
  cmd->add_option("--origin", o->origin,
                  "LAT,LON of the field's south-west corner (default: the field is centred on "
                  "the first position heard)");
  cmd->add_option("--field", o->field_m, "field side, m")->capture_default_str();
  cmd->add_option("--duration", o->duration_s,
                  "stop after this many seconds (0: run until "
                  "interrupted)")
      ->capture_default_str();
  cmd->add_option("--idle-exit", o->idle_exit_s,
                  "stop once vehicles were heard and then none for this many seconds (0: never)")
      ->capture_default_str();
  cmd->add_option("--speedup", o->speedup, "the clock's rate against wall time (tests with sitl)")
      ->capture_default_str();
  o->transfer.add_to(*cmd);
  o->run.add_to(*cmd);
  cmd->callback([o, &action] { action = [o] { return run_link(*o); }; });

  auto s = std::make_shared<SitlOptions>();
  auto* sitl = app.add_subcommand(
      "sitl", "Fly a scenario as simulated MAVLink vehicles that talk to a ground station");
  sitl->add_option("--vehicles", s->vehicles, "scenario file (JSON or .course)")->required();
  sitl->add_option("--connect", s->connect, "udp:HOST:PORT of the ground station")->required();
  sitl->add_option("--origin", s->origin, "LAT,LON of a JSON scenario's south-west corner");
  sitl->add_option("--altitude", s->altitude_m, "flight altitude above home, m")
      ->capture_default_str();
  sitl->add_option("--wait", s->wait_s,
                   "seconds the vehicles wait at their starts, talking, before they fly")
      ->capture_default_str();
  sitl->add_option("--speedup", s->speedup, "the clock's rate against wall time")
      ->capture_default_str();
  s->transfer.add_to(*sitl);
  s->run.add_to(*sitl);
  sitl->callback([s, &action] { action = [s] { return run_sitl(*s); }; });
}

}  // namespace uavca::app
