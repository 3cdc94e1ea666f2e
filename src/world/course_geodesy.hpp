#pragma once
// The course files' own geodesy: the arithmetic with which AU_UAV_ROS's course generator
// (holtjma/AU-UAV-ROS, ExtraTools/generator.cpp) turned metres from the field's north-west
// corner into latitude and longitude. Latitude is flat, 111,200 m a degree (its standardDefs.h
// "1 degree latitude ~= 111.2 km"); longitude is the distance along the point's own parallel on
// a sphere of 6,371,000 m, by the law of haversines: dlon = 2 asin(sin(m / 2R) / cos(lat)).
// Read back by any other geodesy the generator's points move: through GeographicLib's WGS84
// ellipsoid a 1000 m field's east edge lies 2.09 m beyond 1000 m and its south edge 2.72 m
// short of it. Read by this one, they come back to the whole metres they were drawn at, within
// the files' rounding to a millionth of a degree (at most 0.06 m).
#include <cmath>

#include "core/angle.hpp"
#include "core/lat_lon.hpp"
#include "core/vec2.hpp"

namespace uavca {

class CourseGeodesy {
 public:
  static constexpr double kMetresPerDegreeOfLatitude = 111200.0;
  static constexpr double kEarthRadius_m = 6371000.0;

  explicit CourseGeodesy(LatLon north_west) : corner_(north_west) {}

  // Metres east (x) and north (y) of the north-west corner: inside the field y is negative.
  [[nodiscard]] Vec2 to_local(LatLon p) const {
    const double y = (p.lat_deg - corner_.lat_deg) * kMetresPerDegreeOfLatitude;
    const double half_dlon = 0.5 * deg_to_rad(p.lon_deg - corner_.lon_deg);
    const double x =
        2.0 * kEarthRadius_m * std::asin(std::sin(half_dlon) * std::cos(deg_to_rad(p.lat_deg)));
    return {x, y};
  }

  [[nodiscard]] LatLon to_geodetic(Vec2 local_m) const {
    LatLon p;
    p.lat_deg = corner_.lat_deg + local_m.y / kMetresPerDegreeOfLatitude;
    const double s = std::sin(local_m.x / (2.0 * kEarthRadius_m)) / std::cos(deg_to_rad(p.lat_deg));
    p.lon_deg = corner_.lon_deg + 2.0 * rad_to_deg(std::asin(s));
    return p;
  }

 private:
  LatLon corner_;
};

}  // namespace uavca
