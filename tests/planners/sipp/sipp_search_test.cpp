// SippSearch: in free space the plan reaches the goal about as short as the straight line; with
// obstacles no returned plan (found, fallback or budget-cut) comes inside an obstacle's disc
// anywhere along its re-flown arcs, and every pose is reached in a safe interval of its
// position; the plan is as quick as an exhaustive search over the same moves on small cases; an
// exhausted search falls back on the path that stays clear the longest; plan_or_relax falls back
// on a half-radius plan; the search is deterministic.
#include "planners/sipp/sipp_search.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "core/angle.hpp"
#include "core/rng.hpp"
#include "support/thesis_field.hpp"

namespace uavca {
namespace {

using testing_support::kThesisField;
constexpr double kEdgeMargin_m = 5.0;  // sipp_search.cpp keeps every pose this far inside
// The search checks a move along the two chords start-mid-end; the flown arc bulges from them
// by the sagitta of a quarter heading step on the turn circle (13 m * (1 - cos 5.6 deg) = 6 cm
// for the thesis's UAV) and runs a little ahead or behind the chords' clock.
double arc_tolerance_m(const UavSpec& spec) {
  return 0.05 + spec.turn_radius_m() * (1.0 - std::cos(deg_to_rad(22.5) / 4.0));
}
const double kArcTolerance_m = arc_tolerance_m(UavSpec{});

// What an obstacle is made from, so that a case can be rebuilt at a share of its radii.
struct Source {
  bool claimed = false;
  Track track;
  Intent claim;
  double radius_m = 0.0;
};

struct Case {
  Pose start;
  std::vector<Vec2> targets;
  std::vector<MovingObstacle> obstacles;
  std::vector<Source> sources;
  UavSpec spec{};
  double horizon_s = 35.0;
  double resolution_m = 2.5;
  std::size_t node_limit = 5000;
  double acceptance_radius_m = 8.0;

  void add_predicted(const Track& track, double radius_m) {
    sources.push_back({false, track, {}, radius_m});
    obstacles.push_back(MovingObstacle::predicted(track, radius_m, horizon_s));
  }
  void add_claimed(const Intent& claim, double radius_m) {
    sources.push_back({true, {}, claim, radius_m});
    obstacles.push_back(MovingObstacle::claimed(claim, radius_m, horizon_s));
  }
  // The obstacles with `share` of their radii.
  [[nodiscard]] std::vector<MovingObstacle> at_share(double share) const {
    std::vector<MovingObstacle> out;
    for (const Source& o : sources) {
      out.push_back(o.claimed ? MovingObstacle::claimed(o.claim, share * o.radius_m, horizon_s)
                              : MovingObstacle::predicted(o.track, share * o.radius_m, horizon_s));
    }
    return out;
  }

