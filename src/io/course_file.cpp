#include "io/course_file.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/limits.hpp"
#include "core/params.hpp"
#include "io/geo_frame.hpp"
#include "io/scenario_json.hpp"
#include "world/course_geodesy.hpp"

namespace uavca {
namespace {

struct GeoPoint {
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  int line = 0;
};

struct Plane {
  std::vector<GeoPoint> points;  // start, then waypoints
};

class Reader {
 public:
  explicit Reader(std::string_view source) : source_(source) {}

  [[noreturn]] void fail(int line, const std::string& what) const {
    throw InputError(std::string(source_) + ":" + std::to_string(line) + ": " + what);
  }

  static std::vector<std::string_view> fields(std::string_view s) {
    std::vector<std::string_view> out;
    std::size_t i = 0;
    while (i < s.size()) {
      while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == '\r')) ++i;
      std::size_t j = i;
      while (j < s.size() && s[j] != ' ' && s[j] != '\t' && s[j] != '\r') ++j;
      if (j > i) out.push_back(s.substr(i, j - i));
      i = j;
    }
    return out;
  }

  double number(int line, std::string_view text, std::string_view what) const {
    double v = 0.0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v)) {
      fail(line, std::string(what) + " '" + std::string(text) + "' is not a number");
    }
    return v;
  }

 private:
  std::string_view source_;
};

// The numbers of a header line such as `#\tNorth-west corner: (32.606573, -85.490356)`.
std::vector<double> numbers_in(std::string_view s) {
  std::vector<double> out;
  std::size_t i = 0;
  while (i < s.size()) {
    const char c = s[i];
    if ((c >= '0' && c <= '9') ||
        ((c == '-' || c == '+') && i + 1 < s.size() && s[i + 1] >= '0' && s[i + 1] <= '9')) {
      double v = 0.0;
      const char* from = s.data() + i + (c == '+' ? 1 : 0);
      const auto [end, ec] = std::from_chars(from, s.data() + s.size(), v);
      if (ec == std::errc()) out.push_back(v);
      // A number out of a double's range is skipped whole: read again from each of its digits,
      // a long run of digits would cost its length squared (a megabyte, minutes).
      if (ec == std::errc() || ec == std::errc::result_out_of_range) {
        i = std::size_t(end - s.data());
        continue;
      }
    }
    ++i;
  }
  return out;
}

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return out;
}

}  // namespace

