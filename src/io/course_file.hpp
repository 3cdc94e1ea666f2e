#pragma once
// The course files of Auburn's AU_UAV_ROS test bed, in which the thesis's missions were flown
// (thesis ch. 3). Text lines; `#` starts a comment; blank lines are ignored; a data line is
// `planeID latitude longitude altitude` (whitespace-separated; degrees, metres). The first line
// of a plane is its start, its later lines, in order, its waypoints. Plane ids are 0, 1, 2, ...,
// each first seen after the one before it.
//
// The field: the comment header's north-west corner (`#\tNorth-west corner: (32.606573,
// -85.490356)`) and field size (a comment line naming the field's size, `... size ...: 500`, in
// metres) when the file has them; without them, the bounding box of the file's points (its
// northernmost latitude and westernmost longitude, and the larger of its two sides). Geodetic
// to local metres in the files' own geodesy, the test bed's generator's arithmetic from the
// north-west corner (world/course_geodesy.hpp): x east, y north, the field's south-west corner at
// (0, 0). The field is a closed square: a point on an edge is inside, and one up to
// kCourseEdgeTolerance_m beyond an edge is moved onto it. Altitudes are read and checked but
// not used: uavca flies at one altitude. Speeds and turn rates are the preset's.
#include <filesystem>
#include <span>
#include <string>
#include <string_view>

#include "io/geo_frame.hpp"
#include "sim/sim_params.hpp"
#include "world/scenario.hpp"

namespace uavca {

// How far beyond the field's edge a course's point may lie and still be read (moved onto the
// edge). In the files' own geodesy the test bed's points lie within 0.06 m of the field (the
// files round to a millionth of a degree); a course written through another geodesy, such as
// WGS84 (GIS tools, and uavca before it read the generator's arithmetic), lands up to 0.27 % of
// the distance from the corner away (latitude: 111,200 m a degree against WGS84's 110,897 at
// Auburn), 2.7 m across a 1000 m field. 3 m holds those, and moves a waypoint by less than a
// quarter of the 12 m within which the test bed counts it reached. Farther out is a mistake.
inline constexpr double kCourseEdgeTolerance_m = 3.0;

struct Course {
  Scenario scenario;
  // The geodetic origin of the local frame, for writing positions back as latitude and
  // longitude.
  double north_west_lat_deg = 0.0;
  double north_west_lon_deg = 0.0;
};

// `source` names the input in messages; a malformed line is an InputError naming its number.
[[nodiscard]] Course parse_course(std::string_view text, const WorldDefaults& defaults,
                                  std::string_view source);

// A scenario as a course file, for the test bed or for a study over a folder of courses: a
// header naming the field's size and north-west corner, then each plane's start and waypoints,
// plane by plane. `south_west` is where the field's (0, 0) is on the earth. The format numbers
// its planes, so the scenario's ids become 0, 1, 2, ... in its order; `altitude_m` is every
// line's altitude. Read back, the points come to within a millimetre of where they were.
[[nodiscard]] std::string course_to_text(const Scenario& scenario, GeoOrigin south_west,
                                         double altitude_m);

// A scenario file of either kind, by its extension: `.course`, the test bed's course file;
// anything else, the JSON scenario (io/scenario_json.hpp).
// `given`: as parse_scenario's (a course file states no speed or turn rate).
[[nodiscard]] Scenario read_scenario_file(const std::filesystem::path& path,
                                          const WorldDefaults& defaults,
                                          std::span<const std::string> given = {});

}  // namespace uavca
