#pragma once
// The rules of the air (14 CFR 91.113, SPEC 4) as a duty of the UAV toward each intruder, read
// from where both are and how they fly when the plan is made: head-on, both give way (to the
// right); converging, the UAV that has the other on its right gives way and passes behind it;
// overtaking (closing from within 70 degrees of the other's tail), the overtaking UAV gives way
// and passes to the right, and the overtaken one stands on. A pair that is not closing owes
// nothing. The flyable form's heuristics turn the duty into which side a move may pass on.
#include "core/vec2.hpp"
#include "detect/cpa.hpp"
#include "world/kinematics.hpp"

namespace uavca {

// kKeepClear: toward an intruder not known to follow the rules (non-cooperative, or one whose
// intent is unknown), only the clearance and the thesis's awareness factors.
enum class Duty { kNone, kGiveWay, kStandOn, kKeepClear };

// Near a boundary between sectors the two UAVs' snapshots may disagree: within `margin_rad` of
// one the duty is to give way, never to stand on, so that two UAVs never both stand on.
[[nodiscard]] Duty duty_toward(const Pose& own, Vec2 own_velocity_mps, const Track& intruder,
                               double margin_rad = 0.0);

// How far a move takes this UAV the wrong way round an intruder it gives way to, in metres:
// every duty to give way (head-on, converging from the right, overtaking) is met by passing
// with the intruder on the left, which, seen from the intruder, is this UAV circling it
// anticlockwise. The clockwise part of the angle the move sweeps about the intruder's predicted
// positions (`intruder_from` at the move's start, `intruder_to` at its end), times the mean
// distance: an arc length, so that turning the wrong way far off costs as much as near. 0 when
// the move goes the right way round, or when either end is farther than `range_m`.
[[nodiscard]] double wrong_way_round_m(Vec2 from, Vec2 to, Vec2 intruder_from, Vec2 intruder_to,
                                       double range_m);

}  // namespace uavca
