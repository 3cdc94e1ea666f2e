#include "planners/astar/astar_planner.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <utility>
#include <vector>

#include "core/angle.hpp"
#include "plan/best_first_search.hpp"
#include "plan/thread_scratch.hpp"
#include "planners/astar/danger_grid.hpp"
#include "planners/astar/heuristics.hpp"
#include "world/kinematics.hpp"

namespace uavca {

namespace {

constexpr int kHeadings = 8;

// The time step of a moment of the plan, for the dangerous grids and the closed list (SPEC 4).
int time_step(double elapsed_s, double step_s) { return int(elapsed_s / step_s + 0.5); }

// Which cells a search may enter: inside the edge margin only the goal, and moves that come no
// nearer the edge (a UAV already in the margin must be able to leave it, never to go deeper).
class EdgeMargin {
 public:
  EdgeMargin(const Field& field, Cell goal, int margin_cells)
      : field_(field), goal_(goal), margin_(margin_cells), cells_(field.cells_per_side()) {}

  [[nodiscard]] bool searchable(Cell from, Cell to) const {
    if (to == goal_) return true;
    if (!field_.in_grid(to)) return false;
    const int depth = edge_depth(to);
    return depth >= margin_ || depth >= edge_depth(from);
  }

 private:
  [[nodiscard]] int edge_depth(Cell c) const {
    return std::min({c.ix, c.iy, cells_ - 1 - c.ix, cells_ - 1 - c.iy});
  }

  const Field& field_;
  Cell goal_;
  int margin_;
  int cells_;
};

// A node of the search: a cell, the heading it was entered with, and the time since the plan
// began (continuous: a diagonal move takes sqrt 2 times a straight one at constant speed).
struct SpaceTimeState {
  Cell cell;
  int heading = 0;
  double elapsed_s = 0.0;
  int step = 0;  // elapsed_s rounded to the time step (SPEC 4), kept to save recomputing it
  // Where the UAV is at the node, for the swept rule: the cell's centre, but at the start (the
  // UAV's own position) and at the goal (the waypoint itself).
  Vec2 position_m;
};

class SpaceTimeGrid {
 public:
  using State = SpaceTimeState;

  SpaceTimeGrid(const Field& field, const DangerGrid& danger, Vec2 goal_m, double step_s,
                double speed_mps, HeuristicKind kind, const AstarParams& params)
      : field_(field),
        danger_(danger),
        goal_(field.cell_of(goal_m)),
        goal_m_(goal_m),
        step_s_(step_s),
        speed_mps_(speed_mps),
        kind_(kind),
        params_(params),
        cells_(field.cells_per_side()),
        edges_(field, goal_, params.edge_margin_cells) {}

  [[nodiscard]] int step_of(double elapsed_s) const { return time_step(elapsed_s, step_s_); }

  [[nodiscard]] std::uint64_t key(const State& s) const {
    return (std::uint64_t(std::uint32_t(s.step)) << 35) |
           (std::uint64_t(std::uint32_t(s.cell.ix) & 0xFFFF) << 19) |
           (std::uint64_t(std::uint32_t(s.cell.iy) & 0xFFFF) << 3) | std::uint64_t(s.heading);
  }

  [[nodiscard]] bool is_goal(const State& s) const { return s.cell == goal_; }

  [[nodiscard]] double heuristic(const State& s) const {
    if (kind_ == HeuristicKind::kZero) return 0.0;
    const auto intruders = danger_.at(s.step);
    return kind_ == HeuristicKind::kConservative
               ? conservative_heuristic(s.cell, s.heading, goal_, intruders, params_)
               : aggressive_heuristic(s.cell, s.heading, goal_, intruders, cells_, params_);
  }

