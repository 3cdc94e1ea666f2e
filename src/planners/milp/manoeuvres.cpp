#include "planners/milp/manoeuvres.hpp"

#include <algorithm>
#include <cmath>

#include "core/angle.hpp"

namespace uavca {
namespace {

// Turns flown at this share of the rate: the polygons stand in for the circles, and a turn at
// the full rate from the current velocity (on the speed circle) to the polygon's inner circle
// would not fit the inscribed turn polygon.
constexpr double kRateShare = 0.9;
// Steps a turn is held before the candidate flies straight (the horizon's length is added).
constexpr int kTurnSteps[] = {1, 2, 3, 5, 8};

Vec2 direction(double angle_rad) { return {std::cos(angle_rad), std::sin(angle_rad)}; }

}  // namespace

std::vector<Flight> candidate_manoeuvres(const MilpAgent& agent, const MilpParams& params) {
  const int steps = params.steps();
  const int sides = params.polygon_sides;
  const double speed = agent.spec.speed_mps;
  const double norm_v = norm(agent.velocity_mps);
  const Vec2 heading = norm_v > 1e-9 ? agent.velocity_mps / norm_v : Vec2{0, 1};
  const double start = std::atan2(heading.y, heading.x);  // counter-clockwise from east
  const double per_step = kRateShare * agent.spec.max_turn_rate_rad_s * params.dt_s;
  const bool on_faces = params.speed_model == SpeedModel::kFaces;

  // The inner circle of the speed polygon: any heading fits at this speed. With face
  // selection the velocity must lie on the polygon itself, so it is pushed out to the face.
  const double inner = speed * std::cos(kPi / sides);
  const auto velocity = [&](double angle_rad) {
    if (!on_faces) return direction(angle_rad) * inner;
    // The polygon has a vertex on the start heading; the nearest face normal lies pi/M off the
    // nearest vertex, and the boundary at inner / cos(the angle off that normal).
    const double off_vertex = std::remainder(angle_rad - start, 2.0 * kPi / sides);
    const double off_normal = kPi / sides - std::abs(off_vertex);
    return direction(angle_rad) * (inner / std::cos(off_normal));
  };

  std::vector<Flight> out;
  out.push_back(Flight(std::size_t(steps), heading * speed));  // straight on, at full speed
  const auto turn = [&](double rate_per_step, int hold_steps) {
    Flight f;
    for (int k = 0; k < steps; ++k) {
      f.push_back(velocity(start + rate_per_step * std::min(k + 1, hold_steps)));
    }
    return f;
  };
  for (const double share : {1.0, 0.5}) {
    for (const double sign : {-1.0, 1.0}) {  // right (clockwise), then left
      for (const int hold : kTurnSteps) {
        if (hold < steps) out.push_back(turn(sign * share * per_step, hold));
      }
      out.push_back(turn(sign * share * per_step, steps));
    }
  }
  // Toward the goal: the turn is held until the heading points at it.
  const Vec2 to_goal = agent.goal_m - agent.position_m;
  if (norm(to_goal) > 1e-9) {
    const double off = std::remainder(std::atan2(to_goal.y, to_goal.x) - start, 2.0 * kPi);
    Flight f;
    for (int k = 0; k < steps; ++k) {
      const double turned = std::clamp(off, -per_step * (k + 1), per_step * (k + 1));
      f.push_back(velocity(start + turned));
    }
    out.push_back(std::move(f));
  }
  return out;
}

}  // namespace uavca