  [[nodiscard]] SippQuery query() const {
    SippQuery q;
    q.field = &kThesisField;
    q.start = start;
    q.spec = spec;
    q.step_s = 1.0;
    q.targets = targets;
    q.acceptance_radius_m = acceptance_radius_m;
    q.obstacles = obstacles;
    q.horizon_s = horizon_s;
    q.resolution_m = resolution_m;
    q.node_limit = node_limit;
    return q;
  }
};

double segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len2 = norm2(ab);
  const double s = len2 > 0.0 ? std::clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return distance(p, a + ab * s);
}

// The move of the lattice that takes `from` (lattice heading `heading`, -1 for the start's own)
// to `to`; nullptr if none does.
const Move* move_between(const KinematicLattice& lattice, const std::vector<Move>& entry,
                         int heading, Vec2 from, double t0, const SippState& to) {
  const auto matches = [&](const Move& m) {
    return m.to_heading == to.heading && distance(from + m.end_m, to.position_m) < 1e-6 &&
           std::abs(t0 + m.duration_s - to.time_s) < 1e-9;
  };
  if (heading < 0) {
    for (const Move& m : entry) {
      if (matches(m)) return &m;
    }
    return nullptr;
  }
  for (const Move& m : lattice.moves(heading)) {
    if (matches(m)) return &m;
  }
  return nullptr;
}

struct Audit {
  double least_margin_m = std::numeric_limits<double>::infinity();  // distance - radius
};

// Re-flies a plan move by move with the world's kinematics in 0.01 s ticks, at the move's
// constant turn rate, and measures how far outside every obstacle's disc it stays; checks that
// each state is a lattice move from the one before, inside the field's margin, at a time inside
// a safe interval of its position (and that interval's index).
Audit audit_plan(const Case& c, const std::vector<SippState>& states,
                 std::span<const MovingObstacle> obstacles) {
  Audit out;
  const KinematicLattice lattice(c.spec, 1.0);
  const std::vector<Move> entry = lattice.entry_moves(c.start.heading_rad);
  Pose pose = c.start;
  int heading = -1;
  double t = 0.0;
  SafeIntervals intervals;
  for (std::size_t i = 0; i < states.size(); ++i) {
    const SippState& s = states[i];
    const Move* m = move_between(lattice, entry, heading, pose.position, t, s);
    if (m == nullptr) {
      ADD_FAILURE() << "state " << i << " is no lattice move from the one before";
      return out;
    }
    EXPECT_GE(s.position_m.x, kEdgeMargin_m);
    EXPECT_GE(s.position_m.y, kEdgeMargin_m);
    EXPECT_LE(s.position_m.x, kThesisField.size_m - kEdgeMargin_m);
    EXPECT_LE(s.position_m.y, kThesisField.size_m - kEdgeMargin_m);
    const double turn = wrap_pi(KinematicLattice::heading_rad(m->to_heading) - pose.heading_rad);
    const int ticks = std::max(1, int(std::ceil(m->duration_s / 0.01)));
    const double dt = m->duration_s / ticks;
    Pose flown = pose;
    for (int k = 1; k <= ticks; ++k) {
      flown = fly_tick(flown, c.spec, pose.heading_rad + turn * k / ticks, dt).pose;
      const double tk = t + k * dt;
      for (const MovingObstacle& o : obstacles) {
        Vec2 centre;
        if (!o.position_at(tk, centre)) continue;
        out.least_margin_m =
            std::min(out.least_margin_m, distance(flown.position, centre) - o.radius_m());
      }
    }
    EXPECT_LT(distance(flown.position, s.position_m), 1e-6) << "state " << i;
    intervals.compute(s.position_m, obstacles);
    const auto index = intervals.index_of(s.time_s);
    EXPECT_TRUE(index.has_value()) << "state " << i << " at " << s.time_s << " s is unsafe";
    if (index) {
      EXPECT_EQ(*index, s.interval) << "state " << i;
    }
    pose = {s.position_m, KinematicLattice::heading_rad(s.heading)};
    heading = s.heading;
    t = s.time_s;
  }
  return out;
}

double plan_time_s(const SippPlan& p) { return p.states.empty() ? 0.0 : p.states.back().time_s; }

// ---- free space --------------------------------------------------------------------------------

TEST(SippSearch, FreeSpaceIsNearlyStraight) {
  for (const double bearing_deg : {80.0, 90.0, 60.0, 101.25, 120.0, 45.0}) {
    Case c;
    c.start = {{100.0, 250.0}, deg_to_rad(80.0)};
    const double d = 140.0;
    c.targets = {c.start.position + heading_unit(deg_to_rad(bearing_deg)) * d};
    SippSearch search;
    const SippPlan p = search.plan(c.query());
    ASSERT_EQ(p.outcome, SearchOutcome::kFound) << bearing_deg;
    EXPECT_TRUE(p.complete);
    ASSERT_FALSE(p.states.empty());
    EXPECT_EQ(p.states.back().leg, 1) << "ends having reached the goal";
    for (std::size_t i = 0; i + 1 < p.states.size(); ++i) EXPECT_EQ(p.states[i].leg, 0);
    const double length_m = plan_time_s(p) * c.spec.speed_mps;
    // A direction between two lattice headings costs at most 1 / cos(11.25 deg) = 1.0196 of the
    // straight line; a change of heading of up to 40 degrees from the start a few metres more.
    EXPECT_LE(length_m, 1.0196 * d + 5.0) << bearing_deg;
    EXPECT_GE(length_m, d - c.acceptance_radius_m - 1e-9) << bearing_deg;
    // The last move passes the goal within the acceptance radius.
    const Vec2 last = p.states.back().position_m;
    EXPECT_LT(distance(last, c.targets[0]), c.acceptance_radius_m + c.spec.speed_mps * 1.1);
    audit_plan(c, p.states, c.obstacles);
  }
}

TEST(SippSearch, LooksThroughTheRestOfTheMission) {
  Case c;
  c.start = {{100.0, 250.0}, deg_to_rad(80.0)};
  c.targets = {{150.0, 250.0}, {150.0, 300.0}, {200.0, 300.0}};
  SippSearch search;
  const SippPlan p = search.plan(c.query());
  ASSERT_EQ(p.outcome, SearchOutcome::kFound);
  EXPECT_EQ(p.states.back().leg, 3);
  for (std::size_t i = 1; i < p.states.size(); ++i) {
    EXPECT_GE(p.states[i].leg, p.states[i - 1].leg);
  }
  // Straight legs of 150 m, the corners cut within the acceptance radius.
  EXPECT_LE(plan_time_s(p) * c.spec.speed_mps, 150.0 + 15.0);
}

TEST(SippSearch, EndsAtTheHorizon) {
  Case c;
  c.start = {{50.0, 250.0}, deg_to_rad(90.0)};
  c.targets = {{450.0, 250.0}};  // 80 s away
  SippSearch search;
  const SippPlan p = search.plan(c.query());
  ASSERT_EQ(p.outcome, SearchOutcome::kFound);
  EXPECT_TRUE(p.complete);
  EXPECT_EQ(p.states.back().leg, 0);
  EXPECT_GE(plan_time_s(p), c.horizon_s);
  EXPECT_LT(plan_time_s(p), c.horizon_s + 1.1);
}

// ---- obstacles: every plan keeps clear ---------------------------------------------------------

// `n` intruders timed to cross the straight line to the goal, some as claims with a corner.
Case crossing_case(std::uint64_t seed, int n) {
  Rng rng(seed);
  Case c;
  c.start = {{rng.uniform(100.0, 400.0), rng.uniform(100.0, 400.0)}, rng.uniform(0.0, 2.0 * kPi)};
  const double goal_bearing = c.start.heading_rad + rng.uniform(-1.0, 1.0);
  c.targets = {c.start.position + heading_unit(goal_bearing) * rng.uniform(80.0, 160.0)};
  c.targets[0] = {std::clamp(c.targets[0].x, 20.0, 480.0), std::clamp(c.targets[0].y, 20.0, 480.0)};
  const Vec2 to_goal = c.targets[0] - c.start.position;
  for (int i = 0; i < n; ++i) {
    const double t_meet = rng.uniform(3.0, 25.0);
    const double along = std::min(1.0, t_meet * 5.0 / norm(to_goal));
    const Vec2 meet = c.start.position + to_goal * along +
                      Vec2{rng.uniform(-10.0, 10.0), rng.uniform(-10.0, 10.0)};
    const Vec2 v = heading_unit(rng.uniform(0.0, 2.0 * kPi)) * rng.uniform(3.0, 7.0);
    const double radius = rng.uniform(10.0, 15.0);
    if (rng.uniform01() < 0.4) {
      // A claim as the simulator makes one: a vertex every second, a turn where it meets.
      Intent claim;
      claim.speed_mps = norm(v);
      const Vec2 turn = heading_unit(rng.uniform(0.0, 2.0 * kPi)) * norm(v);
      for (int k = 0; k <= 40; ++k) {
        const double t = k;
        claim.path_m.push_back(t <= t_meet ? meet - v * (t_meet - t) : meet + turn * (t - t_meet));
      }
      c.add_claimed(claim, radius);
    } else {
      c.add_predicted({meet - v * t_meet, v}, radius);
    }
  }
  return c;
}

// What plan_or_relax must return when the full radii give no plan: the plan at the first share
// of the radii that has one (sipp_search.hpp: a half, then a quarter), else nothing.
struct Relaxed {
  double share = 1.0;
  SippPlan plan;
};
Relaxed first_relaxed_plan(const Case& c) {
  for (const double share : {0.5, 0.25}) {
    Case scaled = c;
    scaled.obstacles = c.at_share(share);
    SippSearch search;
    SippPlan p = search.plan(scaled.query());
    if (p.outcome == SearchOutcome::kFound) return {share, std::move(p)};
  }
  return {};
}

void run_crossings(const UavSpec& spec, const char* what) {
  int found = 0, fallbacks = 0, relaxed_found = 0;
  double least = std::numeric_limits<double>::infinity();
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    Case c = crossing_case(seed, 1 + int(seed % 6));
    c.spec = spec;
    SippSearch search;
    const SippPlan p = search.plan(c.query());
    (p.outcome == SearchOutcome::kFound ? found : fallbacks)++;
    if (p.outcome == SearchOutcome::kFound) {
      EXPECT_TRUE(p.complete) << seed;
    }
    const Audit a = audit_plan(c, p.states, c.obstacles);
    EXPECT_GE(a.least_margin_m, -arc_tolerance_m(spec)) << what << ", seed " << seed;
    least = std::min(least, a.least_margin_m);
    // plan_or_relax: the full-radius plan, or the first relaxed one, each clear of its own
    // discs; the radii come back as they were.
    std::vector<double> radii;
    for (const auto& o : c.obstacles) radii.push_back(o.radius_m());
    const SippQuery q = c.query();
    const SippPlan r = search.plan_or_relax(q, c.obstacles);
    for (std::size_t i = 0; i < radii.size(); ++i) EXPECT_EQ(c.obstacles[i].radius_m(), radii[i]);
    if (p.outcome == SearchOutcome::kFound) {
      EXPECT_EQ(r.outcome, SearchOutcome::kFound);
      continue;
    }
    const Relaxed want = first_relaxed_plan(c);
    if (want.share < 1.0) {
      ++relaxed_found;
      EXPECT_EQ(r.outcome, SearchOutcome::kExhausted) << "a relaxed plan is a fallback";
      EXPECT_TRUE(r.complete);
      ASSERT_EQ(r.states.size(), want.plan.states.size()) << seed;
      for (std::size_t i = 0; i < r.states.size(); ++i) {
        EXPECT_EQ(r.states[i].position_m, want.plan.states[i].position_m) << seed;
      }
      const Audit ar = audit_plan(c, r.states, c.at_share(want.share));
      EXPECT_GE(ar.least_margin_m, -arc_tolerance_m(spec)) << what << ", relaxed, seed " << seed;
    } else {
      // No relaxed plan: a fallback that stays clear of the relaxed discs at least (the
      // full-radius one, or the longest clear of the quarter-radius discs).
      EXPECT_NE(r.outcome, SearchOutcome::kFound);
      EXPECT_FALSE(r.complete);
      const Audit ar = audit_plan(c, r.states, c.at_share(0.25));
      EXPECT_GE(ar.least_margin_m, -arc_tolerance_m(spec)) << what << ", fallback, seed " << seed;
    }
  }
  EXPECT_GE(found, 30) << what;
  std::printf(
      "[ sipp ] %s crossings: %d found, %d fallbacks (%d relaxed plans), least margin outside a "
      "disc %.3f m\n",
      what, found, fallbacks, relaxed_found, least);
}

