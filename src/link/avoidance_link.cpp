#include "link/avoidance_link.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

#include "core/angle.hpp"
#include "link/mission_items.hpp"

namespace uavca::mavlink {
namespace {

constexpr std::uint8_t kGroundSystem = 255;     // a ground station's customary system id
constexpr std::uint8_t kGroundComponent = 190;  // MAV_COMP_ID_MISSIONPLANNER
constexpr double kDownloadRetryS = 5.0;

// Where a UAV flying the polyline from `from` through `points` at `speed_mps` is at every
// step up to `horizon_s`: a claimed path as the vehicle's uploaded waypoints promise it.
std::vector<Vec2> walk(Vec2 from, std::span<const Vec2> points, double speed_mps, double step_s,
                       double horizon_s) {
  std::vector<Vec2> out{from};
  const int steps = int(std::ceil(horizon_s / step_s - 1e-9));
  Vec2 at = from;
  std::size_t next = 0;
  for (int k = 0; k < steps && next < points.size(); ++k) {
    double budget = speed_mps * step_s;
    while (next < points.size()) {
      const double d = distance(at, points[next]);
      if (d > budget) {
        at = at + (points[next] - at) * (budget / d);
        break;
      }
      budget -= d;
      at = points[next++];
    }
    out.push_back(at);
  }
  return out;
}

// A mission with its waypoints in the link's local metres, projected once when it is learnt.
struct LocalMission {
  std::vector<MissionItemInt> items;
  std::vector<std::optional<Vec2>> waypoint_m;  // by item: where, for a waypoint (not item 0)

  void add(const MissionItemInt& item, std::optional<Vec2> at_m) {
    items.push_back(item);
    waypoint_m.push_back(at_m);
  }
  [[nodiscard]] std::size_t size() const { return items.size(); }
  // The first waypoint at or after item `from`; size() when there is none.
  [[nodiscard]] std::size_t next_waypoint(std::size_t from) const {
    while (from < size() && !waypoint_m[from]) ++from;
    return from;
  }
};

LocalMission localise(const std::vector<MissionItemInt>& items, const GeoFrame& frame) {
  LocalMission out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const bool waypoint = i > 0 && is_waypoint(items[i]);
    out.add(items[i], waypoint ? std::optional(local_of(items[i], frame)) : std::nullopt);
  }
  return out;
}

}  // namespace

struct AvoidanceLink::Vehicle {
  Vehicle(Sender& sender, std::uint8_t system, std::uint8_t component, Transmit transmit,
          TransferTiming timing, Planner p)
      : system_id(system),
        component_id(component),
        client(sender, system, component, std::move(transmit), timing),
        planner(std::move(p)) {}

  std::uint8_t system_id;
  std::uint8_t component_id;
  MissionClient client;
  Planner planner;
  AvoidanceState avoidance;
  std::optional<GlobalPositionInt> position;
  double position_s = -std::numeric_limits<double>::infinity();
  std::optional<std::vector<MissionItemInt>> downloaded;  // until the field's frame is known
  std::optional<LocalMission> original;
  double next_download_s = 0.0;
  std::uint16_t current_seq = 0;

  // What the vehicle flies: its own mission, or the avoidance path's `path_items` points (items
  // 1 to path_items) and then its own mission from item `resume_index` on.
  struct Flying {
    bool avoiding = false;
    LocalMission mission;
    std::size_t path_items = 0;
    std::size_t resume_index = 0;
  };
  Flying flying;
  std::optional<Flying> uploading;  // becomes `flying` when the vehicle accepts it
  std::uint16_t current_after_upload = 0;

  // The item of its own mission the vehicle is making for.
  [[nodiscard]] std::size_t original_index() const {
    if (!flying.avoiding) return current_seq;
    if (current_seq <= flying.path_items) return flying.resume_index;
    return flying.resume_index + (current_seq - flying.path_items - 1);
  }
};

struct AvoidanceLink::Traffic {
  AdsbVehicle report;
  double heard_s = 0.0;
};