  // Straight first, then the right turn, then the left: a fixed order, and one that settles
  // ties the same way in every UAV's own frame (so two UAVs meeting head-on both go right).
  template <class Visit>
  void for_each_successor(const State& s, Visit&& visit) const {
    const int from_step = s.step;
    for (const int turn : {0, 1, -1}) {
      const int heading = (s.heading + turn + kHeadings) % kHeadings;
      const Cell off = heading_offset(heading);
      const Cell next{s.cell.ix + off.ix, s.cell.iy + off.iy};
      if (!edges_.searchable(s.cell, next)) continue;
      const double length_cells = (off.ix != 0 && off.iy != 0) ? std::numbers::sqrt2 : 1.0;
      if (danger_.rule().model == DangerModel::kSwept) {
        // The move as flown: from where the UAV is to the next cell's centre (or the waypoint),
        // taking as long as that distance does.
        const Vec2 to_m = next == goal_ ? goal_m_ : field_.center_of(next);
        const double elapsed = s.elapsed_s + distance(s.position_m, to_m) / speed_mps_;
        if (danger_.sweep_blocked(s.position_m, s.elapsed_s, to_m, elapsed)) continue;
        visit(State{next, heading, elapsed, step_of(elapsed), to_m}, length_cells);
        continue;
      }
      const double elapsed = s.elapsed_s + length_cells * field_.cell_m / speed_mps_;
      const State n{next, heading, elapsed, step_of(elapsed), {}};
      if (danger_.move_blocked(s.cell, from_step, next, n.step)) continue;
      visit(n, length_cells);
    }
  }

 private:
  const Field& field_;
  const DangerGrid& danger_;
  Cell goal_;
  Vec2 goal_m_;
  double step_s_;
  double speed_mps_;
  HeuristicKind kind_;
  const AstarParams& params_;
  int cells_;
  EdgeMargin edges_;
};

// The flyable form's node: where the UAV is and how it heads, exactly as its kinematics fly
// there, after a whole number of decision steps (or, at the goal, part of one more).
struct FlownState {
  Vec2 position_m;
  double heading_rad = 0.0;
  double elapsed_s = 0.0;
  int step = 0;
  Cell cell;
  bool at_goal = false;
  bool by_shot = false;  // the goal, reached from the parent by the shot (FlyableSpace::shot)
};

// The search of the flyable form: from the UAV's own pose, each move one decision step flown
// straight or turning either way at the turn-rate limit (world/kinematics.hpp's arc, so a chain
// of moves is what the UAV flies), and a last straight run onto the waypoint once it is within
// one move's length. The closed list keys a node by its cell, its heading to 1/16 of a turn and
// its time step, as hybrid A* does (Dolgov et al. 2008): two nodes in the same cell, heading
// and step are taken as one. The heuristics and the dangerous grids are the grid form's, read
// at the node's cell, with the node's own heading as the move's direction.
class FlyableSpace {
 public:
  using State = FlownState;
  static constexpr int kSectors = 16;
  static constexpr bool kKeepsGeneratedGoal = true;

  FlyableSpace(const Field& field, const DangerGrid& danger, Vec2 goal_m, double step_s,
               const UavSpec& spec, HeuristicKind kind, const AstarParams& params,
               std::span<const Track> intruders, std::vector<Duty> duties, double start_heading_rad)
      : intruders_(intruders),
        duties_(std::move(duties)),
        ruled_(std::any_of(duties_.begin(), duties_.end(),
                           [](Duty d) { return d == Duty::kGiveWay || d == Duty::kStandOn; })),
        start_heading_rad_(start_heading_rad),
        field_(field),
        danger_(danger),
        goal_(field.cell_of(goal_m)),
        goal_m_(goal_m),
        step_s_(step_s),
        spec_(spec),
        move_m_(spec.speed_mps * step_s),
        move_cells_(move_m_ / field.cell_m),
        turn_rad_(spec.max_turn_rate_rad_s * step_s),
        kind_(kind),
        rules_price_(kind == HeuristicKind::kConservative ? params.rules_cells_per_m
                     : kind == HeuristicKind::kAggressive ? params.aggressive_rules_cells_per_m
                                                          : 0.0),
        params_(params),
        cells_(field.cells_per_side()),
        edges_(field, goal_, params.edge_margin_cells) {}

  [[nodiscard]] State start(const Pose& own) const {
    return {own.position,
            own.heading_rad,
            0.0,
            0,
            field_.cell_of(own.position),
            distance(own.position, goal_m_) == 0.0};
  }

