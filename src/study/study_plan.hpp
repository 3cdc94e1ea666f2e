#pragma once
// What a study has left to do against its store: the resume. Runs are pure functions of their
// keys and the settings, so a run the store holds is never flown again, and a study killed at
// any moment is finished by running it again with the same settings.
#include <cstdint>
#include <string>
#include <vector>

#include "study/study_spec.hpp"
#include "study/study_store.hpp"

namespace uavca {

// Shard k of n (1-based) of the grid; the whole grid is 1/1.
struct Shard {
  int k = 1;
  int n = 1;
};

struct StudyPlan {
  std::vector<RunKey> runs;            // the grid (or the shard of it), in grid order
  std::vector<std::uint32_t> pending;  // indices into `runs` of those the store does not hold
};

// The runs of the shard of the grid, in grid order.
[[nodiscard]] std::vector<RunKey> runs_of(const StudySpec& spec, const Shard& shard);

// Binds the store to `settings_json` (a store of other settings refuses: InputError) and works
// out which runs of the grid, or of its shard, are still to fly.
[[nodiscard]] StudyPlan plan_study(const StudySpec& spec, const Shard& shard,
                                   const std::string& settings_json, StudyStore& store);

}  // namespace uavca