AvoidanceLink::AvoidanceLink(LinkConfig config, PlannerFactory make_planner, Transmit transmit)
    : config_(std::move(config)),
      make_planner_(std::move(make_planner)),
      transmit_(std::move(transmit)),
      sender_(kGroundSystem, kGroundComponent),
      field_{config_.field_m, config_.cell_m},
      controller_(ControllerSettings{config_.preset.detect, config_.preset.sim.step_s,
                                     config_.preset.sim.acceptance_radius_m, 1, 0}) {
  if (config_.origin) frame_.emplace(*config_.origin);
}

AvoidanceLink::~AvoidanceLink() = default;

void AvoidanceLink::on_frame(const Frame& frame, double now_s) {
  if (const auto target = target_system_of(frame); target && *target != kGroundSystem) return;
  if (const auto hb = unpack<Heartbeat>(frame)) {
    // Other ground stations and companion computers are not vehicles to steer.
    if (hb->type == kMavTypeGcs || hb->autopilot == kMavAutopilotInvalid) return;
    auto& v = vehicles_[frame.system_id];
    if (!v) {
      v = std::make_unique<Vehicle>(sender_, frame.system_id, frame.component_id, transmit_,
                                    config_.timing, make_planner_());
      ++counters_.vehicles;
    }
    return;
  }
  if (const auto adsb = unpack<AdsbVehicle>(frame)) {
    if ((adsb->flags & kAdsbValidCoords) == 0 ||
        !plausible(from_deg_e7(adsb->lat), from_deg_e7(adsb->lon))) {
      ++counters_.implausible;
      return;
    }
    auto [it, added] = traffic_.try_emplace(adsb->icao_address);
    if (added) ++counters_.traffic;
    it->second = {*adsb, now_s};
    return;
  }
  const auto found = vehicles_.find(frame.system_id);
  if (found == vehicles_.end()) return;
  Vehicle& v = *found->second;
  if (const auto p = unpack<GlobalPositionInt>(frame)) {
    if (!plausible(from_deg_e7(p->lat), from_deg_e7(p->lon))) {
      ++counters_.implausible;
      return;
    }
    v.position = *p;
    v.position_s = now_s;
    if (!frame_) {
      // The field centred on the first position heard.
      const GeoFrame first(GeoOrigin{from_deg_e7(p->lat), from_deg_e7(p->lon)});
      const LatLon corner = first.to_geodetic({-config_.field_m / 2, -config_.field_m / 2});
      frame_.emplace(GeoOrigin{corner.lat_deg, corner.lon_deg});
    }
    return;
  }
  if (const auto c = unpack<MissionCurrent>(frame)) {
    v.current_seq = c->seq;
    return;
  }
  v.client.on_frame(frame, now_s);
}

void AvoidanceLink::on_time(double now_s) {
  for (auto& [id, vp] : vehicles_) {
    Vehicle& v = *vp;
    v.client.on_time(now_s);
    if (auto mission = v.client.take_downloaded()) v.downloaded = std::move(*mission);
    if (v.downloaded && frame_) {
      v.original = localise(*v.downloaded, *frame_);
      v.downloaded.reset();
    }
    if (!v.original && !v.downloaded && !v.client.busy() && now_s >= v.next_download_s) {
      v.client.download(now_s);
      v.next_download_s = now_s + kDownloadRetryS;
    }
    if (const auto accepted = v.client.take_upload_result()) {
      if (*accepted && v.uploading) {
        v.flying = std::move(*v.uploading);
        transmit_(
            sender_.frame(MissionSetCurrent{v.current_after_upload, v.system_id, v.component_id}));
        v.current_seq = v.current_after_upload;
      }
      v.uploading.reset();
    }
  }
  if (now_s + 1e-9 >= next_decision_s_) {
    decide(now_s);
    const double step = config_.preset.sim.step_s;
    next_decision_s_ = std::max(next_decision_s_ + step, now_s - step / 2);
  }
}

// The link as the controller's driver: a plan is uploaded as a mission, the end of avoidance
// puts the vehicle's own mission back.
class AvoidanceLink::Pilots final : public PilotDriver {
 public:
  Pilots(AvoidanceLink& link, const AirPicture& picture, std::span<Vehicle* const> owner,
         std::span<const std::size_t> goal, double now_s)
      : link_(link), picture_(picture), owner_(owner), goal_(goal), now_s_(now_s) {}