Course parse_course(std::string_view text, const WorldDefaults& defaults, std::string_view source) {
  const Reader reader(source);
  std::vector<Plane> planes;
  std::optional<GeoPoint> corner;
  std::optional<double> size_m;
  int line_no = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t eol = std::min(text.find('\n', pos), text.size());
    std::string_view line = text.substr(pos, eol - pos);
    pos = eol + 1;
    ++line_no;
    const std::size_t hash = line.find('#');
    if (hash != std::string_view::npos) {
      const std::string comment = lower(line.substr(hash + 1));
      const std::vector<double> values = numbers_in(comment);
      if (comment.find("north-west corner") != std::string::npos ||
          comment.find("northwest corner") != std::string::npos) {
        if (values.size() != 2)
          reader.fail(line_no, "the north-west corner needs a latitude and a longitude");
        // Off the earth, GeographicLib's frame turns every point into NaN.
        if (std::abs(values[0]) > 90.0 || std::abs(values[1]) > 180.0) {
          reader.fail(line_no, "the north-west corner is outside [-90, 90] x [-180, 180]");
        }
        corner = GeoPoint{values[0], values[1], line_no};
      } else if (comment.find("size") != std::string::npos && !values.empty()) {
        size_m = values.front();
      }
      line = line.substr(0, hash);
    }
    const auto f = Reader::fields(line);
    if (f.empty()) continue;
    if (f.size() != 4) {
      reader.fail(line_no, "expected 4 fields (planeID latitude longitude altitude), got " +
                               std::to_string(f.size()));
    }
    int id = -1;
    const auto [end, ec] = std::from_chars(f[0].data(), f[0].data() + f[0].size(), id);
    if (ec != std::errc() || end != f[0].data() + f[0].size() || id < 0) {
      reader.fail(line_no, "plane id '" + std::string(f[0]) + "' is not a whole number >= 0");
    }
    const GeoPoint p{reader.number(line_no, f[1], "latitude"),
                     reader.number(line_no, f[2], "longitude"), line_no};
    (void)reader.number(line_no, f[3], "altitude");
    if (std::abs(p.lat_deg) > 90.0) {
      reader.fail(line_no, "latitude " + std::string(f[1]) + " is outside [-90, 90]");
    }
    if (std::abs(p.lon_deg) > 180.0) {
      reader.fail(line_no, "longitude " + std::string(f[2]) + " is outside [-180, 180]");
    }
    if (std::size_t(id) > planes.size()) {
      reader.fail(line_no, "plane " + std::to_string(id) + " appears before plane " +
                               std::to_string(planes.size()) + " (plane ids go 0, 1, 2, ...)");
    }
    if (std::size_t(id) == planes.size()) planes.emplace_back();
    planes[std::size_t(id)].points.push_back(p);
  }
  if (planes.empty()) reader.fail(line_no, "no plane: a course needs at least one data line");
  for (std::size_t i = 0; i < planes.size(); ++i) {
    if (planes[i].points.size() < 2) {
      reader.fail(planes[i].points.front().line,
                  "plane " + std::to_string(i) + " has a start but no waypoint");
    }
  }
  if (size_m && !(*size_m > 0.0)) reader.fail(line_no, "the field size must be positive");
  check_limit(Limit::kUavs, double(planes.size()), std::string(source) + ": planes");

  Course course;
  if (!corner) {
    // The bounding box: northernmost latitude, westernmost longitude.
    corner = GeoPoint{-90.0, 180.0, 0};
    for (const auto& plane : planes) {
      for (const auto& p : plane.points) {
        corner->lat_deg = std::max(corner->lat_deg, p.lat_deg);
        corner->lon_deg = std::min(corner->lon_deg, p.lon_deg);
      }
    }
  }
  course.north_west_lat_deg = corner->lat_deg;
  course.north_west_lon_deg = corner->lon_deg;
  course.scenario.north_west = LatLon{corner->lat_deg, corner->lon_deg};
  const CourseGeodesy geodesy({corner->lat_deg, corner->lon_deg});
  std::vector<std::vector<Vec2>> local(planes.size());  // x east, y north of the corner
  double extent_m = 0.0;
  for (std::size_t i = 0; i < planes.size(); ++i) {
    for (const auto& p : planes[i].points) {
      const Vec2 q = geodesy.to_local({p.lat_deg, p.lon_deg});
      local[i].push_back(q);
      extent_m = std::max({extent_m, q.x, -q.y});
    }
  }
  // Without a header the field is the bounding box: its larger side, at least a cell.
  const double field_m = size_m ? *size_m : std::max(extent_m, defaults.cell_m);
  course.scenario.field = {field_m, defaults.cell_m};
  check_field_limits(course.scenario.field, std::string(source) + ": field");
  for (std::size_t i = 0; i < planes.size(); ++i) {
    UavMission m;
    m.id = std::to_string(i);
    m.spec = defaults.uav_spec();
    for (std::size_t k = 0; k < local[i].size(); ++k) {
      Vec2 p{local[i][k].x, field_m + local[i][k].y};
      if (p.x < -kCourseEdgeTolerance_m || p.y < -kCourseEdgeTolerance_m ||
          p.x > field_m + kCourseEdgeTolerance_m || p.y > field_m + kCourseEdgeTolerance_m) {
        char where[96];
        std::snprintf(where, sizeof where, "(%.1f, %.1f) m", p.x, p.y);
        reader.fail(planes[i].points[k].line,
                    std::string("point ") + where + " is outside the field (0 to " +
                        format_number(field_m) + " m from its south-west corner, " +
                        format_number(kCourseEdgeTolerance_m) + " m allowed beyond an edge)");
      }
      p = {std::clamp(p.x, 0.0, field_m), std::clamp(p.y, 0.0, field_m)};
      if (k == 0) {
        m.start = p;
      } else {
        m.waypoints.push_back(p);
      }
    }
    course.scenario.uavs.push_back(std::move(m));
  }
  return course;
}

std::string course_to_text(const Scenario& scenario, GeoOrigin south_west, double altitude_m) {
  const double size_m = scenario.field.size_m;
  const LatLon corner = GeoFrame(south_west).to_geodetic({0.0, size_m});
  // The reader's geodesy, from the north-west corner, which is local (0, size).
  const CourseGeodesy geodesy(corner);
  char size_text[32];
  const auto r = std::to_chars(size_text, size_text + sizeof size_text, size_m);
  std::string out = "# AU_UAV_ROS course, written by uavca\n";
  out += "#\tField size: " + std::string(size_text, r.ptr) + " m\n";
  char line[128];
  // Nine decimals of a degree are 0.1 mm: the file does not move a point.
  std::snprintf(line, sizeof line, "#\tNorth-west corner: (%.9f, %.9f)\n", corner.lat_deg,
                corner.lon_deg);
  out += line;
  out += "# planeID latitude longitude altitude: each plane's start, then its waypoints\n";
  for (std::size_t i = 0; i < scenario.uavs.size(); ++i) {
    const UavMission& m = scenario.uavs[i];
    out += "\n";
    const auto put = [&](Vec2 p) {
      const LatLon g = geodesy.to_geodetic(p - Vec2{0.0, size_m});
      std::snprintf(line, sizeof line, "%zu %.9f %.9f %g\n", i, g.lat_deg, g.lon_deg, altitude_m);
      out += line;
    };
    put(m.start);
    for (const Vec2 w : m.waypoints) put(w);
  }
  return out;
}

Scenario read_scenario_file(const std::filesystem::path& path, const WorldDefaults& defaults,
                            std::span<const std::string> given) {
  if (path.extension() == ".course") {
    return parse_course(read_text_file(path), defaults, path.string()).scenario;
  }
  return load_scenario(path, defaults, given);
}

}  // namespace uavca
