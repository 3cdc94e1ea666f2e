#pragma once
// Parameters of the receding-horizon MILP planner (Richards and How 2002; Schouwenaars, De Moor,
// Feron and How 2001; thesis 2.3.1). The defaults are ours, measured on the thesis scenarios
// (see each one); the papers give no numbers for a 5 m/s, 22 deg/s UAV.
#include "core/params.hpp"

namespace uavca {

// What keeps a planned velocity near full speed.
enum class SpeedModel {
  // On one face of the speed polygon, the face chosen by binaries (Richards and How's minimum
  // speed): speed in [speed cos(pi/M), speed], any heading. Exact, and the costliest by far.
  kFaces,
  // Within window_deg of a reference heading at every step: linear, no binaries. The reference
  // is the best of a set of turn manoeuvres, so the MILP refines the manoeuvre it starts from.
  kWindow,
  // |v| <= speed only: the UAV may plan to slow down or wait, which it cannot fly.
  kNone,
};

struct MilpParams {
  // How far ahead each plan looks. 10 s is 50 m at 5 m/s, one thesis leg: a head-on pair
  // closing at 10 m/s sees its conflict 100 m out, and the model (5 steps) stays small enough
  // to solve in a few milliseconds. The thesis's warning (2.3.1) holds: an intruder beyond the
  // horizon has no effect on the plan.
  double horizon_s = 10.0;
  // The model's time step, two decision steps: half the model of 1 s steps, so each LP is
  // about four times cheaper, for the same survival over the thesis scenarios. Separation is
  // checked at these instants only; that is enough against crashes and conflicts as long as a
  // pair closes less than 2 sqrt(d^2 - 30^2) = 36 m between two samples (a head-on pair at
  // 5 m/s closes 20 m in 2 s).
  double dt_s = 2.0;
  // Sides of the polygons standing in for the speed circle and the turn circle. Both are
  // inscribed (vertices on the circle), so every planned velocity and turn is flyable:
  // |v| <= speed, |v_k - v_{k-1}| <= the chord of a full-rate turn over one step.
  int polygon_sides = 8;
  // The UAV never slows down (fixed wing), but |v| <= speed is all an LP can say; SpeedModel
  // says what keeps the planned speed up. Window by default: over the thesis scenarios (seeds
  // 1-20, 4-16 UAVs, both fields) face binaries used up the node budget on almost every call,
  // for 4 to 8 times the solve time (6.5 ms against 0.7-1.6 ms) and the same survival.
  SpeedModel speed_model = SpeedModel::kWindow;
  // The window's half-width: a velocity stays within it of its reference heading, so its speed
  // is at least speed cos(window) (0.87 speed at 30 deg).
  double window_deg = 30.0;
  // Half-side of the square kept clear around every intruder at every step (|dx| >= d or
  // |dy| >= d, four binaries). The circle inside the square has radius d, so the true distance
  // is at least d at the sample instants: the 30 m conflict distance plus 5 m, half of what a
  // head-on pair closes between two samples.
  double separation_m = 35.0;
  // Weight of the goal distance at every intermediate step against the one at the horizon's end
  // (weight 1): it makes the UAV get there early rather than loiter and arrive at the end.
  double stage_weight = 0.1;
  // Cost taken off per metre of end point to the right of the goal line: a tie-break (rules of
  // the air: turn right) so that two UAVs meeting head-on pass on the same side, not mirror each
  // other. Below 1, it never pulls a UAV off a free straight line.
  double right_bias = 0.05;
  // Cost per metre of intrusion into a separation square (or beyond the edge margin), per step.
  // Separation is soft so that the model is never infeasible: when a UAV cannot keep the
  // separation, the solver returns the manoeuvre with the least intrusion.
  double intrusion_weight = 1000.0;
  // Planned positions stay this far inside the field (soft, as the separation).
  double edge_margin_m = 10.0;
  // Branch-and-bound nodes before CBC stops with its best solution: the budget, a count, so
  // that results do not depend on the machine. The search starts from the best candidate
  // manoeuvre (manoeuvres.hpp), so a search cut short still has a plan. Over the thesis
  // scenarios (seeds 1-20, 8 and 16 UAVs, both fields) survival was the same for 0, 20, 50 and
  // 200 nodes; the deviation ratio fell by about 2 % from 0 to 50, and little after. 50 nodes
  // cost about 2 ms on average and 8 ms at the 99th percentile on the 2-core reference machine.
  int node_limit = 50;
  // Wall-clock cap of one solve, a safety net behind node_limit: a solve it cuts short depends
  // on the machine's speed and load, and studies must not (the same seed gives the same results
  // at any thread count). So it sits far above what the node budget costs: a single-UAV solve
  // of 50 nodes took at most 50 ms and a joint one of 8 UAVs 49 ms, on 2 cores shared with
  // other work; 1 s leaves room for 8 study workers on those 2 cores. (Under valgrind it is
  // stretched 60-fold, in cbc_solve.cpp.)
  double time_limit_ms = 1000.0;
  // Cooperative mode (thesis 2.3.1: "each aircraft's path is optimized based on the expected
  // paths of the other competing but cooperative UAVs"): the nearest intruders become agents of
  // one joint MILP that also chooses their paths (each assumed to want to fly straight on), and
  // the UAV flies its own part. Off, every intruder flies on at constant velocity.
  bool cooperative = false;
  // Intruders made agents in cooperative mode, nearest first; the others fly on at constant
  // velocity. The joint model's size grows with the square of the agent count.
  int cooperative_agents = 3;

  [[nodiscard]] int steps() const;  // horizon_s / dt_s, rounded, at least 1
  [[nodiscard]] static const ParamTable<MilpParams>& table();
};

}  // namespace uavca