  // What a vehicle of ours promises: the waypoints it has uploaded, flown at the preset's speed.
  Intent claimed_path(std::size_t track) override {
    const Vehicle& v = *owner_[track];
    std::vector<Vec2> points;
    const LocalMission& m = v.flying.mission.size() == 0 ? *v.original : v.flying.mission;
    for (std::size_t i = v.current_seq; i < m.size(); ++i) {
      if (m.waypoint_m[i]) points.push_back(*m.waypoint_m[i]);
    }
    const double speed = link_.config_.preset.world.uav_spec().speed_mps;
    return {true,
            walk(picture_.tracks[track].position_m, points, speed, link_.config_.preset.sim.step_s,
                 link_.config_.preset.sim.intent_horizon_s),
            speed};
  }

  void cruise(const Pilot& pilot) override {
    Vehicle& v = *owner_[pilot.track];
    if (v.flying.avoiding && !v.client.busy()) link_.restore(v, now_s_);
  }

  bool may_plan(const Pilot& pilot) override {
    if (!link_.field_.contains(pilot.pose.position) || !link_.field_.contains(pilot.goal_m)) {
      ++link_.counters_.outside_field;
      return false;
    }
    return !owner_[pilot.track]->client.busy();  // else the last plan is still on its way
  }

  // The vehicle's claim changes only when it accepts the upload, after this step.
  bool apply(const Pilot& pilot, Decision& decision, double) override {
    const PlanResult& result = decision.plan;
    Vehicle& v = *owner_[pilot.track];
    ++link_.counters_.plans;
    if (result.status == PlanStatus::kKeepRoute) {
      if (v.flying.avoiding) link_.restore(v, now_s_);
    } else if (result.status != PlanStatus::kKeepPlan && !result.path_m.empty()) {
      link_.upload_avoidance(v, goal_[pilot.track], pilot.pose.position, result.path_m, now_s_);
    }
    return false;
  }

 private:
  AvoidanceLink& link_;
  const AirPicture& picture_;
  std::span<Vehicle* const> owner_;  // by track; null for traffic
  std::span<const std::size_t> goal_;
  double now_s_;
};

void AvoidanceLink::decide(double now_s) {
  if (!frame_) return;
  ++counters_.decisions;
  std::erase_if(traffic_,
                [&](const auto& t) { return now_s - t.second.heard_s > config_.stale_after_s; });

  // The picture: our vehicles that are flying a known mission, then the ADS-B traffic; an
  // identity is a system id, or an ADS-B address above 2^32.
  AirPicture picture;
  std::vector<Vehicle*> owner;  // null for traffic
  std::vector<double> heading;
  for (auto& [id, vp] : vehicles_) {
    Vehicle& v = *vp;
    if (!v.position || !v.original || now_s - v.position_s > config_.stale_after_s) continue;
    const GlobalPositionInt& p = *v.position;
    const Vec2 velocity{p.vy / 100.0, p.vx / 100.0};  // east, north
    picture.add({local({from_deg_e7(p.lat), from_deg_e7(p.lon)}), velocity}, id, true);
    owner.push_back(&v);
    heading.push_back(p.hdg != 0xFFFF ? deg_to_rad(p.hdg / 100.0)
                                      : std::atan2(velocity.x, velocity.y));
  }
  const std::size_t ours = picture.tracks.size();
  for (const auto& [icao, t] : traffic_) {
    const double h = deg_to_rad(t.report.heading / 100.0);
    const double speed = (t.report.flags & kAdsbValidVelocity) ? t.report.hor_velocity / 100.0 : 0;
    picture.add(
        {local({from_deg_e7(t.report.lat), from_deg_e7(t.report.lon)}), heading_unit(h) * speed},
        (std::uint64_t(1) << 32) | icao, false);
    owner.push_back(nullptr);
    heading.push_back(h);
  }
  picture.see(config_.preset.detect);

  // The pilots: ours with a waypoint still to make.
  const UavSpec spec = config_.preset.world.uav_spec();
  std::vector<std::size_t> goal(picture.tracks.size(), 0);
  std::vector<std::vector<Vec2>> later(ours);
  std::vector<Pilot> pilots;
  for (std::size_t a = 0; a < ours; ++a) {
    Vehicle& v = *owner[a];
    const LocalMission& mission = *v.original;
    goal[a] = mission.next_waypoint(v.original_index());
    if (goal[a] >= mission.size()) continue;  // its mission is flown
    for (std::size_t i = goal[a] + 1; i < mission.size(); ++i) {
      if (mission.waypoint_m[i]) later[a].push_back(*mission.waypoint_m[i]);
    }
    pilots.push_back({a,
                      &v.planner,
                      &v.avoidance,
                      {picture.tracks[a].position_m, heading[a]},
                      spec,
                      *mission.waypoint_m[goal[a]],
                      later[a]});
  }
  Pilots driver(*this, picture, owner, goal, now_s);
  controller_.decide(now_s, picture, pilots, field_, driver);
}

