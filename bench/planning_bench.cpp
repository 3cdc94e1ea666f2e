// One A* re-plan, as the simulator asks for it while a UAV is avoiding: own UAV in the middle of
// a 100x100 or 200x200 grid (500 m, 1000 m), its next waypoint 100 m ahead, and 1, 4 or 15
// intruders inside the 175 m alert range. Two kinds of traffic:
//   traffic:0  random: intruders anywhere in the alert range on random headings, which is what
//              a UAV of a thesis scenario sees;
//   traffic:1  converging: every intruder aimed at a point of the own UAV's next 100 m, a
//              stress case far denser than any thesis scenario.
// Each benchmark cycles through 64 seeded encounters; p50_us and p99_us are over single calls.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include "core/angle.hpp"
#include "core/rng.hpp"
#include "planners/mdp/policy.hpp"
#include "planners/registry.hpp"

namespace uavca {
namespace {

struct Encounter {
  Field field;
  Pose own;
  Vec2 goal;
  std::vector<Track> intruders;
  // What the intruders claim, for the planners that read claims: their straight flight.
  std::vector<Intent> intents;
};

std::vector<Encounter> make_encounters(double field_m, int intruders, bool converging) {
  std::vector<Encounter> out;
  for (std::uint64_t seed = 1; seed <= 64; ++seed) {
    Rng rng(derive_seed(seed, std::uint64_t(intruders)));
    Encounter e;
    e.field = {field_m, 5.0};
    const Vec2 centre{field_m / 2, field_m / 2};
    e.own = {centre, deg_to_rad(90.0)};
    e.goal = centre + Vec2{100.0, 0.0};
    for (int i = 0; i < intruders; ++i) {
      if (converging) {
        const double range = rng.uniform(40.0, 170.0);
        const Vec2 p = centre + heading_unit(rng.uniform(0.0, 2 * kPi)) * range;
        const Vec2 aim = centre + Vec2{rng.uniform(0.0, 100.0), rng.uniform(-20.0, 20.0)};
        e.intruders.push_back({p, heading_unit(heading_of(aim - p)) * 5.0});
      } else {
        // Uniform over the disc between the conflict distance and the alert range.
        const double range = std::sqrt(rng.uniform(30.0 * 30.0, 175.0 * 175.0));
        const Vec2 p = centre + heading_unit(rng.uniform(0.0, 2 * kPi)) * range;
        e.intruders.push_back({p, heading_unit(rng.uniform(0.0, 2 * kPi)) * 5.0});
      }
    }
    for (const Track& t : e.intruders) {
      e.intents.push_back({true, {t.position_m, t.position_m + t.velocity_mps * 40.0}, 5.0});
    }
    out.push_back(std::move(e));
  }
  return out;
}

void run_replans(benchmark::State& state, const char* planner,
                 const std::vector<Encounter>& encounters,
                 const std::vector<ParamOverride>& overrides = {}) {
  const auto factory = find_planner(planner)->configure(overrides);
  const Planner p = factory();
  std::size_t i = 0;
  std::int64_t work = 0, fallbacks = 0;
  std::vector<double> call_us;
  for (auto _ : state) {
    const Encounter& e = encounters[i++ % encounters.size()];
    PlanRequest r;
    r.field = &e.field;
    r.own = e.own;
    r.own_velocity_mps = heading_unit(e.own.heading_rad) * 5.0;
    r.goal_m = e.goal;
    r.intruders = e.intruders;
    r.intruder_intents = e.intents;
    r.traffic_density_per_km2 =
        double(e.intruders.size() + 1) / (e.field.size_m * e.field.size_m / 1e6);
    const auto started = std::chrono::steady_clock::now();
    if (PathPlanner* path_planner = p.path_planner()) {
      const PlanResult result = path_planner->plan(r);
      work += std::int64_t(result.nodes_expanded);
      fallbacks += is_fallback(result.status) ? 1 : 0;
      benchmark::DoNotOptimize(result);
    } else {
      const PolicyResult result = p.velocity_policy()->command(policy_request(r));
      work += std::int64_t(result.work);
      benchmark::DoNotOptimize(result);
    }
    call_us.push_back(
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - started)
            .count());
  }
  // A search's nodes expanded, or a velocity policy's own work (in its work unit).
  state.counters[p.velocity_policy() ? "work/decision" : "nodes/plan"] =
      benchmark::Counter(double(work) / double(state.iterations()));
  state.counters["fallback_rate"] =
      benchmark::Counter(double(fallbacks) / double(state.iterations()));
  // The distribution of single calls: the real-time question is the slow re-plan, not the mean.
  std::sort(call_us.begin(), call_us.end());
  state.counters["p50_us"] = call_us[call_us.size() / 2];
  state.counters["p99_us"] = call_us[std::min(call_us.size() - 1, call_us.size() * 99 / 100)];
}

void BM_AstarReplan(benchmark::State& state, const char* planner) {
  run_replans(state, planner,
              make_encounters(double(state.range(0)), int(state.range(1)), state.range(2) != 0));
}

// One decision of each planner of the comparison (issue 5) with the N - 1 other UAVs of an
// N-UAV scenario all inside the alert range, on random headings: the worst a decision of an
// N-UAV thesis scenario can see, in the 500 m field.
void BM_Decision(benchmark::State& state, const char* planner) {
  run_replans(state, planner, make_encounters(500.0, int(state.range(0)) - 1, false));
}

// The same decision of the A* searches in the form the comparison flies (`--preset compare`):
// flyable moves, swept dangerous grids.
void BM_DecisionFlyable(benchmark::State& state, const char* planner) {
  run_replans(state, planner, make_encounters(500.0, int(state.range(0)) - 1, false),
              {{"motion", "flyable"}, {"danger_model", "swept"}});
}

// The reactive planners against crowds far beyond a thesis scenario: 2 to 1,000 UAVs, all in the
// alert range, to show how a decision scales with the neighbours it must sort through.
void scaling_args(benchmark::internal::Benchmark* b) {
  for (const int uavs : {2, 10, 32, 100, 316, 1000}) b->Args({uavs});
  b->ArgNames({"uavs"})->Unit(benchmark::kMicrosecond);
}
void decision_args(benchmark::internal::Benchmark* b) {
  for (const int uavs : {2, 8, 16, 32}) b->Args({uavs});
  b->ArgNames({"uavs"})->Unit(benchmark::kMicrosecond);
}

void replan_args(benchmark::internal::Benchmark* b) {
  for (const int traffic : {0, 1}) {
    for (const int field : {500, 1000}) {
      for (const int intruders : {1, 4, 15}) b->Args({field, intruders, traffic});
    }
  }
  b->ArgNames({"field_m", "intruders", "traffic"})->Unit(benchmark::kMicrosecond);
}

BENCHMARK_CAPTURE(BM_AstarReplan, conservative, "astar-conservative")->Apply(replan_args);
BENCHMARK_CAPTURE(BM_AstarReplan, aggressive, "astar-aggressive")->Apply(replan_args);

BENCHMARK_CAPTURE(BM_Decision, astar_conservative, "astar-conservative")->Apply(decision_args);
BENCHMARK_CAPTURE(BM_Decision, astar_aggressive, "astar-aggressive")->Apply(decision_args);
BENCHMARK_CAPTURE(BM_Decision, astar_adaptive, "astar-adaptive")->Apply(decision_args);
BENCHMARK_CAPTURE(BM_DecisionFlyable, astar_conservative, "astar-conservative")
    ->Apply(decision_args);
BENCHMARK_CAPTURE(BM_DecisionFlyable, astar_aggressive, "astar-aggressive")->Apply(decision_args);
BENCHMARK_CAPTURE(BM_Decision, milp, "milp")->Apply(decision_args);
BENCHMARK_CAPTURE(BM_Decision, apf, "apf")->Apply(decision_args);
BENCHMARK_CAPTURE(BM_Decision, force_field, "force-field")->Apply(decision_args);
BENCHMARK_CAPTURE(BM_Decision, dsas, "dsas")->Apply(decision_args);
BENCHMARK_CAPTURE(BM_Decision, orca, "orca")->Apply(scaling_args);
BENCHMARK_CAPTURE(BM_Decision, pca, "pca")->Apply(scaling_args);
BENCHMARK_CAPTURE(BM_Decision, mdp, "mdp")->Apply(decision_args);
BENCHMARK_CAPTURE(BM_Decision, sipp, "sipp")->Apply(decision_args);
BENCHMARK_CAPTURE(BM_Decision, cooperative, "cooperative")->Apply(decision_args);

// The mdp planner's policy solved from nothing: value iteration over the default encounter model
// (41 x 41 x 24 states), what `uavca mdp-solve` and a cold policy cache cost.
void BM_MdpPolicySolve(benchmark::State& state) {
  int iterations = 0;
  for (auto _ : state) {
    const Policy policy = solve_policy(MdpParams{});
    iterations = policy.solve_info().iterations;
    benchmark::DoNotOptimize(policy);
  }
  state.counters["sweeps"] = iterations;
}
BENCHMARK(BM_MdpPolicySolve)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace uavca