  [[nodiscard]] std::uint64_t key(const State& s) const {
    const auto sector =
        std::uint64_t(std::lround(wrap_two_pi(s.heading_rad) / (2.0 * kPi / kSectors))) % kSectors;
    return (std::uint64_t(std::uint32_t(s.step)) << 37) | (std::uint64_t(s.at_goal) << 36) |
           (std::uint64_t(std::uint32_t(s.cell.ix) & 0xFFFF) << 20) |
           (std::uint64_t(std::uint32_t(s.cell.iy) & 0xFFFF) << 4) | sector;
  }

  [[nodiscard]] bool is_goal(const State& s) const { return s.at_goal; }

  [[nodiscard]] double heuristic(const State& s) const {
    if (kind_ == HeuristicKind::kZero) return 0.0;
    const auto intruders = danger_.at(s.step);
    const Vec2 velocity = heading_unit(s.heading_rad) * spec_.speed_mps;
    // Only a UAV that stands on reads how far left it has turned.
    const double left = ruled_ ? left_turn_rad(s.position_m, s.heading_rad) : 0.0;
    return kind_ == HeuristicKind::kConservative
               ? conservative_heuristic(s.cell, velocity, left, goal_, intruders, duties_, params_)
               : aggressive_heuristic(s.cell, velocity, left, goal_, intruders, duties_, cells_,
                                      params_);
  }

  // Straight first, then right, then left, as the grid form; then, at every shot_every_steps-th
  // step, the shot.
  template <class Visit>
  void for_each_successor(const State& s, Visit&& visit) const {
    if (s.at_goal) return;
    const Pose pose{s.position_m, s.heading_rad};
    if (can_run_onto_goal(s)) {
      if (const auto run = run_onto_goal(s)) visit(run->first, run->second);
    }
    for (const int turn : {0, 1, -1}) {
      const double heading = s.heading_rad + turn * turn_rad_;
      const Vec2 end = fly_tick(pose, spec_, heading, step_s_).pose.position;
      const Cell cell = field_.cell_of(end);
      if (!field_.contains(end) || !edges_.searchable(s.cell, cell)) continue;
      const double elapsed = s.elapsed_s + step_s_;
      // Checked as two chords of the arc (each within 6 cm of it at 22 deg/s).
      const Vec2 mid = fly_tick(pose, spec_, s.heading_rad + 0.5 * turn * turn_rad_, 0.5 * step_s_)
                           .pose.position;
      if (blocked(s, mid, end, elapsed)) continue;
      visit(State{end, wrap_two_pi(heading), elapsed, s.step + 1, cell, false},
            move_cells_ + rules_cost(s, end, elapsed, heading));
    }
    // Under the rules of the air too, each of its moves priced by them (rules_cost): without
    // it the search under the rules ran out of budget in 36 % (conservative) and 57 %
    // (aggressive) of the plans among 16 UAVs in 500 m.
    if (params_.shot_every_steps > 0 && ++expanded_ > std::size_t(params_.shot_after_nodes) &&
        s.step % params_.shot_every_steps == 0 && distance(s.position_m, goal_m_) > move_m_) {
      double cost = 0.0;
      if (const auto goal = shot(s, [&](const State&, double c) { cost += c; })) {
        visit(*goal, cost);
      }
    }
  }

  // The poses the shot from `from` flies through, one a decision step, the waypoint last.
  [[nodiscard]] std::vector<Vec2> shot_poses(const State& from) const {
    std::vector<Vec2> poses;
    (void)shot(from, [&](const State& s, double) { poses.push_back(s.position_m); });
    return poses;
  }

 private:
  [[nodiscard]] int step_of(double elapsed_s) const { return time_step(elapsed_s, step_s_); }

