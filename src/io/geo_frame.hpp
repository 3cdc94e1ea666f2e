#pragma once
// Local metres (x east, y north) against latitude and longitude, through GeographicLib's
// LocalCartesian tangent plane at an origin. One frame serves every point of a file: building
// it costs the trigonometry of the origin, so it is made once, not per point.
#include <GeographicLib/LocalCartesian.hpp>

#include "core/lat_lon.hpp"
#include "core/vec2.hpp"

namespace uavca {

class GeoFrame {
 public:
  // `origin` is at local `origin_at_m`: (0, 0) unless the tangent point is not the field's
  // south-west corner (a course file's is its north-west corner, at (0, field size)).
  explicit GeoFrame(GeoOrigin origin, Vec2 origin_at_m = {})
      : frame_(origin.lat_deg, origin.lon_deg, 0.0), origin_at_m_(origin_at_m) {}

  [[nodiscard]] LatLon to_geodetic(Vec2 local_m) const {
    LatLon out;
    double h = 0.0;
    const Vec2 q = local_m - origin_at_m_;
    frame_.Reverse(q.x, q.y, 0.0, out.lat_deg, out.lon_deg, h);
    return out;
  }
  [[nodiscard]] Vec2 to_local(LatLon point) const {
    double x = 0.0, y = 0.0, z = 0.0;
    frame_.Forward(point.lat_deg, point.lon_deg, 0.0, x, y, z);
    return Vec2{x, y} + origin_at_m_;
  }

 private:
  GeographicLib::LocalCartesian frame_;
  Vec2 origin_at_m_;
};

// One point, for a caller with one point to convert.
[[nodiscard]] inline LatLon to_geodetic(GeoOrigin origin, Vec2 local_m) {
  return GeoFrame(origin).to_geodetic(local_m);
}
[[nodiscard]] inline Vec2 to_local(GeoOrigin origin, LatLon point) {
  return GeoFrame(origin).to_local(point);
}

}  // namespace uavca
