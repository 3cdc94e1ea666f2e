#include "study/study_plan.hpp"

namespace uavca {

std::vector<RunKey> runs_of(const StudySpec& spec, const Shard& shard) {
  std::vector<RunKey> runs = enumerate_runs(spec);
  return shard.n > 1 ? shard_of(runs, shard.k, shard.n) : runs;
}

StudyPlan plan_study(const StudySpec& spec, const Shard& shard, const std::string& settings_json,
                     StudyStore& store) {
  StudyPlan plan;
  plan.runs = runs_of(spec, shard);
  store.bind_settings(settings_json);
  const auto finished = store.finished_run_ids();
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    if (!finished.contains(plan.runs[i].id())) plan.pending.push_back(std::uint32_t(i));
  }
  return plan;
}

}  // namespace uavca