TEST(SippSearch, NoPlanEntersAnObstacle) { run_crossings(UavSpec{}, "thesis UAV"); }

// A UAV that turns at 10 deg/s takes 2.25 s (11 m) over a heading step: the moves are longer
// than a decision step's flight, and the checks must still see every obstacle they pass.
TEST(SippSearch, NoPlanEntersAnObstacleSlowTurner) {
  UavSpec slow;
  slow.max_turn_rate_rad_s = deg_to_rad(10.0);
  run_crossings(slow, "slow-turning UAV");
}

// At 5 deg/s a heading step takes 4.5 s: moves of 22 m, longer than a 25 m cell of
// obstacle_index's grid is from its neighbour's edge.
TEST(SippSearch, NoPlanEntersAnObstacleVerySlowTurner) {
  UavSpec slow;
  slow.max_turn_rate_rad_s = deg_to_rad(5.0);
  run_crossings(slow, "very slow-turning UAV");
}

TEST(SippSearch, NoPlanEntersAnObstacleFastUav) {
  UavSpec fast;
  fast.speed_mps = 9.0;
  run_crossings(fast, "9 m/s UAV");
}

TEST(SippSearch, StartInsideADiscHasNoMoveAtFullRadius) {
  // Nothing that starts inside a disc keeps its radius throughout: no move at all.
  Case c;
  c.start = {{100.0, 250.0}, deg_to_rad(80.0)};
  c.targets = {{250.0, 250.0}};
  c.add_predicted({{110.0, 240.0}, {0.0, -5.0}}, 15.0);
  SippSearch search;
  const SippPlan p = search.plan(c.query());
  EXPECT_EQ(p.outcome, SearchOutcome::kExhausted);
  EXPECT_FALSE(p.complete);
  EXPECT_TRUE(p.states.empty());
}

