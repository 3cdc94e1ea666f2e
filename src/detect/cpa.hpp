#pragma once
// Closest point of approach between two constant-velocity tracks (thesis 2.1.2, Eq. 2.1-2.5;
// Krozel and Peters 1997; Park 2008). A pure function, tested from a table.
#include "core/vec2.hpp"

namespace uavca {

// Where a UAV is and how it moves, as another UAV's detector sees it.
struct Track {
  Vec2 position_m;
  Vec2 velocity_mps;
};

struct ClosestApproach {
  // Time of closest approach, tau = -(r.c)/(c.c) (Eq. 2.5); negative when the pair is
  // already diverging. Zero when the relative velocity is zero (the range never changes).
  double tau_s = 0.0;
  // Miss vector r_m = r + c tau (Eq. 2.4), from own to intruder at closest approach.
  Vec2 miss_m;
  double miss_distance_m = 0.0;
  double range_m = 0.0;  // current distance |r|
};

[[nodiscard]] ClosestApproach closest_approach(const Track& own, const Track& intruder);

}  // namespace uavca