  // The analytic expansion of hybrid A* (Dolgov et al. 2008): from s, the UAV flies as its
  // guidance does onto the waypoint, each decision step turning toward it at up to the turn
  // rate, until the straight run onto it. Each move is checked and priced as the search's own
  // are and passed to on_move with its cost; the goal state it ends in, if no move is blocked
  // (and the waypoint is not inside the turn circle, where pursuit would orbit). A successor
  // like any other: the goal is accepted only when popped with the least f, so the heuristic
  // still chooses among the paths, but the last free stretch is not searched node by node.
  template <class OnMove>
  [[nodiscard]] std::optional<State> shot(const State& from, OnMove&& on_move) const {
    State s = from;
    const int moves = int(distance(s.position_m, goal_m_) / move_m_) + int(kPi / turn_rad_) + 2;
    for (int k = 0; k < moves; ++k) {
      if (can_run_onto_goal(s)) {
        auto run = run_onto_goal(s);
        if (!run) return std::nullopt;
        run->first.by_shot = true;
        on_move(run->first, run->second);
        return run->first;
      }
      const double bearing = heading_of(goal_m_ - s.position_m);
      const Pose pose{s.position_m, s.heading_rad};
      const FlownTick tick = fly_tick(pose, spec_, bearing, step_s_);
      const Vec2 end = tick.pose.position;
      const Cell cell = field_.cell_of(end);
      if (!field_.contains(end) || !edges_.searchable(s.cell, cell)) return std::nullopt;
      const double elapsed = s.elapsed_s + step_s_;
      const Vec2 mid =
          fly_tick(pose, spec_, s.heading_rad + 0.5 * tick.turn_rate_rad_s * step_s_, 0.5 * step_s_)
              .pose.position;
      if (blocked(s, mid, end, elapsed)) return std::nullopt;
      const State next{end, tick.pose.heading_rad, elapsed, s.step + 1, cell, false};
      on_move(next, move_cells_ + rules_cost(s, end, elapsed, tick.pose.heading_rad));
      s = next;
    }
    return std::nullopt;
  }

  // Whether s is within one move of the waypoint with a heading that can turn onto it within
  // that move: then the last move is the straight run onto it.
  [[nodiscard]] bool can_run_onto_goal(const State& s) const {
    return distance(s.position_m, goal_m_) <= move_m_ &&
           std::abs(wrap_pi(heading_of(goal_m_ - s.position_m) - s.heading_rad)) <= turn_rad_;
  }

  // The straight run onto the waypoint from s (can_run_onto_goal), as the goal state and its
  // cost; nullopt if the dangerous grids block it.
  [[nodiscard]] std::optional<std::pair<State, double>> run_onto_goal(const State& s) const {
    const double to_goal = distance(s.position_m, goal_m_);
    const double elapsed = s.elapsed_s + to_goal / spec_.speed_mps;
    if (blocked(s, (s.position_m + goal_m_) * 0.5, goal_m_, elapsed)) return std::nullopt;
    const double heading = heading_of(goal_m_ - s.position_m);
    return std::pair{State{goal_m_, heading, elapsed, step_of(elapsed), goal_, true},
                     to_goal / field_.cell_m + rules_cost(s, goal_m_, elapsed, heading)};
  }

  // Whether the move from s through `mid` (flown halfway through it) to `end`, ending at
  // `end_s`, is blocked by the dangerous grids.
  [[nodiscard]] bool blocked(const State& s, Vec2 mid, Vec2 end, double end_s) const {
    if (danger_.rule().model == DangerModel::kSwept) {
      const double mid_s = 0.5 * (s.elapsed_s + end_s);
      return danger_.sweep_blocked(s.position_m, s.elapsed_s, mid, mid_s) ||
             danger_.sweep_blocked(mid, mid_s, end, end_s);
    }
    return danger_.move_blocked(s.cell, s.step, field_.cell_of(end), step_of(end_s));
  }

  // How far a heading at `position` has turned left, for a UAV that stands on: left of the
  // plan's start heading, but no farther left than the waypoint's bearing from there counts
  // beyond stand_on_left_rad. Standing on is holding course to the waypoint: measured from the
  // start heading alone, a UAV that had turned right (for an intruder it kept clear of, or
  // one that had passed) could turn back to its waypoint only by swinging wide or looping.
  [[nodiscard]] double left_turn_rad(Vec2 position, double heading) const {
    const double of_start = -wrap_pi(heading - start_heading_rad_);
    const double of_waypoint = -wrap_pi(heading - heading_of(goal_m_ - position));
    return std::min(of_start, of_waypoint + params_.stand_on_left_rad);
  }

