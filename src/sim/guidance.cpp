#include "sim/guidance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/angle.hpp"

namespace uavca {

double heading_to(const Pose& pose, Vec2 target) {
  const Vec2 d = target - pose.position;
  if (norm2(d) == 0.0) return pose.heading_rad;
  return heading_of(d);
}

double PathPursuit::command(const Pose& pose, double lookahead_m) {
  if (path_.empty()) return pose.heading_rad;
  if (path_.size() == 1) return heading_to(pose, path_.front());
  // 1) project the UAV on the path, from its current segment on, over the segments that start
  // within three look-aheads along it: a path that loops back near itself (a space-time plan
  // that circles to let an intruder by: 82 m round at the thesis's turn radius) must be flown
  // round the loop, not cut across it.
  double best_d2 = std::numeric_limits<double>::infinity();
  std::size_t best_seg = progress_;
  double best_s = 0.0;
  double along = 0.0;
  for (std::size_t i = progress_; i + 1 < path_.size() && along <= 3.0 * lookahead_m;
       along += distance(path_[i], path_[i + 1]), ++i) {
    const Vec2 a = path_[i];
    const Vec2 ab = path_[i + 1] - a;
    const double len2 = norm2(ab);
    const double s = len2 > 0.0 ? std::clamp(dot(pose.position - a, ab) / len2, 0.0, 1.0) : 0.0;
    const double d2 = norm2(pose.position - (a + ab * s));
    if (d2 < best_d2) {
      best_d2 = d2;
      best_seg = i;
      best_s = s;
    }
  }
  progress_ = best_seg;
  // 2) walk the look-ahead distance along the path from there
  double remaining = lookahead_m;
  Vec2 point = path_[best_seg] + (path_[best_seg + 1] - path_[best_seg]) * best_s;
  for (std::size_t i = best_seg; i + 1 < path_.size(); ++i) {
    const Vec2 to = path_[i + 1];
    const double left = distance(point, to);
    if (left >= remaining) {
      point = point + (to - point) * (remaining / left);
      return heading_to(pose, point);
    }
    remaining -= left;
    point = to;
  }
  return heading_to(pose, path_.back());
}

namespace {

// Chords of an arc a decision step.
constexpr int kArcChordsPerStep = 2;
// Below this half-angle (rad) sin(x)/x is its series, 1 - x^2/6, to rounding.
constexpr double kSincSeries = 1e-4;

}  // namespace

std::vector<Vec2> command_path(const VelocityCommand& command, const Pose& own, double speed_mps,
                               double step_s, Vec2 goal_m) {
  std::vector<Vec2> path;
  switch (command.kind) {
    case VelocityCommand::Kind::kToGoal:
      break;
    case VelocityCommand::Kind::kHeading: {
      const Vec2 step_m = heading_unit(command.heading_rad) * (speed_mps * step_s);
      const auto steps = std::lround(command.hold_s / step_s);
      for (long i = 1; i <= steps; ++i) path.push_back(own.position + step_m * double(i));
      break;
    }
    case VelocityCommand::Kind::kTurn: {
      const double rate = command.turn_rate_rad_s;
      if (rate == 0.0) {
        // Straight on: a step's travel along the heading, times the steps held.
        path.push_back(own.position + heading_unit(own.heading_rad) * (speed_mps * step_s) *
                                          (command.hold_s / step_s));
        break;
      }
      // The chord from the start to time t of a turn at a constant rate points half the turn
      // round and is 2 sin(rate t / 2) / rate long: speed t sinc(rate t / 2).
      const double duration_s = command.hold_s;
      const int n = std::max(1, int(std::ceil(duration_s / step_s * kArcChordsPerStep - 1e-9)));
      for (int i = 1; i <= n; ++i) {
        const double t = duration_s * i / n;
        const double half = 0.5 * rate * t;
        const double sinc =
            std::abs(half) < kSincSeries ? 1.0 - half * half / 6.0 : std::sin(half) / half;
        path.push_back(own.position +
                       heading_unit(own.heading_rad + half) * (speed_mps * t * sinc));
      }
      break;
    }
  }
  path.push_back(goal_m);
  return path;
}

double guard_field(const Field& field, const Pose& pose, double commanded_rad,
                   double turn_radius_m) {
  // A few metres beyond the turn radius: the guard acts at tick boundaries, 0.5 m apart.
  constexpr double kSlack_m = 3.0;
  const double reach = turn_radius_m + kSlack_m;
  const Vec2 p = pose.position;
  const Vec2 current = heading_unit(pose.heading_rad);
  // A corner needs more room: a UAV heading into it must come about by up to 180 degrees, two
  // turn radii, and turning away from one wall must not carry it into the other.
  {
    const double corner_reach = 2.0 * turn_radius_m + kSlack_m;
    const Vec2 nx = p.x < corner_reach ? Vec2{1, 0}
                                       : (field.size_m - p.x < corner_reach ? Vec2{-1, 0} : Vec2{});
    const Vec2 ny = p.y < corner_reach ? Vec2{0, 1}
                                       : (field.size_m - p.y < corner_reach ? Vec2{0, -1} : Vec2{});
    if (norm2(nx) > 0.0 && norm2(ny) > 0.0 && dot(current, nx) < 0.0 && dot(current, ny) < 0.0) {
      return heading_of(nx + ny);
    }
  }
  std::vector<Vec2> walls;  // inward normals of the walls within reach
  if (p.x < reach) walls.push_back({1, 0});
  if (field.size_m - p.x < reach) walls.push_back({-1, 0});
  if (p.y < reach) walls.push_back({0, 1});
  if (field.size_m - p.y < reach) walls.push_back({0, -1});
  if (walls.empty()) return commanded_rad;
  Vec2 inward;
  for (const Vec2 n : walls) inward += n;
  inward = inward / norm(inward);

  // Along the wall, leaning a little inward: in a corner, away from the other wall; elsewhere
  // the way closest to `u`.
  const auto along = [&](Vec2 n, Vec2 u) {
    Vec2 t{n.y, -n.x};
    if (walls.size() > 1 ? dot(t, inward) < 0.0 : dot(t, u) < 0.0) t = -t;
    return heading_of(t + n * 0.5);
  };
  // The wall that `u` heads at most directly, if it heads at any.
  const auto approached = [&](Vec2 u) -> const Vec2* {
    const Vec2* worst = nullptr;
    for (const Vec2& n : walls) {
      if (dot(u, n) < 0.0 && (worst == nullptr || dot(u, n) < dot(u, *worst))) worst = &n;
    }
    return worst;
  };
  if (const Vec2* n = approached(current)) return along(*n, current);
  const Vec2 commanded = heading_unit(commanded_rad);
  if (const Vec2* n = approached(commanded)) return along(*n, commanded);
  // The kinematics turn the short way; if that sweeps through "outward", go round inward.
  const double turn = wrap_pi(commanded_rad - pose.heading_rad);
  for (const Vec2 n : walls) {
    const double to_outward = wrap_pi(heading_of(-n) - pose.heading_rad);
    if ((turn > 0.0 && to_outward > 0.0 && to_outward < turn) ||
        (turn < 0.0 && to_outward < 0.0 && to_outward > turn)) {
      return heading_of(inward);
    }
  }
  return commanded_rad;
}

}  // namespace uavca
