#include "io/scenario_json.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "core/angle.hpp"
#include "core/error.hpp"
#include "core/limits.hpp"
#include "core/params.hpp"

namespace uavca {
namespace {

using nlohmann::json;

// Where in the document a value sits, for messages: "uavs[2] (id "c").waypoints[1]".
class Where {
 public:
  explicit Where(std::string source) : source_(std::move(source)) {}
  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    throw InputError(source_ + ": " + path + ": " + what);
  }

 private:
  std::string source_;
};

// JSON's grammar allows numbers no double can hold (1e999); the parser rejects them without
// saying where. Before parsing, such a number is swapped for this marker string, so that the
// reader can name the field and the UAV that held it.
// In the JSON text the marker is written escaped ("\u0000..."); parsed, it starts with a NUL,
// which no hand-written string holds.
constexpr std::string_view kNonFiniteJson = R"("\u0000uavca:non-finite")";
const std::string kNonFinite = std::string(1, '\0') + "uavca:non-finite";

std::string mark_non_finite_numbers(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  bool in_string = false;
  for (std::size_t i = 0; i < text.size();) {
    const char c = text[i];
    if (in_string) {
      out += c;
      if (c == '\\' && i + 1 < text.size())
        out += text[++i];
      else if (c == '"')
        in_string = false;
      ++i;
      continue;
    }
    if (c == '"') {
      in_string = true;
      out += c;
      ++i;
      continue;
    }
    if (c == '-' || (c >= '0' && c <= '9')) {
      std::size_t j = i + 1;
      while (j < text.size() &&
             std::string_view("0123456789+-.eE").find(text[j]) != std::string_view::npos)
        ++j;
      const std::string token(text.substr(i, j - i));
      if (std::isinf(std::strtod(token.c_str(), nullptr))) {
        out += kNonFiniteJson;
      } else {
        out += token;
      }
      i = j;
      continue;
    }
    out += c;
    ++i;
  }
  return out;
}

bool is_non_finite_marker(const json& v) {
  return v.is_string() && v.get_ref<const std::string&>() == kNonFinite;
}

std::string type_name(const json& v) {
  if (v.is_number()) return "a number";
  if (v.is_string()) return "a string";
  if (v.is_boolean()) return "a boolean";
  if (v.is_null()) return "null";
  if (v.is_array()) return "an array";
  return "an object";
}

void only_keys(const Where& where, const std::string& path, const json& object,
               std::initializer_list<std::string_view> allowed) {
  if (!object.is_object()) where.fail(path, "expected an object, got " + type_name(object));
  for (const auto& [key, value] : object.items()) {
    bool known = false;
    for (auto a : allowed) known = known || a == key;
    if (!known) {
      std::string list;
      for (auto a : allowed) list.append(list.empty() ? "" : ", ").append(a);
      where.fail(path.empty() ? key : path + "." + key, "unknown key (allowed: " + list + ")");
    }
  }
}

double number(const Where& where, const std::string& path, const json& v) {
  if (is_non_finite_marker(v)) where.fail(path, "not a finite number (too large for a double)");
  if (!v.is_number()) where.fail(path, "expected a number, got " + type_name(v));
  const double d = v.get<double>();
  if (!std::isfinite(d)) where.fail(path, "not a finite number");
  return d;
}

double positive(const Where& where, const std::string& path, const json& v) {
  const double d = number(where, path, v);
  if (d <= 0.0) where.fail(path, "must be positive, got " + format_number(d));
  return d;
}

Vec2 point(const Where& where, const std::string& path, const json& v, const Field& field) {
  if (!v.is_array() || v.size() != 2) where.fail(path, "expected [x, y] in metres");
  const Vec2 p{number(where, path + "[0]", v[0]), number(where, path + "[1]", v[1])};
  if (!field.contains(p)) {
    where.fail(path, "[" + format_number(p.x) + ", " + format_number(p.y) +
                         "] is outside the field (0 to " + format_number(field.size_m) + " m)");
  }
  return p;
}

}  // namespace

