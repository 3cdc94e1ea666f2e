// uavca check: every trace re-checked from its samples by the independent checker (src/check).
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "check/trace_check.hpp"
#include "commands.hpp"
#include "core/error.hpp"

namespace uavca::app {
namespace {

std::string read_trace_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot read '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

int run_check(const std::vector<std::string>& files) {
  // Every file is read and checked before anything is printed: a malformed one is bad input
  // (exit 2) whatever the others say.
  std::vector<TraceCheck> checks;
  for (const auto& f : files) checks.push_back(check_trace_text(read_trace_file(f), f));
  bool all_agree = true;
  for (std::size_t i = 0; i < files.size(); ++i) {
    const TraceCheck& c = checks[i];
    if (c.agrees()) {
      std::printf("%s: ok (%zu UAVs, %zu samples, %zu decision steps, %zu crash events)\n",
                  files[i].c_str(), c.uavs, c.samples, c.decision_steps, c.crash_events);
      continue;
    }
    all_agree = false;
    std::printf("%s: %zu disagreement%s\n", files[i].c_str(), c.disagreements.size(),
                c.disagreements.size() == 1 ? "" : "s");
    for (const Disagreement& d : c.disagreements) std::printf("  %s\n", to_text(d).c_str());
  }
  return all_agree ? 0 : 1;
}

}  // namespace

void add_check(CLI::App& app, Action& action) {
  auto files = std::make_shared<std::vector<std::string>>();
  auto* cmd = app.add_subcommand(
      "check",
      "Re-check runs from their traces (simulate --trace): separations, conflicts, predictions, "
      "crashes, turn rates, speeds and distances recomputed from the samples by code that "
      "shares nothing with the simulator, compared with the trace's metrics. Prints 'ok' or "
      "each disagreement; exit 0 when all agree, 1 when any disagrees, 2 on a malformed trace.");
  cmd->add_option("traces", *files, "trace files")->required();
  cmd->callback([files, &action] { action = [files] { return run_check(*files); }; });
}

}  // namespace uavca::app
