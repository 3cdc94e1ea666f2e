#pragma once
// What a study needs of the place its runs are kept. io::ResultsStore is the one on disk (one
// SQLite file per study folder, committed batch by batch, so a killed study resumes); the
// study's own tests keep their runs in memory.
#include <cstddef>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <vector>

#include "study/run_record.hpp"

namespace uavca {

// A stored run worth flying again for its trace or replay, and why.
struct NotableRun {
  RunKey key;
  std::string why;  // "most crashes" or "largest deviation"
};

class StudyStore {
 public:
  virtual ~StudyStore() = default;

  // Records the settings on first use; afterwards throws InputError if `settings_json` differs
  // from what the store holds (naming the first setting that differs): a store holds runs of one
  // setting only, so that a resumed study never mixes two.
  virtual void bind_settings(const std::string& settings_json) = 0;
  [[nodiscard]] virtual std::set<std::string> finished_run_ids() const = 0;
  // Keeps the runs all together or not at all; a run id already kept is an error.
  virtual void add(std::span<const RunRecord> records) = 0;
  [[nodiscard]] virtual std::size_t run_count() const = 0;

  // The kept run of `planner` with the most crashed UAVs (then conflicts, then the smaller run
  // id) among the largest UAV count of the smallest field: the failure of the thesis's Fig. 4.10.
  [[nodiscard]] virtual std::optional<RunKey> worst_run(const std::string& planner) const = 0;
  // For each configuration (field, UAV count, planner): the run with the most crashed UAVs (then
  // conflicts), if any UAV of it crashed, and the run with the largest deviation ratio, ties to
  // the smaller run id; sorted by run id, then why.
  [[nodiscard]] virtual std::vector<NotableRun> notable_runs() const = 0;

 protected:
  StudyStore() = default;
  StudyStore(const StudyStore&) = default;
  StudyStore& operator=(const StudyStore&) = default;
};

}  // namespace uavca
