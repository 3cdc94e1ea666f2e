#pragma once
// A place on the earth, in degrees.
namespace uavca {

struct LatLon {
  double lat_deg = 0.0;
  double lon_deg = 0.0;
};

// Where a local frame's (0, 0) is on the earth.
struct GeoOrigin {
  double lat_deg = 0.0;
  double lon_deg = 0.0;
};

}  // namespace uavca