Scenario parse_scenario(std::string_view text, const WorldDefaults& defaults,
                        std::string_view source, std::span<const std::string> given) {
  json doc;
  try {
    const std::string marked = mark_non_finite_numbers(text);
    doc = json::parse(marked, nullptr, /*allow_exceptions=*/true, /*ignore_comments=*/false);
  } catch (const json::exception& e) {
    throw InputError(std::string(source) + ": not valid JSON: " + e.what());
  }
  return parse_scenario_document(doc, defaults, source, given);
}

Scenario parse_scenario_document(const nlohmann::json& doc, const WorldDefaults& defaults,
                                 std::string_view source, std::span<const std::string> given) {
  const auto file_states = [&](const json& block, const char* key, const char* param) {
    return block.contains(key) && std::find(given.begin(), given.end(), param) == given.end();
  };
  const Where where{std::string(source)};
  if (!doc.is_object()) where.fail("(top level)", "expected an object, got " + type_name(doc));
  only_keys(where, "", doc, {"field", "uav", "uavs"});

  Scenario scenario;
  scenario.field = {defaults.field_size_m, defaults.cell_m};
  if (doc.contains("field")) {
    const json& f = doc["field"];
    only_keys(where, "field", f, {"size_m", "cell_m"});
    if (file_states(f, "size_m", "field_size_m")) {
      scenario.field.size_m = positive(where, "field.size_m", f["size_m"]);
    }
    if (file_states(f, "cell_m", "cell_m")) {
      scenario.field.cell_m = positive(where, "field.cell_m", f["cell_m"]);
    }
  }
  if (scenario.field.cell_m > scenario.field.size_m) {
    where.fail("field.cell_m", "larger than the field");
  }
  check_field_limits(scenario.field, std::string(source) + ": field");

  UavSpec spec = defaults.uav_spec();
  if (doc.contains("uav")) {
    const json& u = doc["uav"];
    only_keys(where, "uav", u, {"speed_mps", "max_turn_rate_dps"});
    if (file_states(u, "speed_mps", "speed_mps")) {
      spec.speed_mps = positive(where, "uav.speed_mps", u["speed_mps"]);
    }
    if (file_states(u, "max_turn_rate_dps", "max_turn_rate_dps")) {
      spec.max_turn_rate_rad_s =
          deg_to_rad(positive(where, "uav.max_turn_rate_dps", u["max_turn_rate_dps"]));
    }
  }

  if (!doc.contains("uavs")) where.fail("uavs", "missing: a scenario needs at least one UAV");
  const json& uavs = doc["uavs"];
  if (!uavs.is_array()) where.fail("uavs", "expected an array, got " + type_name(uavs));
  if (uavs.empty()) where.fail("uavs", "empty: a scenario needs at least one UAV");
  check_limit(Limit::kUavs, double(uavs.size()), std::string(source) + ": uavs");

  std::set<std::string> ids;
  for (std::size_t i = 0; i < uavs.size(); ++i) {
    const json& u = uavs[i];
    std::string path = "uavs[" + std::to_string(i) + "]";
    if (u.is_object() && u.contains("id") && u["id"].is_string()) {
      path += " (id \"" + u["id"].get<std::string>() + "\")";
    }
    only_keys(where, path, u,
              {"id", "start", "heading_deg", "waypoints", "speed_mps", "max_turn_rate_dps",
               "cooperative"});
    UavMission m;
    m.spec = spec;
    if (!u.contains("id")) where.fail(path + ".id", "missing");
    if (!u["id"].is_string())
      where.fail(path + ".id", "expected a string, got " + type_name(u["id"]));
    m.id = u["id"].get<std::string>();
    if (m.id.empty()) where.fail(path + ".id", "empty");
    if (!ids.insert(m.id).second) where.fail(path + ".id", "duplicate id \"" + m.id + "\"");
    if (!u.contains("start")) where.fail(path + ".start", "missing");
    m.start = point(where, path + ".start", u["start"], scenario.field);
    if (u.contains("heading_deg")) {
      m.heading_rad =
          wrap_two_pi(deg_to_rad(number(where, path + ".heading_deg", u["heading_deg"])));
    }
    if (file_states(u, "speed_mps", "speed_mps")) {
      m.spec.speed_mps = positive(where, path + ".speed_mps", u["speed_mps"]);
    }
    if (file_states(u, "max_turn_rate_dps", "max_turn_rate_dps")) {
      m.spec.max_turn_rate_rad_s =
          deg_to_rad(positive(where, path + ".max_turn_rate_dps", u["max_turn_rate_dps"]));
    }
    if (u.contains("cooperative")) {
      if (!u["cooperative"].is_boolean()) {
        where.fail(path + ".cooperative",
                   "expected true or false, got " + type_name(u["cooperative"]));
      }
      m.cooperative = u["cooperative"].get<bool>();
    }
    if (!u.contains("waypoints")) where.fail(path + ".waypoints", "missing");
    const json& wps = u["waypoints"];
    if (!wps.is_array())
      where.fail(path + ".waypoints", "expected an array, got " + type_name(wps));
    if (wps.empty()) where.fail(path + ".waypoints", "empty: a mission needs a waypoint");
    for (std::size_t w = 0; w < wps.size(); ++w) {
      m.waypoints.push_back(
          point(where, path + ".waypoints[" + std::to_string(w) + "]", wps[w], scenario.field));
    }
    scenario.uavs.push_back(std::move(m));
  }
  return scenario;
}

