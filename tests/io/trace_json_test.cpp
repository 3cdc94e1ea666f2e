// The trace file: format "uavca-trace", a column of samples per UAV, plans and metrics.
#include "io/trace_json.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <tuple>

#include "core/angle.hpp"
#include "planners/registry.hpp"
#include "sim/simulator.hpp"
#include "world/generator.hpp"

namespace uavca {
namespace {

TEST(TraceToJson, DocumentedColumnsPerUav) {
  Scenario s{{500.0, 5.0}, {}};
  for (const auto& [id, start, wp] : std::vector<std::tuple<std::string, Vec2, Vec2>>{
           {"a", {100, 250}, {400, 250}}, {"b", {400, 250}, {100, 250}}}) {
    UavMission m;
    m.id = id;
    m.start = start;
    m.waypoints = {wp};
    s.uavs.push_back(m);
  }
  const Preset preset;
  const RunOutput out = simulate(s, preset, find_planner("astar-conservative")->configure({}),
                                 {"astar-conservative", true});
  ASSERT_TRUE(out.trace.has_value());
  const auto doc = nlohmann::json::parse(trace_to_json(s, preset, out.metrics, *out.trace));
  EXPECT_EQ(doc["format"], "uavca-trace");
  EXPECT_EQ(doc["version"], kTraceFormatVersion);
  EXPECT_EQ(doc["planner"], "astar-conservative");
  EXPECT_EQ(doc["preset"], "thesis");
  EXPECT_EQ(doc["tick_s"], 0.1);
  EXPECT_EQ(doc["field"]["size_m"], 500.0);
  EXPECT_EQ(doc["params"]["lookahead_s"], "35");
  ASSERT_EQ(doc["uavs"].size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const auto& u = doc["uavs"][i];
    EXPECT_EQ(u["id"], s.uavs[i].id);
    const auto& samples = u["samples"];
    const std::size_t n = out.trace->samples[i].size();
    ASSERT_GT(n, 10u);
    for (const char* col : {"t", "x", "y", "heading_deg", "phase"}) {
      ASSERT_TRUE(samples.contains(col)) << col;
      EXPECT_EQ(samples[col].size(), n) << col;
    }
    EXPECT_EQ(samples["t"][0], 0.0);
    EXPECT_EQ(samples["x"][0], s.uavs[i].start.x);
    EXPECT_EQ(samples["phase"][0], "cruise");
    EXPECT_EQ(samples["phase"][n - 1], "done");
    EXPECT_NEAR(samples["t"][1].get<double>(), 0.1, 1e-9);
  }
  EXPECT_EQ(doc["uavs"][0]["samples"]["heading_deg"][0], 90.0);  // degrees, clockwise
  EXPECT_FALSE(doc["plans"].empty());  // the head-on encounter was planned around
  EXPECT_TRUE(doc["plans"][0].contains("path"));
  EXPECT_EQ(doc["metrics"]["crashes"], out.metrics.crashes);
  bool avoiding = false;
  for (const auto& p : doc["uavs"][0]["samples"]["phase"]) avoiding = avoiding || p == "avoiding";
  EXPECT_TRUE(avoiding);
  // The conflict metric step by step, as the simulator counted it.
  ASSERT_FALSE(doc["conflicts"].empty());
  long long pairs = 0;
  double last = -1.0;
  for (const auto& c : doc["conflicts"]) {
    EXPECT_GT(c[0].get<double>(), last);
    last = c[0].get<double>();
    EXPECT_GT(c[1].get<int>(), 0);
    pairs += c[1].get<int>();
  }
  EXPECT_EQ(pairs, out.metrics.conflicts);
}

// A trace of samples only: each UAV's (time, x, y) in order.
Trace samples_only(const std::vector<std::vector<std::tuple<double, double, double>>>& uavs) {
  Trace trace;
  for (const auto& samples : uavs) {
    auto& out = trace.samples.emplace_back();
    for (const auto& [t, x, y] : samples) out.push_back({t, {x, y}, 0.0, UavPhase::kCruise});
  }
  return trace;
}

TEST(ClosestSampledApproach, Table) {
  // u0 flies east along y = 0; u1 comes down to 3 m above it at tick 2; u2 is 3 m from u0 at
  // tick 1 (and from u1 then). Three pairs at 3 m: the first pair in scenario order wins, even
  // over an earlier tick, as the report's figure always chose.
  const Trace tie = samples_only({{{0.0, 0, 0}, {0.1, 1, 0}, {0.2, 2, 0}},
                                  {{0.0, 0, 10}, {0.1, 1, 6}, {0.2, 2, 3}},
                                  {{0.0, 50, 50}, {0.1, 1, 3}}});
  const auto ca = closest_sampled_approach(tie);
  ASSERT_TRUE(ca.has_value());
  EXPECT_EQ(ca->uav_a, 0u);
  EXPECT_EQ(ca->uav_b, 1u);
  EXPECT_EQ(ca->distance_m, 3.0);
  EXPECT_EQ(ca->time_s, 2 * 0.1);
  EXPECT_EQ(ca->midpoint_m.x, 2.0);
  EXPECT_EQ(ca->midpoint_m.y, 1.5);

  // Measured between the written positions, to the millimetre: 3-4-5 once rounded.
  const auto rounded =
      closest_sampled_approach(samples_only({{{0.0, 0.0004, 0.0}}, {{0.0, 3.0, 3.9996}}}));
  ASSERT_TRUE(rounded.has_value());
  EXPECT_EQ(rounded->distance_m, 5.0);

  // Closer, but never at the same tick: not an approach at the samples.
  const auto apart = closest_sampled_approach(
      samples_only({{{0.0, 0, 0}, {0.1, 0, 1}}, {{0.2, 0, 1}, {0.3, 0, 100}}}));
  EXPECT_FALSE(apart.has_value());
  EXPECT_FALSE(closest_sampled_approach(samples_only({{{0.0, 0, 0}, {0.1, 1, 0}}})).has_value());
  EXPECT_FALSE(closest_sampled_approach(Trace{}).has_value());
}

TEST(ClosestSampledApproach, IsTheLeastOfEveryPairAtEveryTick) {
  // Brute force over the written samples (sample k is tick k) of flown runs, against the sweep.
  for (const std::uint64_t seed : {2u, 7u}) {
    const Preset preset;
    const Scenario s =
        generate_scenario({500.0, 5.0}, preset.world.uav_spec(), 16, seed, preset.generator);
    const RunOutput out = simulate(s, preset, find_planner("none")->configure({}), {"none", true});
    const auto doc = nlohmann::json::parse(trace_to_json(s, preset, out.metrics, *out.trace));
    std::tuple<double, std::size_t, std::size_t, std::size_t> least{
        std::numeric_limits<double>::infinity(), 0, 0, 0};
    const auto& uavs = doc["uavs"];
    for (std::size_t a = 0; a < uavs.size(); ++a) {
      for (std::size_t b = a + 1; b < uavs.size(); ++b) {
        const auto& sa = uavs[a]["samples"];
        const auto& sb = uavs[b]["samples"];
        for (std::size_t k = 0; k < std::min(sa["t"].size(), sb["t"].size()); ++k) {
          const double d = std::hypot(sb["x"][k].get<double>() - sa["x"][k].get<double>(),
                                      sb["y"][k].get<double>() - sa["y"][k].get<double>());
          least = std::min(least, std::tuple{d, a, b, k});
        }
      }
    }
    const auto& ca = doc["closest_approach"];
    ASSERT_TRUE(ca.is_object()) << seed;
    EXPECT_EQ(ca["distance_m"].get<double>(), std::get<0>(least)) << seed;
    EXPECT_EQ(ca["uav_a"], uavs[std::get<1>(least)]["id"]) << seed;
    EXPECT_EQ(ca["uav_b"], uavs[std::get<2>(least)]["id"]) << seed;
    EXPECT_EQ(ca["time_s"].get<double>(), double(std::get<3>(least)) * 0.1) << seed;
    // No closer than the least separation between ticks allows (the metric is unrounded).
    EXPECT_GE(ca["distance_m"].get<double>(),
              doc["metrics"]["min_separation_m"].get<double>() - 0.0015)
        << seed;
  }
}

}  // namespace
}  // namespace uavca
