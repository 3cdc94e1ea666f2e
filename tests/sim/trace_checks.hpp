#pragma once
// Checks on whole simulations, shared by the property tests: kinematics on every tick, the
// field, and an independent recount of crashes and conflicts from the flown trace.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "sim/test_support.hpp"
#include "world/generator.hpp"

namespace uavca::testing_support {

inline Scenario generated(int uavs, double field_m, std::uint64_t seed) {
  const Preset p;
  return generate_scenario({field_m, p.world.cell_m},
                           {p.world.speed_mps, deg_to_rad(p.world.max_turn_rate_dps)}, uavs, seed,
                           p.generator);
}

inline bool airborne_at(const std::vector<TraceSample>& samples, std::size_t k) {
  // After leaving the airspace a UAV has one last sample (crashed or done) and no more.
  return k < samples.size() && samples[k].phase != UavPhase::kCrashed &&
         samples[k].phase != UavPhase::kDone;
}

// Kinematics, field and the independent checks on one traced run.
// `step_tolerance`: how much longer than speed * tick a tick may be, relative;
// `constant_speed`: also check that no tick is shorter than the arc allows (a clamp at the
// field's edge shortens one).
inline void check_trace(const Scenario& s, const Preset& preset, const RunOutput& out,
                        double step_tolerance, bool constant_speed) {
  ASSERT_TRUE(out.trace.has_value());
  const Trace& t = *out.trace;
  const double tick = preset.sim.tick_s;
  ASSERT_EQ(t.samples.size(), s.uavs.size());
  for (std::size_t i = 0; i < s.uavs.size(); ++i) {
    const auto& samples = t.samples[i];
    const UavSpec& spec = s.uavs[i].spec;
    ASSERT_FALSE(samples.empty());
    EXPECT_EQ(samples.front().position_m, s.uavs[i].start);
    for (std::size_t k = 0; k < samples.size(); ++k) {
      const TraceSample& now = samples[k];
      ASSERT_TRUE(s.field.contains(now.position_m)) << s.uavs[i].id << " sample " << k;
      ASSERT_NEAR(now.time_s, double(k) * tick, 1e-9);
      if (k == 0) continue;
      const TraceSample& before = samples[k - 1];
      const double step = distance(before.position_m, now.position_m);
      const double turn = std::abs(wrap_pi(now.heading_rad - before.heading_rad));
      ASSERT_LE(step, spec.speed_mps * tick * (1.0 + step_tolerance))
          << s.uavs[i].id << " sample " << k;
      if (constant_speed) {
        // The chord of an arc flown at no more than the turn rate.
        ASSERT_GE(step, spec.speed_mps * tick *
                            (std::cos(spec.max_turn_rate_rad_s * tick / 2) - step_tolerance))
            << s.uavs[i].id << " sample " << k;
      }
      ASSERT_LE(turn, spec.max_turn_rate_rad_s * tick + 1e-9) << s.uavs[i].id << " sample " << k;
    }
  }
  // Independent checker: no two airborne UAVs closer than the crash distance at a sample
  // (they would have been removed), and the conflicts are the airborne pairs within the
  // conflict distance at the decision steps.
  const std::size_t steps_every = std::size_t(std::lround(preset.sim.step_s / tick));
  std::size_t longest = 0;
  for (const auto& samples : t.samples) longest = std::max(longest, samples.size());
  std::int64_t conflicts = 0;
  for (std::size_t k = 0; k < longest; ++k) {
    for (std::size_t a = 0; a < t.samples.size(); ++a) {
      for (std::size_t b = a + 1; b < t.samples.size(); ++b) {
        if (!airborne_at(t.samples[a], k) || !airborne_at(t.samples[b], k)) continue;
        const double d = distance(t.samples[a][k].position_m, t.samples[b][k].position_m);
        EXPECT_GE(d, preset.sim.crash_distance_m) << "uncounted crash at sample " << k;
        EXPECT_GE(d, out.metrics.min_separation_m - 1e-9);
        if (k % steps_every == 0 && d < preset.detect.conflict_distance_m) ++conflicts;
      }
    }
  }
  EXPECT_EQ(conflicts, out.metrics.conflicts);
  // A UAV ends crashed exactly when, over its last tick, another UAV in the air came within the
  // crash distance of it: measured here along the two chords, 50 points a tick (a UAV moves
  // 1 cm between them), under the distance rule; the crashed flag must say the same.
  int crashed = 0;
  for (std::size_t i = 0; i < t.samples.size(); ++i) {
    const auto& own = t.samples[i];
    const bool ends_crashed = own.back().phase == UavPhase::kCrashed;
    EXPECT_EQ(ends_crashed, out.metrics.uavs[i].crashed) << s.uavs[i].id;
    crashed += ends_crashed;
    if (preset.sim.crash_rule != CrashRule::kDistance || own.size() < 2) continue;
    const std::size_t k = own.size() - 1;
    double closest = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < t.samples.size(); ++j) {
      const auto& other = t.samples[j];
      if (j == i || other.size() <= k || !airborne_at(other, k - 1)) continue;
      for (int q = 0; q <= 50; ++q) {
        const double f = q / 50.0;
        const Vec2 a = own[k - 1].position_m + (own[k].position_m - own[k - 1].position_m) * f;
        const Vec2 b =
            other[k - 1].position_m + (other[k].position_m - other[k - 1].position_m) * f;
        closest = std::min(closest, distance(a, b));
      }
    }
    if (ends_crashed) {
      EXPECT_LT(closest, preset.sim.crash_distance_m + 0.01) << s.uavs[i].id << " crashed alone";
    } else if (own.back().phase == UavPhase::kDone) {
      EXPECT_GT(closest, preset.sim.crash_distance_m - 0.01) << s.uavs[i].id << " flew through";
    }
  }
  EXPECT_EQ(crashed, out.metrics.crashed_uavs);
}

}  // namespace uavca::testing_support
