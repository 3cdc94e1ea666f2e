#pragma once
// The architecture of the thesis's Fig. 3.4 against live vehicles: the link hears each
// vehicle's HEARTBEAT and GLOBAL_POSITION_INT (and ADSB_VEHICLE reports of traffic that is not
// ours), learns its mission by downloading it, and every decision step runs the detector and the
// chosen planner through the simulator's own decide phase (sim/avoidance_controller.hpp). A
// vehicle that must avoid gets its avoidance path uploaded as a mission (the path's points, then
// the rest of its own mission), is sent to the path's first point, and gets its original mission
// back, resumed at the waypoint it was making for, when the avoidance is over.
//
// No sockets and no clock of its own: it is fed frames and the time, and hands frames to
// `transmit`, so tests and `uavca link` drive the same code.
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "detect/conflict_detector.hpp"
#include "io/geo_frame.hpp"
#include "link/mission_protocol.hpp"
#include "plan/planner.hpp"
#include "sim/avoidance_controller.hpp"
#include "sim/preset.hpp"
#include "world/field.hpp"

namespace uavca::mavlink {

struct LinkConfig {
  Preset preset;  // detection, the decision step, the UAVs' speed and turn rate, waypoint radius
  // The field's south-west corner; without one, the field is centred on the first position
  // heard.
  std::optional<GeoOrigin> origin;
  double field_m = 2000.0;
  double cell_m = 5.0;
  TransferTiming timing;
  double stale_after_s = 3.0;  // a vehicle or ADS-B report older than this is gone
};

struct LinkCounters {
  int vehicles = 0;            // ours: heartbeat, position and a mission
  int traffic = 0;             // ADS-B intruders heard
  std::int64_t decisions = 0;  // decision steps run
  std::int64_t plans = 0;      // planner calls
  int avoidance_uploads = 0;   // avoidance missions sent
  int restores = 0;            // original missions put back
  int uploads_accepted = 0;
  int uploads_failed = 0;
  int resends = 0;
  int outside_field = 0;  // decisions skipped for a vehicle or its goal outside the field
  int implausible = 0;    // positions off the earth, dropped
};

class AvoidanceLink {
 public:
  AvoidanceLink(LinkConfig config, PlannerFactory make_planner, Transmit transmit);
  ~AvoidanceLink();

  void on_frame(const Frame& frame, double now_s);
  // Retries and timeouts, and the decision step when one is due.
  void on_time(double now_s);

  [[nodiscard]] LinkCounters counters() const;
  // Whether any vehicle is flying an avoidance mission now.
  [[nodiscard]] bool avoiding() const;

 private:
  struct Vehicle;
  struct Traffic;
  class Pilots;
  void decide(double now_s);
  // `goal`: the item of the vehicle's mission the path leads to; `own`: where the vehicle is.
  void upload_avoidance(Vehicle& v, std::size_t goal, Vec2 own, const std::vector<Vec2>& path,
                        double now_s);
  void restore(Vehicle& v, double now_s);
  [[nodiscard]] Vec2 local(LatLon p) const { return frame_->to_local(p); }

  LinkConfig config_;
  PlannerFactory make_planner_;
  Transmit transmit_;
  Sender sender_;
  Field field_;
  AvoidanceController controller_;
  std::optional<GeoFrame> frame_;
  std::map<std::uint8_t, std::unique_ptr<Vehicle>> vehicles_;  // by system id: priority order
  std::map<std::uint32_t, Traffic> traffic_;                   // by ICAO address
  double next_decision_s_ = 0.0;
  LinkCounters counters_;
};

}  // namespace uavca::mavlink