  // What the rules of the air add to a move's cost (in cells): for every intruder it gives way
  // to, rules_price_ for each metre the move goes the wrong way round it; while it stands on
  // for one, the same for each radian its heading has turned left (left_turn_rad) beyond
  // stand_on_left_rad, times a move's length. In the cost, not the heuristic: the heuristic's
  // factors multiply distances far larger than any one move, so a side priced there is
  // outweighed by how near a node is.
  [[nodiscard]] double rules_cost(const State& s, Vec2 end, double end_s, double heading) const {
    if (!ruled_) return 0.0;
    double wrong_m = 0.0;
    bool standing_on = false;
    for (std::size_t i = 0; i < intruders_.size(); ++i) {
      const Track& t = intruders_[i];
      if (duties_[i] == Duty::kGiveWay) {
        wrong_m += wrong_way_round_m(s.position_m, end, t.position_m + t.velocity_mps * s.elapsed_s,
                                     t.position_m + t.velocity_mps * end_s, params_.rules_range_m);
      } else if (duties_[i] == Duty::kStandOn) {
        standing_on = true;
      }
    }
    if (standing_on) {
      wrong_m += std::max(0.0, left_turn_rad(end, heading) - params_.stand_on_left_rad) * move_m_;
    }
    return rules_price_ * wrong_m;
  }

