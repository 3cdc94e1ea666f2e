#pragma once
// Legs a mission cannot really fly: a waypoint within the acceptance radius of the point before
// it (its start, or the waypoint it follows) is reached the moment its leg begins. Such a
// mission "completes" in a tick and its deviation ratio, flown over a few straight metres, can
// be anything; the run is still flown as written (a ground station's missions often repeat the
// home position as their first item), and the user is told.
#include <string>
#include <vector>

#include "world/scenario.hpp"

namespace uavca {

struct ShortLeg {
  std::string uav;
  int waypoint = 0;  // 1-based, as a user counts them
  double length_m = 0.0;
};

[[nodiscard]] std::vector<ShortLeg> short_legs(const Scenario& scenario,
                                               double acceptance_radius_m);

// One line for the user, naming the first such leg and how many more there are; empty for none.
[[nodiscard]] std::string describe_short_legs(const std::vector<ShortLeg>& legs,
                                              double acceptance_radius_m);
// The same for a scenario's own short legs.
[[nodiscard]] std::string describe_short_legs(const Scenario& scenario, double acceptance_radius_m);

}  // namespace uavca
