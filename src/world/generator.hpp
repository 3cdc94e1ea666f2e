#pragma once
// The thesis's scenario generator (4.1, SPEC 2): a random start, then waypoints each one leg
// from the previous in a random direction, a few tries to stay in the field. UAVs are drawn one
// after another from one stream, so the N-UAV scenario of a seed is the first N UAVs of any
// larger one (the nesting the thesis's "same scenario, different configuration" needs).
#include <cstdint>

#include "core/params.hpp"
#include "world/scenario.hpp"

namespace uavca {

struct GeneratorParams {
  double leg_m = 50.0;
  // Above leg_m, each leg's length is drawn uniformly from [leg_m, leg_max_m]: the large
  // airspaces' 500 m to 2 km legs. At or below it, every leg is leg_m and the draw is the
  // thesis's, unchanged.
  double leg_max_m = 0.0;
  int waypoints_per_uav = 4;
  int direction_tries = 7;
  // Starts and waypoints are kept this far inside the field: a UAV reaching a waypoint at the
  // edge needs about one turn radius (13 m) to come about without leaving the field.
  double edge_margin_m = 15.0;
  // A UAV does not enter the airspace inside another's protected zone (SPEC 2); 0 = bare draw.
  double min_start_separation_m = 30.0;
  // Draws of a start before the generator gives up and refuses: no room for one more start.
  int start_tries = 1000;
  // This share of the UAVs is non-cooperative, spread evenly through the draw order (with 0.5,
  // every second UAV), so that the N-UAV scenario stays the first N of a larger one and the
  // share holds exactly; the draw itself is unchanged.
  double noncooperative_fraction = 0.0;

  [[nodiscard]] static const ParamTable<GeneratorParams>& table();
};

[[nodiscard]] Scenario generate_scenario(const Field& field, const UavSpec& spec, int uav_count,
                                         std::uint64_t seed, const GeneratorParams& params);

}  // namespace uavca
