#include "planners/sipp/sipp_search.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/angle.hpp"
#include "plan/thread_scratch.hpp"

namespace uavca {
namespace {

// Keeps a pose clear of the field's edge by more than a tick's flight, so the simulator's edge
// guard (sim/guidance.hpp) never has to overrule a plan.
constexpr double kEdgeMargin_m = 5.0;
// Small beside any move (a second), large beside rounding.
constexpr double kLeftTurnCost_s = 1e-3;

double segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len2 = norm2(ab);
  const double s = len2 > 0.0 ? std::clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return distance(p, a + ab * s);
}

class SippSpace {
 public:
  using State = SippState;

  SippSpace(const SippQuery& q, const KinematicLattice& lattice, const ObstacleIndex& index,
            SafeIntervals& intervals)
      : q_(q),
        lattice_(lattice),
        index_(index),
        intervals_(intervals),
        tail_m_(q.targets.size() + 1, 0.0) {
    // The straight legs through the rest of the mission (sipp_search.hpp: how far this may
    // overstate the rest).
    for (std::size_t i = q.targets.size(); i-- > 1;) {
      tail_m_[i - 1] = tail_m_[i] + distance(q.targets[i - 1], q.targets[i]);
    }
  }

  [[nodiscard]] std::uint64_t key(const State& s) const {
    if (s.heading < 0) return ~std::uint64_t(0);  // the start
    const auto cell = [&](double v) {
      return std::uint64_t(std::int64_t(std::floor(v / q_.resolution_m)) + (1 << 19)) & 0xfffff;
    };
    return cell(s.position_m.x) | cell(s.position_m.y) << 20 |
           std::uint64_t(s.heading & 0x1f) << 40 | std::uint64_t(s.leg & 0x3f) << 45 |
           std::uint64_t(s.interval & 0x1fff) << 51;
  }

  [[nodiscard]] double heuristic(const State& s) const {
    if (s.leg >= q_.targets.size()) return 0.0;
    const double to_target = distance(s.position_m, q_.targets[s.leg]);
    return (to_target + tail_m_[s.leg]) / q_.spec.speed_mps;
  }

  [[nodiscard]] bool is_goal(const State& s) const {
    return s.leg >= q_.targets.size() || s.time_s >= q_.horizon_s;
  }

  // A plan that cannot be found: the partial path that stays clear the longest, then the one
  // that gets nearest.
  [[nodiscard]] std::pair<double, double> fallback_rank(const State& s) const {
    return {-s.time_s, heuristic(s)};
  }

  template <class Visit>
  void for_each_successor(const State& s, Visit&& visit) const {
    const int from = s.heading < 0 ? -1 : s.heading;
    if (s.heading < 0) {
      for (const Move& m : lattice_.entry_moves(q_.start.heading_rad)) try_move(s, m, from, visit);
    } else {
      for (const Move& m : lattice_.moves(s.heading)) try_move(s, m, from, visit);
    }
  }

 private:
  template <class Visit>
  void try_move(const State& s, const Move& m, int from, Visit& visit) const {
    const Vec2 mid = s.position_m + m.mid_m;
    const Vec2 end = s.position_m + m.end_m;
    const Field& f = *q_.field;
    const auto inside = [&](Vec2 p) {
      return p.x >= kEdgeMargin_m && p.y >= kEdgeMargin_m && p.x <= f.size_m - kEdgeMargin_m &&
             p.y <= f.size_m - kEdgeMargin_m;
    };
    if (!inside(end) || !inside(mid)) return;
    const double t_mid = s.time_s + 0.5 * m.duration_s;
    const double t_end = s.time_s + m.duration_s;
    for (const SegmentRef r : index_.near(s.position_m)) {
      const MovingObstacle& o = q_.obstacles[r.obstacle];
      if (!o.segment_clear_of(r.segment, s.position_m, s.time_s, mid, t_mid) ||
          !o.segment_clear_of(r.segment, mid, t_mid, end, t_end)) {
        return;
      }
    }
    State next;
    next.position_m = end;
    next.time_s = t_end;
    next.heading = std::int8_t(m.to_heading);
    next.leg = s.leg;
    while (next.leg < q_.targets.size()) {
      const Vec2 target = q_.targets[next.leg];
      if (segment_distance(target, s.position_m, mid) > q_.acceptance_radius_m &&
          segment_distance(target, mid, end) > q_.acceptance_radius_m) {
        break;
      }
      ++next.leg;
    }
    intervals_.compute(end, q_.obstacles, index_.near(end));
    const auto interval = intervals_.index_of(t_end);
    if (!interval) return;  // only at the rounding edge of an obstacle's passage
    next.interval = std::int16_t(std::min(*interval, 0x1fff));
    // Rules of the air: of two plans equal in time, the one that turns right. Without it the
    // two UAVs of an exact head-on mirror each other's choices and turn into each other.
    const bool left = from >= 0 && m.to_heading == (from + KinematicLattice::kHeadings - 1) %
                                                       KinematicLattice::kHeadings;
    visit(next, m.duration_s + (left ? kLeftTurnCost_s : 0.0));
  }

  const SippQuery& q_;
  const KinematicLattice& lattice_;
  const ObstacleIndex& index_;
  SafeIntervals& intervals_;    // scratch, reused by every move
  std::vector<double> tail_m_;  // straight distance from targets[i] to the mission's end
};

struct SippScratch {
  SearchWorkspace<SippState> search;
  ObstacleIndex index;
  SafeIntervals intervals;
};

}  // namespace

SippPlan SippSearch::plan(const SippQuery& query) {
  SippScratch& scratch = thread_scratch<SippScratch>();
  const KinematicLattice lattice(query.spec, query.step_s);
  // Every move is shorter than this: a decision step, or a heading step's turn if longer.
  const double longest_move_s = std::max(
      query.step_s, (2.0 * kPi / KinematicLattice::kHeadings) / query.spec.max_turn_rate_rad_s);
  scratch.index.build(query.obstacles, query.field->size_m,
                      query.spec.speed_mps * longest_move_s + 1.0);
  const SippSpace space(query, lattice, scratch.index, scratch.intervals);
  SippState start;
  start.position_m = query.start.position;
  const auto found = best_first_search(space, start, query.node_limit, scratch.search);
  SippPlan out;
  out.outcome = found.outcome;
  out.complete = found.outcome == SearchOutcome::kFound;
  out.nodes_expanded = found.nodes_expanded;
  if (found.path.size() > 1) out.states.assign(found.path.begin() + 1, found.path.end());
  return out;
}

SippPlan SippSearch::plan_or_relax(const SippQuery& query, std::span<MovingObstacle> obstacles) {
  SippPlan best = plan(query);
  if (best.outcome == SearchOutcome::kFound) return best;
  std::size_t nodes = best.nodes_expanded;
  for (const double share : {0.5, 0.25}) {
    for (auto& o : obstacles) o.scale(share);
    SippPlan relaxed = plan(query);
    for (auto& o : obstacles) o.scale(1.0 / share);
    nodes += relaxed.nodes_expanded;
    if (relaxed.outcome == SearchOutcome::kFound) {
      relaxed.outcome = SearchOutcome::kExhausted;  // reported as a fallback with its path
      relaxed.nodes_expanded = nodes;
      return relaxed;
    }
    best = std::move(relaxed);
  }
  best.nodes_expanded = nodes;
  return best;
}

}  // namespace uavca
