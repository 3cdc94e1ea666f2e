#pragma once
// A geodetic origin at Auburn, Alabama, where the AU_UAV_ROS test bed flew.
#include "io/geo_frame.hpp"

namespace uavca::testing_support {

inline constexpr GeoOrigin kAuburn{32.6, -85.49};

}  // namespace uavca::testing_support