TEST(SippSearch, PlanOrRelaxFallsBackOnTheHalfRadiusPlan) {
  // 14 m from an intruder that moves away: inside its 15 m disc, outside half of it.
  Case c;
  c.start = {{100.0, 250.0}, deg_to_rad(80.0)};
  c.targets = {{250.0, 250.0}};
  c.add_predicted({{110.0, 240.0}, {0.0, -5.0}}, 15.0);
  SippSearch search;
  const SippQuery q = c.query();
  const SippPlan p = search.plan_or_relax(q, c.obstacles);
  EXPECT_EQ(p.outcome, SearchOutcome::kExhausted) << "reported as a fallback";
  EXPECT_TRUE(p.complete) << "with a full path";
  ASSERT_FALSE(p.states.empty());
  EXPECT_EQ(p.states.back().leg, 1);
  EXPECT_EQ(c.obstacles[0].radius_m(), 15.0) << "radius restored";
  EXPECT_GE(audit_plan(c, p.states, c.at_share(0.5)).least_margin_m, -kArcTolerance_m);
  EXPECT_GT(p.nodes_expanded, 0u);
}

TEST(SippSearch, PlanOrRelaxKeepsAFullRadiusPlan) {
  Case c = crossing_case(3, 2);
  SippSearch search;
  const SippPlan direct = search.plan(c.query());
  ASSERT_EQ(direct.outcome, SearchOutcome::kFound);
  const SippQuery q = c.query();
  const SippPlan p = search.plan_or_relax(q, c.obstacles);
  EXPECT_EQ(p.outcome, SearchOutcome::kFound);
  ASSERT_EQ(p.states.size(), direct.states.size());
  for (std::size_t i = 0; i < p.states.size(); ++i) {
    EXPECT_EQ(p.states[i].position_m, direct.states[i].position_m);
  }
}