std::string read_text_file(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw InputError("cannot read '" + path.string() + "': it is a folder");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot read '" + path.string() + "': no such file or no permission");
  std::ostringstream buf;
  buf << in.rdbuf();
  return buf.str();
}

Scenario load_scenario(const std::filesystem::path& path, const WorldDefaults& defaults,
                       std::span<const std::string> given) {
  return parse_scenario(read_text_file(path), defaults, path.string(), given);
}

std::string scenario_to_json(const Scenario& scenario) {
  json doc;
  doc["field"] = {{"size_m", scenario.field.size_m}, {"cell_m", scenario.field.cell_m}};
  const UavSpec common = scenario.uavs.empty() ? UavSpec{} : scenario.uavs.front().spec;
  // Millimetres are the precision of a generated point; rounding keeps files readable. Degrees
  // are rounded where radians cannot hold them exactly (22 deg/s is 21.999999999999996 back).
  const auto mm = [](double v) { return std::round(v * 1000.0) / 1000.0; };
  const auto deg = degrees_as_given;
  doc["uav"] = {{"speed_mps", common.speed_mps},
                {"max_turn_rate_dps", deg(common.max_turn_rate_rad_s)}};
  json uavs = json::array();
  for (const auto& m : scenario.uavs) {
    json u;
    u["id"] = m.id;
    u["start"] = {mm(m.start.x), mm(m.start.y)};
    if (m.heading_rad) u["heading_deg"] = deg(*m.heading_rad);
    if (m.spec.speed_mps != common.speed_mps) u["speed_mps"] = m.spec.speed_mps;
    if (m.spec.max_turn_rate_rad_s != common.max_turn_rate_rad_s) {
      u["max_turn_rate_dps"] = deg(m.spec.max_turn_rate_rad_s);
    }
    json wps = json::array();
    for (const Vec2 w : m.waypoints) wps.push_back({mm(w.x), mm(w.y)});
    u["waypoints"] = std::move(wps);
    if (!m.cooperative) u["cooperative"] = false;
    uavs.push_back(std::move(u));
  }
  doc["uavs"] = std::move(uavs);
  return doc.dump(2) + "\n";
}

}  // namespace uavca
