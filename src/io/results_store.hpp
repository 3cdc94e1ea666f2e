#pragma once
// The results store of a study: one SQLite database (DIR/results.sqlite) in WAL mode, with a
// row per run and a row per UAV per run. A batch of runs is committed in one transaction, so a
// study killed at any moment leaves every run either wholly stored or not at all, and a resume
// redoes exactly the missing ones. The settings that give a run its meaning (preset parameters,
// planner parameters, seed) are stored once; a store refuses runs made with other settings.
#include <filesystem>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <vector>

#include "study/study_runner.hpp"

struct sqlite3;

namespace uavca {

class ResultsStore {
 public:
  // Opens (creating if needed) DIR/results.sqlite. Throws InputError when the folder cannot be
  // used or the file is not a uavca store.
  explicit ResultsStore(const std::filesystem::path& dir);
  ~ResultsStore();
  ResultsStore(const ResultsStore&) = delete;
  ResultsStore& operator=(const ResultsStore&) = delete;

  // Records the settings on first use; afterwards throws InputError if `settings_json` differs
  // from what the store holds (naming the first setting that differs).
  void bind_settings(const std::string& settings_json);
  [[nodiscard]] std::string settings() const;  // empty for a new store

  [[nodiscard]] std::set<std::string> finished_run_ids() const;
  // Commits the runs and their UAVs in one transaction; a run id already stored is an error.
  void add(std::span<const RunRecord> records);
  [[nodiscard]] std::size_t run_count() const;

  // The stored run of `planner` with the most crashed UAVs (then conflicts) among the largest
  // UAV count of the smallest field: the kind of failure the thesis shows in Fig. 4.10.
  [[nodiscard]] std::optional<RunKey> worst_run(const std::string& planner) const;

  // For each configuration (field, UAV count, planner): the run with the most crashed UAVs
  // (then conflicts) and the run with the largest deviation ratio, each once, in run-id order.
  struct NotableRun {
    RunKey key;
    std::string why;  // "most crashes" or "largest deviation"
  };
  [[nodiscard]] std::vector<NotableRun> notable_runs() const;

  // Copies every run of `other` in; throws InputError on mismatched settings or a duplicate run.
  void merge_from(const ResultsStore& other);

  // runs.csv and uavs.csv, sorted by run id and UAV index (timings are wall time and differ
  // between runs of the same study; every other column is deterministic), and columns.json:
  // each column's name, unit, type, whether it is deterministic or a key, and what it means.
  void export_csv(const std::filesystem::path& dir) const;

 private:
  void exec(const char* sql) const;
  sqlite3* db_ = nullptr;
  std::filesystem::path path_;
};

}  // namespace uavca