// ---- exhaustive comparison ---------------------------------------------------------------------

// Depth-first over every sequence of the lattice's moves with the search's own validity rules
// (the field's margin, both chords clear of every obstacle, a safe arrival). `quickest_s`: the
// least arrival time at the goal (a move passing it within the acceptance radius), by iterative
// deepening on a bound with an admissible estimate (the distance less the acceptance radius);
// `longest_clear_s`: the longest time any sequence stays valid (for a case with no plan).
class Exhaustive {
 public:
  explicit Exhaustive(const Case& c) : c_(c), lattice_(c.spec, 1.0) {}

  [[nodiscard]] double quickest_s() {
    for (double bound = estimate_s(c_.start.position) + 0.25; bound < c_.horizon_s; bound += 0.25) {
      bound_s_ = bound;
      best_s_ = std::numeric_limits<double>::infinity();
      search();
      if (std::isfinite(best_s_)) return best_s_;
    }
    return std::numeric_limits<double>::infinity();
  }
  [[nodiscard]] double longest_clear_s() {
    bound_s_ = std::numeric_limits<double>::infinity();
    best_s_ = std::numeric_limits<double>::infinity();
    find_goal_ = false;
    search();
    return longest_s_;
  }
  [[nodiscard]] long sequences() const { return sequences_; }

