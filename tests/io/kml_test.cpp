// Google Earth's KML of a run: a time-stamped track per UAV and a placemark per crash.
#include "io/kml.hpp"

#include <gtest/gtest.h>

#include <string>

#include "core/error.hpp"
#include "support/auburn_origin.hpp"

namespace uavca {
namespace {

using testing_support::kAuburn;

constexpr const char* kTrace = R"({"format":"uavca-trace","version":1,"uavs":[
  {"id":"a","samples":{"t":[0,0.1,59.9999],"x":[100,100.5,101],"y":[250,250,250]}},
  {"id":"b<1>","samples":{"t":[0,0.1],"x":[400,399.5],"y":[250,250]}}],
  "metrics":{"crash_events":[{"time_s":61.5,"uav_a":"a","uav_b":"b<1>",
  "position_m":[250,250],"distance_m":3.0}]}})";

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t i = s.find(what); i != std::string::npos; i = s.find(what, i + 1)) ++n;
  return n;
}

TEST(Kml, ATrackPerUavWithItsTimesAndAPlacemarkPerCrash) {
  const std::string kml = trace_to_kml(kTrace, kAuburn, 100.0, "2026-01-01T00:00:00Z", "t.json");
  EXPECT_EQ(kml.rfind("<?xml", 0), 0u);
  EXPECT_EQ(count(kml, "<gx:Track>"), 2u);
  EXPECT_EQ(count(kml, "<when>"), 3u + 2u + 1u);
  EXPECT_EQ(count(kml, "<gx:coord>"), 5u);
  EXPECT_NE(kml.find("<when>2026-01-01T00:00:00.100Z</when>"), std::string::npos);
  EXPECT_NE(kml.find("<when>2026-01-01T00:01:00.000Z</when>"), std::string::npos);  // 59.9999
  EXPECT_NE(kml.find("<name>crash a / b&lt;1&gt;</name>"), std::string::npos);
  EXPECT_NE(kml.find("<when>2026-01-01T00:01:01.500Z</when>"), std::string::npos);
  const LatLon p = to_geodetic(kAuburn, {100.0, 250.0});
  char coord[96];
  std::snprintf(coord, sizeof coord, "<gx:coord>%.8f %.8f 100.00</gx:coord>", p.lon_deg, p.lat_deg);
  EXPECT_NE(kml.find(coord), std::string::npos) << coord;
  EXPECT_EQ(count(kml, "<Placemark>"), count(kml, "</Placemark>"));
  EXPECT_EQ(kml.substr(kml.size() - 7), "</kml>\n");
}

TEST(Kml, NotATraceOrABadStartIsAnInputError) {
  EXPECT_THROW((void)trace_to_kml("{}", kAuburn, 100, "2026-01-01T00:00:00Z", "x"), InputError);
  EXPECT_THROW((void)trace_to_kml("not json", kAuburn, 100, "2026-01-01T00:00:00Z", "x"),
               InputError);
  EXPECT_THROW((void)trace_to_kml(R"({"format":"uavca-trace","uavs":[{"id":"a"}]})", kAuburn, 100,
                                  "2026-01-01T00:00:00Z", "x"),
               InputError);
  EXPECT_THROW((void)trace_to_kml(kTrace, kAuburn, 100, "yesterday", "x"), InputError);
}

}  // namespace
}  // namespace uavca
