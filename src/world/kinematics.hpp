#pragma once
// Constant-speed, turn-rate-limited flight. Each tick the UAV turns toward its commanded
// heading at no more than its maximum rate and flies the resulting arc exactly, so speed is
// constant and the turn rate bound holds on every tick whatever the guidance asks.
#include "core/vec2.hpp"
#include "world/uav.hpp"

namespace uavca {

struct Pose {
  Vec2 position;
  double heading_rad = 0.0;
};

struct FlownTick {
  Pose pose;
  double turn_rate_rad_s = 0.0;  // the constant rate applied over the tick
};

[[nodiscard]] FlownTick fly_tick(const Pose& from, const UavSpec& spec,
                                 double commanded_heading_rad, double dt_s);

}  // namespace uavca
