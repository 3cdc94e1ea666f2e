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

#include "study/study_store.hpp"

struct sqlite3;

namespace uavca {

class ResultsStore final : public StudyStore {
 public:
  // Opens (creating if needed) DIR/results.sqlite. Throws InputError when the folder cannot be
  // used or the file is not a uavca store; WriteError when the disk refuses it.
  explicit ResultsStore(const std::filesystem::path& dir);
  ~ResultsStore() override;
  ResultsStore(const ResultsStore&) = delete;
  ResultsStore& operator=(const ResultsStore&) = delete;

  void bind_settings(const std::string& settings_json) override;
  [[nodiscard]] std::string settings() const;  // empty for a new store

  [[nodiscard]] std::set<std::string> finished_run_ids() const override;
  // One transaction: a study killed at any moment leaves the batch wholly stored or not at all.
  void add(std::span<const RunRecord> records) override;
  [[nodiscard]] std::size_t run_count() const override;

  [[nodiscard]] std::optional<RunKey> worst_run(const std::string& planner) const override;
  [[nodiscard]] std::vector<NotableRun> notable_runs() const override;

  // Copies every run of `other` in; throws InputError on mismatched settings or a duplicate run.
  void merge_from(const ResultsStore& other);

  // runs.csv and uavs.csv, sorted by run id and UAV index (timings are wall time and differ
  // between runs of the same study; every other column is deterministic), and columns.json:
  // each column's name, unit, type, whether it is deterministic or a key, and what it means.
  void export_csv(const std::filesystem::path& dir) const;

 private:
  // Gives a store from before deviation_ratio_pooled the column, worked out from its UAV rows.
  void add_pooled_deviation_ratio();
  void exec(const char* sql) const;
  sqlite3* db_ = nullptr;
  std::filesystem::path path_;
};

}  // namespace uavca
