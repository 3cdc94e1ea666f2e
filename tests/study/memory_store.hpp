#pragma once
// A study store in memory, for the study's own tests: it keeps records as given, refuses other
// settings and duplicate runs as the store on disk does, and answers the notable-run questions
// from whatever the test puts into `worst` and `notable` (the choice itself is the store's,
// tested with the store).
#include <map>
#include <stdexcept>

#include "core/error.hpp"
#include "study/study_store.hpp"

namespace uavca::testing_support {

class MemoryStore final : public StudyStore {
 public:
  void bind_settings(const std::string& settings_json) override {
    if (settings_.empty()) settings_ = settings_json;
    if (settings_ != settings_json) throw InputError("the store holds runs of other settings");
  }
  [[nodiscard]] std::set<std::string> finished_run_ids() const override {
    std::set<std::string> ids;
    for (const auto& [id, r] : runs) ids.insert(id);
    return ids;
  }
  void add(std::span<const RunRecord> records) override {
    for (const auto& r : records) {
      if (!runs.emplace(r.key.id(), r).second) throw InputError("run " + r.key.id() + " again");
    }
  }
  [[nodiscard]] std::size_t run_count() const override { return runs.size(); }
  [[nodiscard]] std::optional<RunKey> worst_run(const std::string& planner) const override {
    asked_worst.push_back(planner);
    const auto found = worst.find(planner);
    return found == worst.end() ? std::nullopt : std::optional(found->second);
  }
  [[nodiscard]] std::vector<NotableRun> notable_runs() const override { return notable; }

  std::map<std::string, RunRecord> runs;  // by run id
  std::map<std::string, RunKey> worst;    // by planner
  std::vector<NotableRun> notable;
  mutable std::vector<std::string> asked_worst;

 private:
  std::string settings_;
};

}  // namespace uavca::testing_support
