#include "link/simulated_fleet.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/angle.hpp"
#include "link/mission_items.hpp"
#include "sim/autopilot.hpp"
#include "sim/crash_check.hpp"

namespace uavca::mavlink {
namespace {

constexpr std::uint8_t kAdsbReceiverSystem = 250;
constexpr std::uint8_t kAdsbReceiverComponent = 156;  // MAV_COMP_ID_ADSB
constexpr std::uint32_t kFirstIcao = 0xA00000;

}  // namespace

struct SimulatedFleet::Vehicle {
  Vehicle(std::uint8_t system_id, Transmit transmit, TransferTiming timing)
      : sender(system_id, 1), server(sender, std::move(transmit), timing) {}

  Sender sender;
  MissionServer server;
  UavMission mission;  // the waypoints of the server's mission (items 1 on), in local metres
  Autopilot autopilot;
  std::uint32_t icao = 0;
  bool airborne = true;
  bool crashed = false;
  Vec2 velocity;

  [[nodiscard]] std::uint16_t current_seq() const {
    return std::uint16_t(autopilot.next_waypoint + 1);
  }
  // Item i of the mission is waypoint i - 1. An item that is not a waypoint (a command) is
  // put where the one before it is, so that it is passed over at once.
  void take_mission(const GeoFrame& frame) {
    const auto& items = server.mission();
    mission.waypoints.clear();
    Vec2 last = mission.start;
    for (std::size_t i = 1; i < items.size(); ++i) {
      if (is_waypoint(items[i])) last = local_of(items[i], frame);
      mission.waypoints.push_back(last);
    }
  }
};

SimulatedFleet::SimulatedFleet(const Scenario& scenario, FleetConfig config, Transmit transmit)
    : scenario_(scenario),
      config_(std::move(config)),
      transmit_(std::move(transmit)),
      frame_(config_.origin, config_.origin_at_m),
      adsb_sender_(kAdsbReceiverSystem, kAdsbReceiverComponent) {
  const SimParams& sim = config_.preset.sim;
  for (std::size_t i = 0; i < scenario_.uavs.size(); ++i) {
    const UavMission& m = scenario_.uavs[i];
    auto v = std::make_unique<Vehicle>(std::uint8_t(i + 1), transmit_, config_.timing);
    v->mission = m;
    v->icao = kFirstIcao + std::uint32_t(i);
    v->server.set_mission(mission_items(m.start, m.waypoints, frame_, config_.altitude_m));
    v->autopilot.pose = {m.start,
                         !m.heading_rad && sim.start_north ? 0.0 : m.initial_heading_rad()};
    v->autopilot.leg_from = m.start;
    v->velocity = heading_unit(v->autopilot.pose.heading_rad) * m.spec.speed_mps;
    vehicles_.push_back(std::move(v));
  }
  summary_.vehicles = int(vehicles_.size());
  summary_.min_separation_m = std::numeric_limits<double>::infinity();
}

SimulatedFleet::~SimulatedFleet() = default;

void SimulatedFleet::on_frame(const Frame& frame, double now_s) {
  const auto target = target_system_of(frame);
  if (!target || *target == 0 || *target > vehicles_.size()) return;
  Vehicle& v = *vehicles_[*target - 1];
  if (!v.airborne || !v.mission.cooperative) return;
  if (const auto set = unpack<MissionSetCurrent>(frame)) {
    if (set->seq >= 1 && set->seq <= v.mission.waypoints.size()) {
      v.autopilot.next_waypoint = set->seq - 1u;
      v.autopilot.leg_from = v.autopilot.pose.position;
    }
    transmit_(
        v.sender.frame(MissionCurrent{v.current_seq(), std::uint16_t(v.server.mission().size())}));
    return;
  }
  if (v.server.on_frame(frame, now_s)) {
    ++summary_.missions_received;
    // ArduPilot keeps the mission index across an upload; the link then sets the one it wants.
    v.take_mission(frame_);
    if (!v.mission.waypoints.empty()) {
      v.autopilot.next_waypoint =
          std::min(v.autopilot.next_waypoint, v.mission.waypoints.size() - 1);
    }
    v.autopilot.leg_from = v.autopilot.pose.position;
  }
}

void SimulatedFleet::telemetry(Vehicle& v, double now_s) {
  const LatLon at = frame_.to_geodetic(v.autopilot.pose.position);
  const double heading_cdeg =
      std::fmod(rad_to_deg(v.autopilot.pose.heading_rad) * 100.0 + 36000.0, 36000.0);
  if (!v.mission.cooperative) {
    AdsbVehicle report;
    report.icao_address = v.icao;
    report.lat = to_deg_e7(at.lat_deg);
    report.lon = to_deg_e7(at.lon_deg);
    report.altitude = std::int32_t(config_.altitude_m * 1000);
    report.heading = std::uint16_t(std::lround(heading_cdeg) % 36000);
    report.hor_velocity = std::uint16_t(std::lround(norm(v.velocity) * 100));
    report.flags = kAdsbValidCoords | kAdsbValidHeading | kAdsbValidVelocity;
    report.tslc = 1;
    transmit_(adsb_sender_.frame(report));
    return;
  }
  GlobalPositionInt p;
  p.time_boot_ms = std::uint32_t(std::lround(now_s * 1000));
  p.lat = to_deg_e7(at.lat_deg);
  p.lon = to_deg_e7(at.lon_deg);
  p.alt = std::int32_t(config_.altitude_m * 1000);
  p.relative_alt = p.alt;
  p.vx = std::int16_t(std::lround(v.velocity.y * 100));  // north
  p.vy = std::int16_t(std::lround(v.velocity.x * 100));  // east
  p.hdg = std::uint16_t(std::lround(heading_cdeg) % 36000);
  transmit_(v.sender.frame(p));
}

void SimulatedFleet::announce(double now_s) {
  // Periods counted from the first call, which may come before the flight's time 0.
  const auto due = [&](double& next, double period) {
    if (now_s + 1e-9 < next) return false;
    next = (std::isfinite(next) ? next : now_s) + period;
    return true;
  };
  if (due(next_heartbeat_s_, 1.0)) {
    for (auto& v : vehicles_) {
      if (!v->airborne || !v->mission.cooperative) continue;
      Heartbeat hb;
      hb.type = kMavTypeFixedWing;
      hb.autopilot = kMavAutopilotArdupilot;
      hb.base_mode = kModeFlagCustomEnabled | kModeFlagAutoEnabled | kModeFlagSafetyArmed;
      hb.custom_mode = kPlaneModeAuto;
      hb.system_status = kMavStateActive;
      transmit_(v->sender.frame(hb));
      transmit_(v->sender.frame(
          MissionCurrent{v->current_seq(), std::uint16_t(v->server.mission().size())}));
    }
  }
  if (due(next_telemetry_s_, config_.telemetry_period_s)) {
    for (auto& v : vehicles_) {
      if (v->airborne) telemetry(*v, now_s);
    }
  }
  for (auto& v : vehicles_) v->server.on_time(now_s);
}

void SimulatedFleet::step(double now_s) {
  const SimParams& sim = config_.preset.sim;
  const Field& field = scenario_.field;
  announce(now_s);

  std::vector<Vec2> before(vehicles_.size());
  for (std::size_t i = 0; i < vehicles_.size(); ++i) {
    Vehicle& v = *vehicles_[i];
    before[i] = v.autopilot.pose.position;
    if (!v.airborne) continue;
    FlownTick flown = v.autopilot.fly(field, v.mission, sim);
    flown.pose.position = field.clamp(flown.pose.position);
    v.velocity = (flown.pose.position - before[i]) / sim.tick_s;
    v.autopilot.pose = flown.pose;
  }
  const double end = now_s + sim.tick_s;
  // The broad phase, as in the simulator: only pairs closer than the crash distance or the
  // least separation so far can change anything, and they come in the all-pairs loop's order.
  TickMotion motion;
  for (std::size_t i = 0; i < vehicles_.size(); ++i) {
    if (vehicles_[i]->airborne) motion.add(i, before[i], vehicles_[i]->autopilot.pose.position);
  }
  std::vector<std::size_t> hit;
  for (const auto& [pair, d] :
       tick_close_pairs(sim.crash_rule, motion, sim.crash_distance_m, summary_.min_separation_m)) {
    if (d >= sim.crash_distance_m) continue;
    const Vehicle& a = *vehicles_[pair.first];
    const Vehicle& b = *vehicles_[pair.second];
    summary_.crash_events.push_back({end, a.mission.id, b.mission.id,
                                     (a.autopilot.pose.position + b.autopilot.pose.position) * 0.5,
                                     d});
    hit.push_back(pair.first);
    hit.push_back(pair.second);
  }
  for (const std::size_t i : hit) {
    Vehicle& v = *vehicles_[i];
    if (v.crashed) continue;
    v.crashed = true;
    v.airborne = false;
    ++summary_.crashed_vehicles;
  }
  for (auto& v : vehicles_) {
    if (!v->airborne) continue;
    const std::uint16_t seq = v->current_seq();
    if (v->autopilot.advance(scenario_.field, v->mission, sim) && v->mission.cooperative) {
      transmit_(v->sender.frame(MissionItemReached{seq}));
    }
    if (v->autopilot.finished(v->mission)) {
      v->airborne = false;
      ++summary_.completed;
    }
  }
  summary_.crashes = int(summary_.crash_events.size());
  summary_.duration_s = end;
}

bool SimulatedFleet::finished(double now_s) const {
  return now_s + 1e-9 >= config_.preset.sim.max_time_s ||
         std::none_of(vehicles_.begin(), vehicles_.end(),
                      [](const auto& v) { return v->airborne; });
}

FleetSummary SimulatedFleet::summary() const { return summary_; }

}  // namespace uavca::mavlink
