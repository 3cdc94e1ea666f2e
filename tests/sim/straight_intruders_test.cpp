// The property the path planners are for (issue 17), flown in the simulator: one UAV crosses
// the field through 1 to 15 non-cooperative intruders, each flying one straight leg across its
// path at about the time it gets there (so they fly exactly as predicted). From the trace alone,
// by closest approach along each tick's chords (not by any planner's grid, legs or discs): in
// every run with no fallback (each plan `planned`, or a plan kept as `cooperative` keeps one),
// the UAV's flown track keeps the crash distance from every intruder at every moment, and while
// it flies a plan it stays within a bound of it that the planner's own clearance gives
// (see a_star_subjects). A draw that no flyable sequence of moves escapes for its first ten
// seconds (brute force) is dropped and counted. The fallback rate is printed: the goal
// is under 5 %. The A* searches fly it in their swept, flyable form; dsas, sipp and cooperative
// as their parameters below say.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <ostream>
#include <string>
#include <vector>

#include "core/angle.hpp"
#include "core/rng.hpp"
#include "detect/conflict_detector.hpp"
#include "planners/astar/astar_params.hpp"
#include "planners/cooperative/cooperative_params.hpp"
#include "planners/dsas/dsas_params.hpp"
#include "planners/registry.hpp"
#include "planners/sipp/sipp_params.hpp"
#include "sim/simulator.hpp"
#include "support/escape_check.hpp"
#include "support/segment_distance.hpp"
#include "world/kinematics.hpp"

#ifndef UAVCA_TEST_SLOWDOWN
#define UAVCA_TEST_SLOWDOWN 1
#endif

