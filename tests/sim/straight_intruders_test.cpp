// The property the swept, flyable A* is for (issue 17), flown in the simulator: one UAV crosses
// the field through 1 to 15 non-cooperative intruders, each flying one straight leg across its
// path at about the time it gets there (so they fly exactly as predicted). From the trace alone,
// by closest approach along each tick's chords (not by the grid): in every run whose plans were
// all `planned`, the UAV's flown track keeps the crash distance from every intruder at every
// moment, and while it flies a plan it stays within danger_clearance_m - crash_distance_m of it.
// A draw that no flyable sequence of moves escapes for its first ten seconds (brute force) is
// dropped and counted. The fallback rate is printed: the goal is under 5 %.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>

#include "core/angle.hpp"
#include "core/rng.hpp"
#include "planners/astar/astar_params.hpp"
#include "planners/registry.hpp"
#include "sim/simulator.hpp"
#include "support/escape_check.hpp"
#include "support/segment_distance.hpp"
#include "world/kinematics.hpp"

#ifndef UAVCA_TEST_SLOWDOWN
#define UAVCA_TEST_SLOWDOWN 1
#endif

namespace uavca {
namespace {

using testing_support::polyline_distance;

const Field kCrossing{500.0, 5.0};

Scenario straight_intruders(std::uint64_t seed) {
  Rng rng(seed);
  const double h = rng.uniform(0, 2 * kPi);
  const Vec2 centre{250.0, 250.0};
  Scenario s{kCrossing, {}};
  UavMission own;
  own.id = "own";
  own.start = centre - heading_unit(h) * 200.0;
  own.waypoints = {centre + heading_unit(h) * 200.0};
  s.uavs.push_back(own);
  const int wanted = 1 + int(rng.uniform(0, 15));
  const auto inside = [](Vec2 p) { return p.x >= 1 && p.y >= 1 && p.x <= 499 && p.y <= 499; };
  for (int tries = 0; int(s.uavs.size()) < wanted + 1 && tries < 1000; ++tries) {
    const double along = rng.uniform(40, 360);
    const Vec2 meet =
        own.start + heading_unit(h) * along + Vec2{rng.uniform(-10, 10), rng.uniform(-10, 10)};
    const Vec2 u = heading_unit(rng.uniform(0, 2 * kPi));
    const Vec2 start = meet - u * (5.0 * (along / 5.0 + rng.uniform(-3, 3)));
    Vec2 end = meet + u * 300.0;
    while (!inside(end)) end = (end + meet) * 0.5;
    if (!inside(start) || distance(start, own.start) < 20 || distance(start, end) < 20) continue;
    if (std::any_of(s.uavs.begin(), s.uavs.end(),
                    [&](const UavMission& m) { return distance(m.start, start) < 20; })) {
      continue;
    }
    UavMission m;
    m.id = "i" + std::to_string(s.uavs.size());
    m.start = start;
    m.waypoints = {end};
    m.cooperative = false;
    s.uavs.push_back(m);
  }
  return s;
}

// Whether the own UAV can keep `clear_m` from every intruder (flying straight on from its start,
// at its speed, toward its waypoint) for `steps` seconds by some sequence of flyable moves.
bool escapable(const Scenario& s, double clear_m, int steps) {
  const UavMission& own = s.uavs[0];
  std::vector<Track> intruders;
  for (std::size_t i = 1; i < s.uavs.size(); ++i) {
    const UavMission& m = s.uavs[i];
    intruders.push_back({m.start, heading_unit(m.initial_heading_rad()) * m.spec.speed_mps});
  }
  return testing_support::escapable({own.start, own.initial_heading_rad()}, own.spec, intruders,
                                    s.field, clear_m, steps);
}

class StraightIntruders : public testing::TestWithParam<std::string> {};

TEST_P(StraightIntruders, TheFlownTrackKeepsClearWheneverThePlansWerePlanned) {
  const std::string planner = GetParam();
  // With the default node budget (1500) most runs have a fallback somewhere (the README's
  // measurement); 5000 leaves most without one, so that the property is tried on most draws.
  const std::vector<ParamOverride> form = {
      {"motion", "flyable"}, {"danger_model", "swept"}, {"node_budget", "5000"}};
  const PlannerFactory factory = find_planner(planner)->configure(form);
  const Preset preset = preset_by_name("thesis");
  const double crash_m = preset.sim.crash_distance_m;
  const double margin_m = AstarParams{}.danger_clearance_m - crash_m;
  const int draws = 160 / UAVCA_TEST_SLOWDOWN;
  int dropped = 0, flown = 0, without_fallback = 0, crashed_without_fallback = 0, crashed = 0;
  std::int64_t calls = 0, fallbacks = 0;
  double worst_straying_m = 0.0;
  for (int d = 0; d < draws; ++d) {
    const Scenario s = straight_intruders(1000 + std::uint64_t(d));
    if (!escapable(s, crash_m, 10)) {
      ++dropped;
      continue;
    }
    ++flown;
    const RunOutput out = simulate(s, preset, factory, {planner, true});
    const UavOutcome& own = out.metrics.uavs[0];
    crashed += own.crashed;
    calls += own.planner_calls;
    fallbacks += own.fallbacks;
    const auto& samples = out.trace->samples;
    double least = std::numeric_limits<double>::infinity();
    for (std::size_t i = 1; i < samples.size(); ++i) {
      const std::size_t n = std::min(samples[0].size(), samples[i].size());
      for (std::size_t k = 1; k < n; ++k) {
        least = std::min(least, testing_support::chord_least_distance(
                                    samples[0][k - 1].position_m, samples[0][k].position_m,
                                    samples[i][k - 1].position_m, samples[i][k].position_m));
      }
    }
    // Each plan, from its time to the next plan's (at most 10 s) while the UAV avoids (after
    // the hold it flies its mission again): the flown samples' distance from the planned
    // polyline.
    const auto& plans = out.trace->plans;
    for (std::size_t p = 0; p < plans.size(); ++p) {
      if (plans[p].status != PlanStatus::kPlanned || plans[p].path_m.size() < 2) continue;
      const double until =
          std::min(p + 1 < plans.size() ? plans[p + 1].time_s : plans[p].time_s + 10.0,
                   plans[p].time_s + 10.0);
      const auto& line = plans[p].path_m;
      for (const TraceSample& q : samples[0]) {
        if (q.time_s < plans[p].time_s || q.time_s > until) continue;
        if (q.phase != UavPhase::kAvoiding) break;
        if (distance(q.position_m, line.back()) <= preset.sim.acceptance_radius_m) break;
        worst_straying_m = std::max(worst_straying_m, polyline_distance(q.position_m, line));
      }
    }
    if (own.fallbacks == 0) {
      ++without_fallback;
      if (least < crash_m) ++crashed_without_fallback;
      EXPECT_GE(least, crash_m) << "draw " << d << ": " << s.uavs.size() - 1 << " intruders";
    }
  }
  std::printf(
      "%s: %d draws flown (%d dropped as inescapable), %d without a fallback "
      "(%d crashed), %d crashed in all; fallbacks %lld of %lld plans (%.1f %%); the UAV strayed at "
      "most "
      "%.2f m from a plan\n",
      planner.c_str(), flown, dropped, without_fallback, crashed_without_fallback, crashed,
      static_cast<long long>(fallbacks), static_cast<long long>(calls),
      calls > 0 ? 100.0 * double(fallbacks) / double(calls) : 0.0, worst_straying_m);
  EXPECT_LE(worst_straying_m, margin_m);
  // The property must be tried on a good share of the draws, not only on the easy few.
  EXPECT_GE(without_fallback, flown / 3);
}

INSTANTIATE_TEST_SUITE_P(SweptFlyable, StraightIntruders,
                         testing::Values("astar-conservative", "astar-aggressive"),
                         [](const testing::TestParamInfo<std::string>& info) {
                           return info.param == "astar-conservative" ? "conservative"
                                                                     : "aggressive";
                         });

}  // namespace
}  // namespace uavca