void AvoidanceLink::upload_avoidance(Vehicle& v, std::size_t goal, Vec2 own,
                                     const std::vector<Vec2>& path, double now_s) {
  const LocalMission& mission = *v.original;
  const double radius = config_.preset.sim.acceptance_radius_m;
  const Vec2 goal_m = *mission.waypoint_m[goal];
  // Points about a waypoint radius apart: closer ones would count as reached at once. A last
  // point at the goal is left to the mission, which goes on from the goal.
  std::vector<Vec2> rest(path.begin(), path.end());
  if (!rest.empty() && distance(rest.back(), goal_m) < radius) rest.pop_back();
  Vec2 last = own;
  std::vector<Vec2> points;
  for (std::size_t i = 0; i < rest.size(); ++i) {
    const double d = distance(rest[i], last);
    if (d < radius && !(i + 1 == rest.size() && d > 0.5)) continue;
    points.push_back(rest[i]);
    last = rest[i];
  }
  // A first point inside the waypoint radius would count as reached at once, and the vehicle
  // would turn back to its mission: it is moved out along its bearing (the plan is made again
  // at the next step anyway).
  if (!points.empty() && distance(points.front(), own) < 1.5 * radius) {
    const Vec2 d = points.front() - own;
    const double n = norm(d);
    if (n > 1e-6) points.front() = own + d * (1.5 * radius / n);
  }

  Vehicle::Flying next;
  next.avoiding = true;
  next.path_items = points.size();
  next.resume_index = goal;
  next.mission.add(mission.items[0], std::nullopt);
  for (const Vec2 q : points) {
    next.mission.add(waypoint_item(frame_->to_geodetic(q), mission.items[goal].z), q);
  }
  for (std::size_t i = goal; i < mission.size(); ++i) {
    next.mission.add(mission.items[i], mission.waypoint_m[i]);
  }
  v.client.upload(next.mission.items, now_s);
  v.uploading = std::move(next);
  v.current_after_upload = 1;
  ++counters_.avoidance_uploads;
}

void AvoidanceLink::restore(Vehicle& v, double now_s) {
  Vehicle::Flying next;
  next.mission = *v.original;
  const std::size_t resume = v.original_index();
  v.client.upload(next.mission.items, now_s);
  v.uploading = std::move(next);
  v.current_after_upload = std::uint16_t(std::min(resume, v.original->size() - 1));
  ++counters_.restores;
}

LinkCounters AvoidanceLink::counters() const {
  LinkCounters out = counters_;
  for (const auto& [id, v] : vehicles_) {
    out.uploads_accepted += v->client.counters().uploads_accepted;
    out.uploads_failed += v->client.counters().uploads_failed;
    out.resends += v->client.counters().resends;
  }
  return out;
}

bool AvoidanceLink::avoiding() const {
  return std::any_of(vehicles_.begin(), vehicles_.end(),
                     [](const auto& v) { return v.second->flying.avoiding; });
}

}  // namespace uavca::mavlink
