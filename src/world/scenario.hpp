#pragma once
// A scenario: the field and every UAV's mission. Written by hand or by the thesis generator.
#include <vector>

#include "world/field.hpp"
#include "world/uav.hpp"

namespace uavca {

struct Scenario {
  Field field;
  std::vector<UavMission> uavs;
};

}  // namespace uavca
