#pragma once
// A scenario: the field and every UAV's mission. Written by hand or by the thesis generator.
#include <optional>
#include <vector>

#include "core/lat_lon.hpp"
#include "world/field.hpp"
#include "world/uav.hpp"

namespace uavca {

struct Scenario {
  Field field;
  std::vector<UavMission> uavs;
  // Where the field's north-west corner lies on the earth, when the scenario says (a course
  // file's header): the test bed's geometry (sim/testbed_geometry.hpp) flies there.
  std::optional<LatLon> north_west = std::nullopt;
};

}  // namespace uavca
