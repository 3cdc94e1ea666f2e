#include "world/generator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/angle.hpp"
#include "core/error.hpp"
#include "core/limits.hpp"
#include "core/rng.hpp"

namespace uavca {

const ParamTable<GeneratorParams>& GeneratorParams::table() {
  static const auto t = [] {
    ParamTable<GeneratorParams> p;
    p.real("leg_m", &GeneratorParams::leg_m, "m", 1, 1e5, "distance from a waypoint to the next")
        .real("leg_max_m", &GeneratorParams::leg_max_m, "m", 0, 1e6,
              "above leg_m, each leg is drawn uniformly from [leg_m, leg_max_m]")
        .integer("waypoints_per_uav", &GeneratorParams::waypoints_per_uav, "", 1, 1000,
                 "waypoints in each generated mission")
        .integer("direction_tries", &GeneratorParams::direction_tries, "", 1, 1000,
                 "random directions tried to keep a waypoint in the field, then toward the centre")
        .real("edge_margin_m", &GeneratorParams::edge_margin_m, "m", 0, 1e5,
              "starts and waypoints are drawn at least this far inside the field")
        .real("min_start_separation_m", &GeneratorParams::min_start_separation_m, "m", 0, 1e5,
              "minimum distance between generated starts (0 = the bare draw)")
        .integer("start_tries", &GeneratorParams::start_tries, "", 1, 1000000,
                 "draws of a start before the generator refuses: no room for it")
        .real("noncooperative_fraction", &GeneratorParams::noncooperative_fraction, "", 0, 1,
              "share of the UAVs that never avoid and share no intent, spread evenly");
    return p;
  }();
  return t;
}

namespace {

// Points are kept to the millimetre, so that a scenario written to a file and read back is the
// scenario that was generated, bit for bit.
Vec2 to_mm(Vec2 p) {
  return {std::round(p.x * 1000.0) / 1000.0, std::round(p.y * 1000.0) / 1000.0};
}

bool inside(Vec2 p, double lo, double hi) {
  return p.x >= lo && p.y >= lo && p.x <= hi && p.y <= hi;
}

std::string metres(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g m", v);
  return buf;
}

// The corner of the square [lo, hi]^2 farthest from p: at least half the square's diagonal
// away, so a leg no longer than that fits toward it from anywhere.
Vec2 farthest_corner(Vec2 p, double lo, double hi) {
  const double mid = 0.5 * (lo + hi);
  return {p.x < mid ? hi : lo, p.y < mid ? hi : lo};
}

}  // namespace

Scenario generate_scenario(const Field& field, const UavSpec& spec, int uav_count,
                           std::uint64_t seed, const GeneratorParams& params) {
  check_limit(Limit::kUavs, double(uav_count), "UAVs to generate");
  check_field_limits(field, "the field");
  Rng rng(seed);
  Scenario scenario{field, {}};
  // A margin wider than half the field would leave nowhere to draw; shrink it.
  const double margin = std::min(params.edge_margin_m, 0.25 * field.size_m);
  const double lo = margin;
  const double hi = field.size_m - margin;
  const Vec2 centre{0.5 * field.size_m, 0.5 * field.size_m};
  // What the generator promises (every leg at least leg_m, starts min_start_separation_m
  // apart, a scenario simulate accepts) it keeps, or it refuses with the reason.
  if (field.cell_m > field.size_m) {
    throw InputError("a " + metres(field.size_m) + " field is smaller than one grid cell (cell_m " +
                     metres(field.cell_m) + "); enlarge the field or lower cell_m");
  }
  const double longest_fitting_leg_m = (hi - lo) / std::sqrt(2.0);
  if (params.leg_m > longest_fitting_leg_m) {
    throw InputError("legs of " + metres(params.leg_m) + " do not fit in a " +
                     metres(field.size_m) + " field: from its centre no leg longer than " +
                     metres(std::floor(longest_fitting_leg_m)) + " stays " + metres(margin) +
                     " inside the edge; lower leg_m or enlarge the field");
  }

  // Starts bucketed by the separation distance, so that the separation check looks at the
  // 3 x 3 neighbouring buckets instead of every earlier UAV.
  const double bucket_m = std::max(params.min_start_separation_m, 1.0);
  const int buckets = int(std::ceil(field.size_m / bucket_m)) + 1;
  std::vector<std::vector<Vec2>> starts(std::size_t(buckets) * std::size_t(buckets));
  const auto bucket_of = [&](double v) { return std::clamp(int(v / bucket_m), 0, buckets - 1); };
  const auto clear_of_others = [&](Vec2 p) {
    const int bx = bucket_of(p.x), by = bucket_of(p.y);
    for (int x = std::max(bx - 1, 0); x <= std::min(bx + 1, buckets - 1); ++x) {
      for (int y = std::max(by - 1, 0); y <= std::min(by + 1, buckets - 1); ++y) {
        for (const Vec2 q : starts[std::size_t(x) * std::size_t(buckets) + std::size_t(y)]) {
          if (distance(p, q) < params.min_start_separation_m) return false;
        }
      }
    }
    return true;
  };

  for (int n = 0; n < uav_count; ++n) {
    UavMission uav;
    uav.id = "u";
    uav.id += std::to_string(n);
    uav.spec = spec;
    bool placed = false;
    for (int attempt = 0; attempt < params.start_tries && !placed; ++attempt) {
      uav.start = to_mm({rng.uniform(lo, hi), rng.uniform(lo, hi)});
      placed = clear_of_others(uav.start);
    }
    if (!placed) {
      throw InputError("cannot place " + std::to_string(uav_count) + " starts " +
                       metres(params.min_start_separation_m) + " apart in a " +
                       metres(field.size_m) + " field (start " + std::to_string(n + 1) +
                       " found no room in " + std::to_string(params.start_tries) +
                       " draws); lower min_start_separation_m or enlarge the field");
    }
    starts[std::size_t(bucket_of(uav.start.x)) * std::size_t(buckets) +
           std::size_t(bucket_of(uav.start.y))]
        .push_back(uav.start);
    Vec2 from = uav.start;
    for (int w = 0; w < params.waypoints_per_uav; ++w) {
      const double leg = params.leg_max_m > params.leg_m
                             ? rng.uniform(params.leg_m, params.leg_max_m)
                             : params.leg_m;
      Vec2 next = from;
      bool found = false;
      for (int t = 0; t < params.direction_tries && !found; ++t) {
        next = to_mm(from + heading_unit(rng.uniform(0.0, 2.0 * kPi)) * leg);
        found = inside(next, lo, hi);
      }
      if (!found) {
        // Every random direction left the field: head for the centre, which always stays in,
        // or, nearer the centre than a leg, for the farthest corner, at least a leg_m away.
        const Vec2 to_centre = centre - from;
        const double d = norm(to_centre);
        if (d > leg) {
          next = to_mm(from + to_centre * (leg / d));
        } else {
          const Vec2 to_corner = farthest_corner(from, lo, hi) - from;
          const double c = norm(to_corner);
          next = to_mm(from + to_corner * (std::min(leg, c) / c));
        }
      }
      uav.waypoints.push_back(next);
      from = next;
    }
    const double f = params.noncooperative_fraction;
    uav.cooperative = std::floor(double(n + 1) * f) == std::floor(double(n) * f);
    scenario.uavs.push_back(std::move(uav));
  }
  return scenario;
}

}  // namespace uavca
