#include "sim/guidance.hpp"

#include <algorithm>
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
  // 1) project the UAV on the path, from its current segment on
  double best_d2 = std::numeric_limits<double>::infinity();
  std::size_t best_seg = progress_;
  double best_s = 0.0;
  for (std::size_t i = progress_; i + 1 < path_.size(); ++i) {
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

double guard_field(const Field& field, const Pose& pose, double commanded_rad,
                   double turn_radius_m) {
  const Vec2 ahead = pose.position + heading_unit(commanded_rad) * turn_radius_m;
  if (field.contains(ahead)) return commanded_rad;
  return heading_to(pose, {0.5 * field.size_m, 0.5 * field.size_m});
}

}  // namespace uavca