 private:
  [[nodiscard]] double estimate_s(Vec2 p) const {
    return std::max(0.0, distance(p, c_.targets[0]) - c_.acceptance_radius_m) / c_.spec.speed_mps;
  }
  void search() {
    SippState s;
    s.position_m = c_.start.position;
    for (const Move& m : lattice_.entry_moves(c_.start.heading_rad)) step(s, m);
  }
  void step(const SippState& s, const Move& m) {
    const Vec2 mid = s.position_m + m.mid_m;
    const Vec2 end = s.position_m + m.end_m;
    const auto inside = [&](Vec2 p) {
      return p.x >= kEdgeMargin_m && p.y >= kEdgeMargin_m &&
             p.x <= kThesisField.size_m - kEdgeMargin_m &&
             p.y <= kThesisField.size_m - kEdgeMargin_m;
    };
    if (!inside(mid) || !inside(end)) return;
    const double t_mid = s.time_s + 0.5 * m.duration_s;
    const double t_end = s.time_s + m.duration_s;
    for (const auto& o : c_.obstacles) {
      if (!o.clear_of(s.position_m, s.time_s, mid, t_mid) || !o.clear_of(mid, t_mid, end, t_end)) {
        return;
      }
    }
    intervals_.compute(end, c_.obstacles);
    if (!intervals_.index_of(t_end)) return;
    ++sequences_;
    longest_s_ = std::max(longest_s_, t_end);
    const Vec2 goal = c_.targets[0];
    if (find_goal_ && (segment_distance(goal, s.position_m, mid) <= c_.acceptance_radius_m ||
                       segment_distance(goal, mid, end) <= c_.acceptance_radius_m)) {
      best_s_ = std::min(best_s_, t_end);
      return;
    }
    if (t_end >= c_.horizon_s) return;
    if (t_end + estimate_s(end) >= std::min(bound_s_, best_s_)) return;  // cannot do better
    SippState next;
    next.position_m = end;
    next.time_s = t_end;
    next.heading = std::int8_t(m.to_heading);
    for (const Move& n : lattice_.moves(m.to_heading)) step(next, n);
  }

  const Case& c_;
  KinematicLattice lattice_;
  SafeIntervals intervals_;
  bool find_goal_ = true;
  double bound_s_ = 0.0;
  double best_s_ = 0.0;
  double longest_s_ = 0.0;
  long sequences_ = 0;
};

// A right-angle crossing timed so that the straight line meets the intruder: the quickest way
// is a small detour, which the exhaustive search finds too.
Case blocked_crossing(double intruder_x) {
  Case c;
  c.start = {{100.0, 250.0}, deg_to_rad(85.0)};
  c.targets = {{150.0, 250.0}};
  c.add_predicted({{intruder_x, 280.0}, {0.0, -5.0}}, 15.0);
  return c;
}

