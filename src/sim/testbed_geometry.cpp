#include "sim/testbed_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "core/angle.hpp"

namespace uavca {

namespace {

// The heading gap as the test bed compared it.
double gap(double a_deg, double b_deg, bool int_abs) {
  const double d = a_deg - b_deg;
  return int_abs ? double(std::abs(int(d))) : std::abs(d);
}

}  // namespace

Pose TestbedGeometry::step(const Pose& from, Vec2 destination, double step_m, double max_turn_deg,
                           const TestbedQuirks& quirks) const {
  const LatLon here = to_geodetic(from.position);
  const LatLon there = to_geodetic(destination);
  const double lat1 = deg_to_rad(here.lat_deg);
  const double lat2 = deg_to_rad(there.lat_deg);
  const double dlon = deg_to_rad(there.lon_deg - here.lon_deg);
  const double bearing = rad_to_deg(std::atan2(
      std::sin(dlon) * std::cos(lat2),
      std::cos(lat1) * std::sin(lat2) - std::sin(lat1) * std::cos(lat2) * std::cos(dlon)));

  // The plane's heading as the test bed keeps it, in (-180, 180].
  double actual = rad_to_deg(wrap_pi(from.heading_rad));
  const double other_way = bearing < 0.0 ? bearing + 360.0 : bearing - 360.0;
  const double diff1 = gap(actual, bearing, quirks.int_abs);
  const double diff2 = gap(actual, other_way, quirks.int_abs);
  if (diff1 < max_turn_deg || diff2 < max_turn_deg) {
    actual = bearing;
  } else {
    const double toward = diff1 < diff2 ? bearing : other_way;
    actual += toward > actual ? max_turn_deg : -max_turn_deg;
    if (actual > 180.0) actual -= 360.0;
    if (actual <= -180.0) actual += 360.0;
  }

  LatLon next;
  next.lat_deg = here.lat_deg +
                 step_m * std::cos(deg_to_rad(actual)) / CourseGeodesy::kMetresPerDegreeOfLatitude;
  const double half_step_sin2 = quirks.literal_step
                                    ? kLiteralHalfStepSin2
                                    : std::pow(std::sin(step_m / (2.0 * kEarthRadius_m)), 2);
  const double lat_next = deg_to_rad(next.lat_deg);
  double t = half_step_sin2 - std::pow(std::sin((lat_next - lat1) / 2.0), 2);
  t = t / (std::sin(kPi / 2.0 - lat1) * std::sin(kPi / 2.0 - lat_next));
  // Negative only when the literal step is shorter than the latitude's (a plane faster than
  // 11.176 m a step heading nearly north or south): there the test bed's square root is NaN.
  const double dlon_deg = 2.0 * rad_to_deg(std::asin(std::sqrt(std::max(0.0, t))));
  next.lon_deg = here.lon_deg + (actual > 0.0 ? dlon_deg : -dlon_deg);
  return {to_local(next), wrap_two_pi(deg_to_rad(actual))};
}

double TestbedGeometry::distance_m(Vec2 a, Vec2 b) const {
  const LatLon p = to_geodetic(a);
  const LatLon q = to_geodetic(b);
  const double lat1 = deg_to_rad(p.lat_deg);
  const double lat2 = deg_to_rad(q.lat_deg);
  const double h = std::pow(std::sin((lat2 - lat1) / 2.0), 2) +
                   std::cos(lat1) * std::cos(lat2) *
                       std::pow(std::sin(deg_to_rad(q.lon_deg - p.lon_deg) / 2.0), 2);
  return kEarthRadius_m * 2.0 * std::asin(std::sqrt(h));
}

}  // namespace uavca
