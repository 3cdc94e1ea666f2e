#include "sim/crash_judge.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>

namespace uavca {

std::vector<PairSeparation> CrashJudge::close_pairs(const TickMotion& motion, double floor_m) {
  if (separation_ != Separation::kHaversine) {
    return tick_close_pairs(rule_, motion, floor_m, least_m_);
  }
  // The haversine is within a few parts in 10^5 of the local metres (the course geodesy's
  // latitude is 111,200 m a degree, the sphere's 111,195): the broad phase finds every pair it
  // could put inside, and each is measured again by it. The least separation too: the broad
  // phase keeps the local metres' own, and the pairs near it are measured again.
  const double reach_m =
      std::max(floor_m, std::isfinite(planar_least_m_) ? planar_least_m_ : 0.0) * 1.001 + 0.01;
  auto pairs = tick_close_pairs(rule_, motion, reach_m, planar_least_m_);
  for (auto& [pair, d] : pairs) {
    // The motion's UAVs come in index order.
    const auto at = [&](std::size_t uav) {
      const auto k = std::lower_bound(motion.uav.begin(), motion.uav.end(), uav);
      return motion.end_m[std::size_t(k - motion.uav.begin())];
    };
    d = earth_.distance_m(at(pair.first), at(pair.second));
    least_m_ = std::min(least_m_, d);
  }
  return pairs;
}

namespace {

// Two UAVs closer than the crash distance over a tick (SPEC 5's default).
class DistanceJudge final : public CrashJudge {
 public:
  DistanceJudge(const SimParams& sim, const TestbedGeometry& earth)
      : CrashJudge(CrashRule::kDistance, sim.separation, earth), crash_m_(sim.crash_distance_m) {}

  TickVerdict over_tick(const TickMotion& motion) override {
    TickVerdict out;
    for (const auto& [pair, d] : close_pairs(motion, crash_m_)) {
      if (d < crash_m_) out.crashes.push_back({pair.first, pair.second, d});
    }
    return out;
  }

 private:
  double crash_m_;
};

// The thesis's grid rule: two UAVs in one cell at a decision step, or two that swapped cells
// since the last one.
class CellJudge final : public CrashJudge {
 public:
  CellJudge(const SimParams& sim, const TestbedGeometry& earth)
      : CrashJudge(CrashRule::kCell, sim.separation, earth) {}

  // Rather than testing every pair, the UAVs are sorted by (cell, index) and by (last cell,
  // cell, index): a cell's UAVs are then one run of the first list, and the UAVs that moved
  // from cell B to cell A one run of the second, to be matched with each that moved from A to
  // B. The pairs are then taken in the all-pairs loop's order.
  std::vector<PairContact> at_step(std::span<const CellVisit> uavs) override {
    struct Moved {
      Cell from;
      Cell to;
      std::size_t index = 0;  // into uavs
    };
    const auto key = [](Cell c) { return std::pair(c.ix, c.iy); };
    const auto moved_less = [&](const Moved& a, const Moved& b) {
      return std::tuple(key(a.from), key(a.to), a.index) <
             std::tuple(key(b.from), key(b.to), b.index);
    };
    std::vector<Moved> now_cells;
    std::vector<Moved> moves;
    for (std::size_t k = 0; k < uavs.size(); ++k) {
      const CellVisit& u = uavs[k];
      now_cells.push_back({u.cell, u.cell, k});
      if (!(u.cell == u.last_cell)) moves.push_back({u.last_cell, u.cell, k});
    }
    std::sort(now_cells.begin(), now_cells.end(), moved_less);
    std::sort(moves.begin(), moves.end(), moved_less);

    std::vector<std::pair<std::size_t, std::size_t>> pairs;
    for (std::size_t a = 0; a < now_cells.size(); ++a) {
      for (std::size_t b = a + 1; b < now_cells.size() && now_cells[b].to == now_cells[a].to; ++b) {
        pairs.emplace_back(now_cells[a].index, now_cells[b].index);
      }
    }
    for (const Moved& m : moves) {
      // Those that moved the other way: from m's cell to its last one.
      const Moved reverse{m.to, m.from, 0};
      for (auto it = std::lower_bound(moves.begin(), moves.end(), reverse, moved_less);
           it != moves.end() && it->from == m.to && it->to == m.from; ++it) {
        if (m.index < it->index) pairs.emplace_back(m.index, it->index);
      }
    }
    std::sort(pairs.begin(), pairs.end());
    std::vector<PairContact> out;
    for (const auto& [i, j] : pairs) {
      out.push_back({uavs[i].uav, uavs[j].uav, distance(uavs[i].position_m, uavs[j].position_m)});
    }
    return out;
  }

  // No crash between decision steps; the ticks only lower the least separation.
  TickVerdict over_tick(const TickMotion& motion) override {
    (void)close_pairs(motion, 0.0);
    return {};
  }
};

// AU_UAV_ROS's evaluator: at every update, the waypoints reached, then every pair of the planes
// alive before it, a conflict for each closer than the conflict distance and a collision for
// each closer than the crash distance (so a colliding pair is also a conflict), measured at the
// update.
class SampledJudge final : public CrashJudge {
 public:
  SampledJudge(const SimParams& sim, const DetectParams& detect, const TestbedGeometry& earth)
      : CrashJudge(CrashRule::kSampled, sim.separation, earth),
        crash_m_(sim.crash_distance_m),
        conflict_m_(detect.conflict_distance_m) {}

  TickVerdict over_tick(const TickMotion& motion) override {
    TickVerdict out;
    for (const auto& [pair, d] : close_pairs(motion, std::max(crash_m_, conflict_m_))) {
      if (d < conflict_m_) ++out.conflicts;
      if (d < crash_m_) out.crashes.push_back({pair.first, pair.second, d});
    }
    return out;
  }
  [[nodiscard]] bool conflicts_per_tick() const override { return true; }
  [[nodiscard]] bool waypoints_first() const override { return true; }

 private:
  double crash_m_;
  double conflict_m_;
};

}  // namespace

std::unique_ptr<CrashJudge> make_crash_judge(const SimParams& sim, const DetectParams& detect,
                                             const TestbedGeometry& earth) {
  switch (sim.crash_rule) {
    case CrashRule::kCell:
      return std::make_unique<CellJudge>(sim, earth);
    case CrashRule::kSampled:
      return std::make_unique<SampledJudge>(sim, detect, earth);
    case CrashRule::kDistance:
      break;
  }
  return std::make_unique<DistanceJudge>(sim, earth);
}

}  // namespace uavca
