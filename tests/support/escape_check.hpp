#pragma once
// A brute-force oracle of whether an encounter can be escaped at all: some sequence of
// one-second moves the UAV can fly (straight, or turning either way at its full rate, as
// world/kinematics.hpp flies them) keeps it `clear_m` from every intruder flying straight on,
// sampled every 0.1 s, for `steps` seconds, inside the field. It shares nothing with the
// planners it judges.
#include <optional>
#include <span>

#include "detect/cpa.hpp"
#include "world/field.hpp"
#include "world/kinematics.hpp"
#include "world/uav.hpp"

namespace uavca::testing_support {

inline bool escapable(const Pose& start, const UavSpec& spec, std::span<const Track> intruders,
                      const Field& field, double clear_m, int steps) {
  const auto flown = [&](const Pose& from, double t0, double command) -> std::optional<Pose> {
    Pose p = from;
    for (int k = 1; k <= 10; ++k) {
      p = fly_tick(p, spec, command, 0.1).pose;
      for (const Track& t : intruders) {
        if (distance(p.position, t.position_m + t.velocity_mps * (t0 + 0.1 * k)) < clear_m) {
          return std::nullopt;
        }
      }
    }
    if (!field.contains(p.position)) return std::nullopt;
    return p;
  };
  const auto search = [&](const auto& self, const Pose& p, int step) -> bool {
    if (step == steps) return true;
    for (const int turn : {0, 1, -1}) {
      const auto next = flown(p, step, p.heading_rad + turn * spec.max_turn_rate_rad_s);
      if (next && self(self, *next, step + 1)) return true;
    }
    return false;
  };
  return search(search, start, 0);
}

}  // namespace uavca::testing_support