namespace uavca {
namespace {

using testing_support::chord_least_distance;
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

// The least distance between the own UAV (the trace's first) and any intruder over the run, by
// closest approach along the chords both fly over each tick.
double least_separation_m(const Trace& trace) {
  const auto& samples = trace.samples;
  double least = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < samples.size(); ++i) {
    const std::size_t n = std::min(samples[0].size(), samples[i].size());
    for (std::size_t k = 1; k < n; ++k) {
      least = std::min(
          least, chord_least_distance(samples[0][k - 1].position_m, samples[0][k].position_m,
                                      samples[i][k - 1].position_m, samples[i][k].position_m));
    }
  }
  return least;
}

// How far the own UAV's flown samples stray from each `planned` plan it flies: a plan from its
// time to its next plan's (at most 10 s), while the UAV avoids (after the hold it flies its
// mission again) and until it is within the acceptance radius of the plan's end.
double worst_straying_m(const Trace& trace, double acceptance_radius_m) {
  std::vector<const TracePlan*> plans;
  for (const TracePlan& p : trace.plans) {
    if (p.uav == 0) plans.push_back(&p);
  }
  double worst = 0.0;
  for (std::size_t p = 0; p < plans.size(); ++p) {
    const TracePlan& plan = *plans[p];
    if (plan.status != PlanStatus::kPlanned || plan.path_m.size() < 2) continue;
    const double until = std::min(p + 1 < plans.size() ? plans[p + 1]->time_s : plan.time_s + 10.0,
                                  plan.time_s + 10.0);
    for (const TraceSample& q : trace.samples[0]) {
      if (q.time_s < plan.time_s || q.time_s > until) continue;
      if (q.phase != UavPhase::kAvoiding) break;
      if (distance(q.position_m, plan.path_m.back()) <= acceptance_radius_m) break;
      worst = std::max(worst, polyline_distance(q.position_m, plan.path_m));
    }
  }
  return worst;
}

// One planner as this test flies it: its settings, how far the UAV may stray from its plans,
// and how many draws it flies (fewer where a draw costs more, and where everything runs slower).
struct Subject {
  std::string label;  // the test's name
  std::string planner;
  std::vector<ParamOverride> form;
  double straying_bound_m = 0.0;
  int draws = 0;
};

void PrintTo(const Subject& s, std::ostream* os) { *os << s.planner; }

// Each straying bound is the part of the planner's own clearance from a prediction that it does
// not spend on what that clearance is for: the intruders here fly exactly as predicted, so that
// part is left to the guidance, and a UAV within it of a plan keeps what the plan promised.
// Never a number measured from a run.
std::vector<Subject> a_star_subjects() {
  const double crash_m = preset_by_name("thesis").sim.crash_distance_m;
  // The form the compare preset flies, with its default node budget.
  const std::vector<ParamOverride> form = {{"motion", "flyable"}, {"danger_model", "swept"}};
  // The swept rule keeps danger_clearance_m from every predicted position, for the crash
  // distance (astar_params.hpp).
  const double bound_m = AstarParams{}.danger_clearance_m - crash_m;
  const int draws = 160 / UAVCA_TEST_SLOWDOWN;
  return {{"conservative", "astar-conservative", form, bound_m, draws},
          {"aggressive", "astar-aggressive", form, bound_m, draws}};
}

std::vector<Subject> space_time_subjects() {
  const double crash_m = preset_by_name("thesis").sim.crash_distance_m;
  // dsas, with its defaults: separation_m is the conflict distance plus 10 m "for what the
  // prediction misses (the intruder turning, guidance cutting corners)" (dsas_params.hpp), so
  // the guidance has those 10 m. Its first leg may turn by max_turn_deg (45) at once, which the
  // UAV flies as an arc at its turn rate: a second of it (one re-plans every second) ends 2.8 m
  // off that leg.
  const double dsas_bound_m = DsasParams{}.separation_m - DetectParams{}.conflict_distance_m;
  // sipp: each intruder's disc is separation_m round its prediction, growing with time, for the
  // crash distance and a turn seen late (sipp_params.hpp); the intruders here never turn. The
  // default node limit (3000) runs out on most draws, even with one intruder (25 % of the plans
  // fell back over 40 draws, and 5 runs had none); 10000 leaves 1.4 % and most runs without.
  const double sipp_bound_m = SippParams{}.separation_m - crash_m;
  // cooperative: the intruders here are non-cooperative, so it plans as sipp does, round discs
  // of noncooperative_separation_m (cooperative_params.hpp), with the same node limit. Its
  // discs do not grow by default, so a plan grazes one, the UAV is centimetres inside it at the
  // next decision step, and a search from inside a disc has no path: with growth 0 and 10000
  // nodes 7.1 % of the plans fell back over 40 draws and 31 runs of 40 had a fallback. It grows
  // as sipp's does (0.5 m/s) here, which the parameter's own study found to lose no more UAVs.
  const double cooperative_bound_m = CooperativeParams{}.noncooperative_separation_m - crash_m;
  return {{"dsas", "dsas", {}, dsas_bound_m, 160 / UAVCA_TEST_SLOWDOWN},
          {"sipp", "sipp", {{"sipp.node_limit", "10000"}}, sipp_bound_m, 80 / UAVCA_TEST_SLOWDOWN},
          {"cooperative",
           "cooperative",
           {{"cooperative.node_limit", "10000"}, {"cooperative.noncooperative_growth_mps", "0.5"}},
           cooperative_bound_m,
           80 / UAVCA_TEST_SLOWDOWN}};
}

class StraightIntruders : public testing::TestWithParam<Subject> {};

TEST_P(StraightIntruders, TheFlownTrackKeepsClearWheneverThePlansWerePlanned) {
  const Subject& subject = GetParam();
  const PlannerFactory factory = find_planner(subject.planner)->configure(subject.form);
  const Preset preset = preset_by_name("thesis");
  const double crash_m = preset.sim.crash_distance_m;
  int dropped = 0, flown = 0, without_fallback = 0, crashed_without_fallback = 0, crashed = 0;
  std::int64_t calls = 0, fallbacks = 0;
  double worst_m = 0.0;
  for (int d = 0; d < subject.draws; ++d) {
    const Scenario s = straight_intruders(1000 + std::uint64_t(d));
    if (!escapable(s, crash_m, 10)) {
      ++dropped;
      continue;
    }
    ++flown;
    const RunOutput out = simulate(s, preset, factory, {subject.planner, true});
    const UavOutcome& own = out.metrics.uavs[0];
    crashed += own.crashed;
    calls += own.planner_calls;
    fallbacks += own.fallbacks;
    worst_m = std::max(worst_m, worst_straying_m(*out.trace, preset.sim.acceptance_radius_m));
    if (own.fallbacks == 0) {
      ++without_fallback;
      const double least_m = least_separation_m(*out.trace);
      if (least_m < crash_m) ++crashed_without_fallback;
      EXPECT_GE(least_m, crash_m) << "draw " << d << ": " << s.uavs.size() - 1 << " intruders";
    }
  }
  std::printf(
      "%s: %d draws flown (%d dropped as inescapable), %d without a fallback (%d crashed), %d "
      "crashed in all; fallbacks %lld of %lld plans (%.1f %%); the UAV strayed at most %.2f m "
      "from a plan (bound %.2f m)\n",
      subject.planner.c_str(), flown, dropped, without_fallback, crashed_without_fallback, crashed,
      static_cast<long long>(fallbacks), static_cast<long long>(calls),
      calls > 0 ? 100.0 * double(fallbacks) / double(calls) : 0.0, worst_m,
      subject.straying_bound_m);
  EXPECT_LE(worst_m, subject.straying_bound_m);
  // The property must be tried on a good share of the draws, not only on the easy few; and the
  // issue's goal for the fallbacks themselves.
  EXPECT_GE(without_fallback, flown / 3);
  EXPECT_LT(double(fallbacks), 0.05 * double(calls));
}

const auto kLabel = [](const testing::TestParamInfo<Subject>& info) { return info.param.label; };
INSTANTIATE_TEST_SUITE_P(SweptFlyable, StraightIntruders, testing::ValuesIn(a_star_subjects()),
                         kLabel);
INSTANTIATE_TEST_SUITE_P(SpaceTime, StraightIntruders, testing::ValuesIn(space_time_subjects()),
                         kLabel);

}  // namespace
}  // namespace uavca