  std::span<const Track> intruders_;
  std::vector<Duty> duties_;  // toward each intruder, in the order of intruders_
  bool ruled_;                // whether any duty is one of the rules'
  double start_heading_rad_;
  const Field& field_;
  const DangerGrid& danger_;
  Cell goal_;
  Vec2 goal_m_;
  double step_s_;
  UavSpec spec_;
  double move_m_;
  double move_cells_;
  double turn_rad_;
  HeuristicKind kind_;
  double rules_price_;  // cells a metre the wrong way round (the heuristic's own)
  const AstarParams& params_;
  int cells_;
  EdgeMargin edges_;
  mutable std::size_t expanded_ = 0;
};

int nearest_heading_index(double heading_rad) {
  return int(std::lround(wrap_two_pi(heading_rad) / (kPi / 4.0))) % kHeadings;
}

// The search's memory, reused from one re-plan to the next by every A* planner on the thread.
struct AstarScratch {
  SearchWorkspace<SpaceTimeState> search;
};
struct FlyableScratch {
  SearchWorkspace<FlownState> search;
};

// The dangerous grids' cells of the steps a plan reaches, for the trace.
template <class State>
CellsByStep explained(const DangerGrid& danger, const std::vector<State>& path, int steps) {
  CellsByStep out;
  if (steps <= 0 || path.empty()) return out;
  const int last_step = std::min(path.back().step, steps - 1);
  for (int k = 0; k <= last_step; ++k) out.add_step(danger.blocked_cells(k));
  return out;
}

}  // namespace

AstarPlanner::AstarPlanner(HeuristicKind kind, const AstarParams& params)
    : kind_(kind), params_(params) {}

PlanResult AstarPlanner::plan(const PlanRequest& request) {
  const Field& field = *request.field;
  const DangerRule rule{params_.danger_model, params_.danger_radius_cells,
                        params_.danger_clearance_m};
  if (params_.motion == Motion::kFlyable) return plan_flyable(request, rule);
  const DangerGrid danger(field, request.intruders, request.step_s, rule);
  const SpaceTimeGrid space(field, danger, request.goal_m, request.step_s, request.spec.speed_mps,
                            kind_, params_);
  const SpaceTimeState start{field.cell_of(request.own.position),
                             nearest_heading_index(request.own.heading_rad), 0.0, 0,
                             request.own.position};
  const auto search = best_first_search(space, start, std::size_t(params_.node_budget),
                                        thread_scratch<AstarScratch>().search);

  PlanResult result;
  result.nodes_expanded = search.nodes_expanded;
  result.status = to_plan_status(search.outcome);
  // The UAV's own cell is where it is now. A found path ends at the waypoint itself; a partial
  // one (fallback) at the most promising cell the search reached.
  const std::size_t last = search.path.size() - (result.status == PlanStatus::kPlanned ? 1 : 0);
  for (std::size_t i = 1; i < last; ++i) {
    result.path_m.push_back(field.center_of(search.path[i].cell));
  }
  if (result.status == PlanStatus::kPlanned) result.path_m.push_back(request.goal_m);
  result.dangerous_cells_by_step = explained(danger, search.path, request.explain_steps);
  return result;
}

std::vector<Duty> AstarPlanner::duties_of(const PlanRequest& request) {
  std::vector<HeldDuty> held;
  std::vector<Duty> duties;
  for (std::size_t i = 0; i < request.intruders.size(); ++i) {
    // The rules are a convention between aircraft that both keep it: toward one that shares no
    // intent, or follows no rules, this UAV only keeps clear.
    if (params_.rules_of_the_air == RulesOfTheAir::kOff || i >= request.intruder_intents.size() ||
        !request.intruder_intents[i].is_cooperative) {
      duties.push_back(Duty::kKeepClear);
      continue;
    }
    Duty now = duty_toward(request.own, request.own_velocity_mps, request.intruders[i],
                           params_.duty_margin_rad);
    // The rules are for aircraft converging "so as to involve risk of collision" (COLREG 15):
    // one whose closest approach misses by more than rules_miss_m is only kept clear of.
    const double miss =
        closest_approach({request.own.position, request.own_velocity_mps}, request.intruders[i])
            .miss_distance_m;
    if (now != Duty::kNone && miss > params_.rules_miss_m) now = Duty::kKeepClear;
    Duty duty = now;
    if (i < request.intruder_ids.size()) {
      const std::uint64_t id = request.intruder_ids[i];
      const auto it = std::find_if(held_.begin(), held_.end(), [&](const HeldDuty& h) {
        return h.intruder_id == id && request.now_s - h.seen_s <= params_.duty_memory_s;
      });
      if (it != held_.end() && (it->duty == Duty::kGiveWay || it->duty == Duty::kStandOn)) {
        duty = it->duty;
      }
      held.push_back({id, duty, request.now_s});
    }
    // Once the pair stops closing a UAV that gave way owes nothing more; one that stands on
    // keeps standing on while the other is in sight (it may still be turning behind it).
    duties.push_back(now == Duty::kNone && duty != Duty::kStandOn ? Duty::kNone : duty);
  }
  held_ = std::move(held);
  return duties;
}

PlanResult AstarPlanner::plan_flyable(const PlanRequest& request, const DangerRule& rule) {
  // The rules of the air: every intruder is kept the full clearance from, each passed on the
  // side this UAV's duty toward it says. One it stands on for is kept clear as fully as the
  // rest: the other gives way from a prediction of constant velocity, which a UAV that turns
  // onto its next leg, or round a third, does not hold to (with 5 m toward it, two UAVs
  // that both obeyed the rules collided, 1 run in 100 with just two of them).
  std::vector<Duty> duties = duties_of(request);
  const DangerGrid danger(*request.field, request.intruders, request.step_s, rule);
  const FlyableSpace space(*request.field, danger, request.goal_m, request.step_s, request.spec,
                           kind_, params_, request.intruders, std::move(duties),
                           request.own.heading_rad);
  const auto search =
      best_first_search(space, space.start(request.own), std::size_t(params_.node_budget),
                        thread_scratch<FlyableScratch>().search);
  PlanResult result;
  result.nodes_expanded = search.nodes_expanded;
  result.status = to_plan_status(search.outcome);
  // The poses flown to, one a decision step; a found path's last is the waypoint itself (after
  // the shot's own poses, if it was reached by the shot).
  for (std::size_t i = 1; i < search.path.size(); ++i) {
    if (search.path[i].by_shot) {
      const auto poses = space.shot_poses(search.path[i - 1]);
      result.path_m.insert(result.path_m.end(), poses.begin(), poses.end());
    } else {
      result.path_m.push_back(search.path[i].position_m);
    }
  }
  result.dangerous_cells_by_step = explained(danger, search.path, request.explain_steps);
  return result;
}

}  // namespace uavca
