#include "study/study_spec.hpp"

#include <cctype>
#include <cstdio>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "world/generator.hpp"

namespace uavca {

StudySpec compare_study(std::vector<std::string> planners) {
  StudySpec spec;
  spec.planners = std::move(planners);
  spec.uav_counts = {2, 4, 8, 16, 32};
  spec.preset = "compare";
  return spec;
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
      throw InputError("run " + key.id() + ": the study has no course '" + key.course + "'");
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