TEST(SippSearch, AsQuickAsExhaustiveSearch) {
  for (const double x : {125.0, 120.0, 135.0}) {
    Case c = blocked_crossing(x);
    // Straight on is blocked.
    const Vec2 straight_end = c.start.position + heading_unit(c.start.heading_rad) * 50.0;
    EXPECT_FALSE(c.obstacles[0].clear_of(c.start.position, 0.0, straight_end, 10.0));
    Exhaustive brute(c);
    const double quickest_s = brute.quickest_s();
    ASSERT_TRUE(std::isfinite(quickest_s)) << x;
    // A fine resolution merges no two poses. The search's estimate (the distance to the goal
    // over the speed) overstates what is left by up to the acceptance radius, so its first plan
    // to the goal may be slower than the quickest by up to that radius's flight.
    c.resolution_m = 0.01;
    c.node_limit = 400000;
    SippSearch search;
    const SippPlan fine = search.plan(c.query());
    ASSERT_EQ(fine.outcome, SearchOutcome::kFound) << x;
    const double slack_s = c.acceptance_radius_m / c.spec.speed_mps;
    EXPECT_GE(plan_time_s(fine), quickest_s - 1e-9) << x;
    EXPECT_LE(plan_time_s(fine), quickest_s + slack_s) << x;
    EXPECT_GE(audit_plan(c, fine.states, c.obstacles).least_margin_m, -kArcTolerance_m);
    EXPECT_GT(plan_time_s(fine), (50.0 - 8.0) / 5.0 + 0.5) << "a detour, not straight on";
    // At the planners' resolution poses within 2.5 m are one, the first arrival kept: never
    // quicker than the optimum, and within 15 % of it on these cases.
    c.resolution_m = 2.5;
    c.node_limit = 5000;
    const SippPlan coarse = search.plan(c.query());
    ASSERT_EQ(coarse.outcome, SearchOutcome::kFound) << x;
    EXPECT_GE(plan_time_s(coarse), quickest_s - 1e-9) << x;
    EXPECT_LE(plan_time_s(coarse), 1.15 * quickest_s) << x;
    std::printf(
        "[ sipp ] crossing at x=%.0f: exhaustive %.3f s over %ld sequences, sipp %.3f s "
        "(0.01 m) %.3f s (2.5 m)\n",
        x, quickest_s, brute.sequences(), plan_time_s(fine), plan_time_s(coarse));
  }
}

// sipp_search.hpp: the estimate is the distance to the waypoint itself, while a waypoint
// counts as reached anywhere within the acceptance radius, so it overstates the rest by up to
// that radius's flight; the first plan popped is the quickest to within that bound. On this
// crossing it is 0.023 s slower than the quickest sequence of the same moves (found
// exhaustively); the admissible estimate (the distance less the radius) was tried and lost UAVs,
// its searches running out of nodes far more often.
TEST(SippSearch, FirstPlanPoppedIsTheQuickestToWithinTheAcceptanceRadius) {
  Case c = blocked_crossing(135.0);
  c.resolution_m = 0.01;
  c.node_limit = 400000;
  Exhaustive brute(c);
  const double quickest_s = brute.quickest_s();
  SippSearch search;
  const SippPlan fine = search.plan(c.query());
  ASSERT_EQ(fine.outcome, SearchOutcome::kFound);
  EXPECT_GE(plan_time_s(fine), quickest_s - 1e-9);
  EXPECT_LE(plan_time_s(fine), quickest_s + c.acceptance_radius_m / c.spec.speed_mps);
}

// A disc 200 m across sweeps north at 10 m/s over the UAV: there is no way past it, so the
// search is exhausted, and falls back on the path that stays clear the longest.
Case swept_away() {
  Case c;
  c.start = {{250.0, 250.0}, deg_to_rad(80.0)};
  c.targets = {{400.0, 250.0}};
  c.add_predicted({{250.0, 110.0}, {0.0, 10.0}}, 100.0);
  return c;
}

