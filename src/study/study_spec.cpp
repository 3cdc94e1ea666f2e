#include "study/study_spec.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "core/error.hpp"
#include "core/limits.hpp"
#include "core/rng.hpp"
#include "sim/simulator.hpp"
#include "world/generator.hpp"

namespace uavca {

void check_grid(StudySpec& spec) {
  if (spec.planners.empty()) throw InputError("--planners: give at least one planner");
  for (const int n : spec.uav_counts) {
    if (n < 1)
      throw InputError("--uavs: every UAV count must be at least 1, got " + std::to_string(n));
  }
  for (const double f : spec.fields_m) {
    if (!(f > 0.0)) throw InputError("--fields: a field size must be positive");
  }
  if (spec.scenarios < 1) throw InputError("--scenarios must be at least 1");
  std::sort(spec.uav_counts.begin(), spec.uav_counts.end());
  spec.uav_counts.erase(std::unique(spec.uav_counts.begin(), spec.uav_counts.end()),
                        spec.uav_counts.end());
}

void check_study_limits(const StudySpec& spec, const Preset& preset) {
  const double grid_runs = spec.courses.empty()
                               ? double(spec.fields_m.size()) * double(spec.uav_counts.size()) *
                                     double(spec.scenarios) * double(spec.planners.size())
                               : double(spec.courses.size()) * double(spec.planners.size());
  check_limit(Limit::kRuns, grid_runs, "runs in the study");
  if (spec.courses.empty()) {
    for (const double f : spec.fields_m) {
      for (const int n : spec.uav_counts) {
        check_run_limits(std::size_t(n), {f, preset.world.cell_m}, preset.sim, false);
      }
    }
    check_scenarios_can_be_drawn(spec, preset);
  }
  for (const auto& c : spec.courses) {
    check_run_limits(c.scenario.uavs.size(), c.scenario.field, preset.sim, false);
  }
}

void check_scenarios_can_be_drawn(const StudySpec& spec, const Preset& preset) {
  if (spec.uav_counts.empty()) return;
  // Nesting: the smaller counts are the first UAVs of the largest draw, so if it can be drawn,
  // so can they. Drawing them all now costs little and refuses before any run is stored.
  const int most = *std::max_element(spec.uav_counts.begin(), spec.uav_counts.end());
  for (const double f : spec.fields_m) {
    for (int s = 0; s < spec.scenarios; ++s) {
      try {
        (void)study_scenario(preset, f, most, scenario_seed(spec.seed, s));
      } catch (const InputError& e) {
        char where[96];
        std::snprintf(where, sizeof where, "scenario %d of the %g m field with %d UAVs: ", s, f,
                      most);
        throw InputError(where + std::string(e.what()));
      }
    }
  }
}

std::string RunKey::id() const {
  if (!course.empty()) return "c-" + course + "-" + planner;
  char buf[64];
  std::snprintf(buf, sizeof buf, "f%04d-n%02d-s%03d-", int(field_m), uavs, scenario);
  return buf + planner;
}

std::vector<RunKey> enumerate_runs(const StudySpec& spec) {
  std::vector<RunKey> runs;
  for (std::size_t c = 0; c < spec.courses.size(); ++c) {
    const Scenario& scenario = spec.courses[c].scenario;
    for (const auto& planner : spec.planners) {
      runs.push_back({scenario.field.size_m, int(scenario.uavs.size()), int(c), planner,
                      spec.courses[c].name});
    }
  }
  if (!spec.courses.empty()) return runs;
  for (const double field : spec.fields_m) {
    for (const int uavs : spec.uav_counts) {
      for (int s = 0; s < spec.scenarios; ++s) {
        for (const auto& planner : spec.planners) runs.push_back({field, uavs, s, planner, ""});
      }
    }
  }
  return runs;
}

std::vector<RunKey> shard_of(const std::vector<RunKey>& runs, int k, int n) {
  std::vector<RunKey> mine;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (int(i % std::size_t(n)) == k - 1) mine.push_back(runs[i]);
  }
  return mine;
}

std::uint64_t scenario_seed(std::uint64_t study_seed, int scenario) {
  return derive_seed(study_seed, std::uint64_t(scenario));
}

Scenario study_scenario(const Preset& preset, double field_m, int uavs, std::uint64_t seed) {
  // The generator draws UAVs one after another from one stream, so drawing `uavs` UAVs gives
  // exactly the first `uavs` of any larger draw.
  return generate_scenario({field_m, preset.world.cell_m}, preset.world.uav_spec(), uavs, seed,
                           preset.generator);
}

Scenario scenario_of(const StudySpec& spec, const Preset& preset, const RunKey& key) {
  if (!key.course.empty()) {
    const auto c = std::size_t(key.scenario);
    if (c >= spec.courses.size() || spec.courses[c].name != key.course) {
      throw std::logic_error("run " + key.id() + ": the study has no course '" + key.course + "'");
    }
    return spec.courses[c].scenario;
  }
  return study_scenario(preset, key.field_m, key.uavs, scenario_seed(spec.seed, key.scenario));
}

std::uint64_t scenario_seed_of(const StudySpec& spec, const RunKey& key) {
  if (!key.course.empty()) {
    const auto c = std::size_t(key.scenario);
    return c < spec.courses.size() ? spec.courses[c].digest : 0;
  }
  return scenario_seed(spec.seed, key.scenario);
}

std::string run_id_name(std::string_view name) {
  std::string out;
  for (const char ch : name) {
    const char c = char(std::tolower(static_cast<unsigned char>(ch)));
    out += (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ? c : '-';
  }
  return out;
}

}  // namespace uavca
