#pragma once
// AU_UAV_ROS's world as its own code computes it (holtjma/AU-UAV-ROS, the version that wrote
// its published score sheets): planes that move in latitude and longitude, and one distance,
// the haversine on a sphere of 6,371,000 m, for conflicts, collisions and waypoints alike.
// uavca keeps positions in local metres; the test bed's geometry reads them through the course
// files' own geodesy (world/course_geodesy.hpp), which maps them to the latitudes and
// longitudes the test bed would hold, and back.
#include "core/lat_lon.hpp"
#include "world/course_geodesy.hpp"
#include "world/kinematics.hpp"

namespace uavca {

// The test bed's north-west corner (its courses' header): where a scenario that does not say
// where it lies is flown in this geometry.
inline constexpr LatLon kTestbedNorthWest{32.606573, -85.490356};
// Every plane of the test bed flies at 25 mph (SimulatedPlane.cpp: "always the same").
inline constexpr double kTestbedSpeed_mps = 11.176;

// How bug for bug the plane's update is.
struct TestbedQuirks {
  // The test bed's build (gcc 4.4 on i686) took `abs()` of a double as C's int abs(int): the
  // heading gap is truncated to whole degrees before it is compared with the 22.5 degree limit,
  // so a gap in [22.5, 23) snaps onto the bearing instead of turning by 22.5. One of the 24
  // published sheets (final_32_500m_2: 123 conflicts, 122 with a true fabs) depends on it.
  bool int_abs = true;
  // The longitude step's sin^2(d / 2R) is hard-coded for d = 11.176 m, the test bed's speed
  // ("always the same"): at any other speed a plane's longitude steps as at 11.176 m while its
  // latitude steps at its own speed. Off: computed from the plane's own step.
  bool literal_step = true;
};

class TestbedGeometry {
 public:
  static constexpr double kEarthRadius_m = 6371000.0;
  // sin^2(11.176 / (2 * 6371000)), as SimulatedPlane.cpp writes it.
  static constexpr double kLiteralHalfStepSin2 = 7.69303281e-13;

  // `north_west` is where local (0, field_m) lies.
  TestbedGeometry(LatLon north_west, double field_m)
      : geodesy_(north_west), north_west_at_m_{0.0, field_m} {}

  // One update of the test bed's simulated plane (SimulatedPlane::fillTelemetryUpdate): the
  // great-circle initial bearing to `destination`; the heading turns by max_turn_deg toward it
  // (the test bed's MAXIMUM_TURNING_ANGLE, 22.5), or onto it once the gap is under that; the
  // latitude moves step_m * cos(heading) / 111,200
  // degrees; the longitude by the law of haversines, so that the step's haversine length is
  // step_m, east or west by the sign of the heading in (-180, 180].
  [[nodiscard]] Pose step(const Pose& from, Vec2 destination, double step_m, double max_turn_deg,
                          const TestbedQuirks& quirks) const;

  // The evaluator's distanceBetween: the haversine distance on the 6,371,000 m sphere.
  [[nodiscard]] double distance_m(Vec2 a, Vec2 b) const;

  [[nodiscard]] LatLon to_geodetic(Vec2 local_m) const {
    return geodesy_.to_geodetic(local_m - north_west_at_m_);
  }
  [[nodiscard]] Vec2 to_local(LatLon p) const { return geodesy_.to_local(p) + north_west_at_m_; }

 private:
  CourseGeodesy geodesy_;
  Vec2 north_west_at_m_;
};

}  // namespace uavca