TEST(SippSearch, ExhaustedSearchFallsBackOnTheLongestClearPath) {
  Case c = swept_away();
  Exhaustive probe(c);
  ASSERT_FALSE(std::isfinite(probe.quickest_s())) << "no plan exists";
  Exhaustive brute(c);
  const double longest_s = brute.longest_clear_s();
  ASSERT_GT(longest_s, 3.0);
  c.resolution_m = 0.01;
  c.node_limit = 400000;
  SippSearch search;
  const SippPlan fine = search.plan(c.query());
  EXPECT_EQ(fine.outcome, SearchOutcome::kExhausted);
  EXPECT_FALSE(fine.complete);
  EXPECT_NEAR(plan_time_s(fine), longest_s, 1e-9);
  EXPECT_GE(audit_plan(c, fine.states, c.obstacles).least_margin_m, -kArcTolerance_m);
  c.resolution_m = 2.5;
  c.node_limit = 5000;
  const SippPlan coarse = search.plan(c.query());
  EXPECT_EQ(coarse.outcome, SearchOutcome::kExhausted);
  EXPECT_GE(plan_time_s(coarse), longest_s - 1.1);
  EXPECT_GE(audit_plan(c, coarse.states, c.obstacles).least_margin_m, -kArcTolerance_m);
  // It flees north, away from the disc, rather than toward the goal.
  EXPECT_GT(fine.states.back().position_m.y, 255.0);
  std::printf(
      "[ sipp ] swept away: longest clear %.3f s over %ld sequences, sipp %.3f s (fine) "
      "%.3f s (2.5 m)\n",
      longest_s, brute.sequences(), plan_time_s(fine), plan_time_s(coarse));
}

TEST(SippSearch, BudgetExhaustedKeepsAClearPartialPath) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    Case c = crossing_case(100 + seed, 4);
    c.targets = {{std::clamp(500.0 - c.start.position.x, 20.0, 480.0),
                  std::clamp(500.0 - c.start.position.y, 20.0, 480.0)}};
    c.node_limit = 30;
    SippSearch search;
    const SippPlan p = search.plan(c.query());
    if (p.outcome == SearchOutcome::kExhausted) continue;  // boxed in before the budget
    EXPECT_EQ(p.outcome, SearchOutcome::kBudgetExhausted) << seed;
    EXPECT_FALSE(p.complete);
    EXPECT_EQ(p.nodes_expanded, 30u);
    EXPECT_FALSE(p.states.empty()) << seed;
    EXPECT_GE(audit_plan(c, p.states, c.obstacles).least_margin_m, -kArcTolerance_m) << seed;
    // The partial path is the one that stays clear the longest of those expanded: at least
    // as long as the budget's worth of the quickest first moves.
    EXPECT_GE(plan_time_s(p), 3.0) << seed;
  }
}

TEST(SippSearch, NodeLimitOfOne) {
  Case c = crossing_case(7, 2);
  c.node_limit = 1;
  SippSearch search;
  const SippPlan p = search.plan(c.query());
  EXPECT_EQ(p.outcome, SearchOutcome::kBudgetExhausted);
  EXPECT_EQ(p.nodes_expanded, 1u);
  EXPECT_GE(audit_plan(c, p.states, c.obstacles).least_margin_m, -kArcTolerance_m);
}

TEST(SippSearch, Deterministic) {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const Case c = crossing_case(200 + seed, 5);
    SippSearch reused;
    const SippPlan a = reused.plan(c.query());
    const SippPlan b = reused.plan(c.query());
    SippSearch fresh;
    const SippPlan f = fresh.plan(c.query());
    for (const SippPlan* other : {&b, &f}) {
      EXPECT_EQ(a.outcome, other->outcome);
      EXPECT_EQ(a.nodes_expanded, other->nodes_expanded);
      ASSERT_EQ(a.states.size(), other->states.size()) << seed;
      for (std::size_t i = 0; i < a.states.size(); ++i) {
        EXPECT_EQ(a.states[i].position_m, other->states[i].position_m);
        EXPECT_EQ(a.states[i].time_s, other->states[i].time_s);
        EXPECT_EQ(a.states[i].heading, other->states[i].heading);
      }
    }
  }
}

}  // namespace
}  // namespace uavca
