// uavca mdp-solve: solves the `mdp` planner's encounter model by value iteration and writes the
// policy file, into the policy cache (where the planner looks for it) or where -o says.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <system_error>
#include <vector>

#include "commands.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "planners/mdp/mdp_params.hpp"
#include "planners/mdp/policy.hpp"
#include "planners/mdp/policy_file.hpp"
#include "run_options.hpp"

namespace uavca::app {
namespace {

namespace fs = std::filesystem;

struct MdpSolveOptions {
  std::string out;
  std::vector<std::string> sets;
};

int run_mdp_solve(const MdpSolveOptions& o) {
  MdpParams params;
  for (const auto& text : o.sets) {
    const ParamOverride set = parse_override(text);
    MdpParams::table().set(params, set.key, set.value);
  }
  params.validate();
  fs::path path;
  if (!o.out.empty()) {
    path = o.out;
  } else {
    const auto dir = planner_context().cache_dir;
    if (!dir) {
      throw InputError("no policy cache folder: set UAVCA_CACHE_DIR (or HOME), or give -o FILE");
    }
    std::error_code ec;
    fs::create_directories(*dir, ec);
    if (ec) {
      throw InputError("cannot create the policy cache folder '" + dir->string() +
                       "': " + ec.message());
    }
    path = *dir / policy_cache_name(params);
  }
  check_writable(path);  // before the solve, not after it

  const auto started = std::chrono::steady_clock::now();
  const Policy policy = solve_policy(params);
  const double solve_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  write_policy_file(path, policy);

  const EncounterModel& m = policy.model();
  std::error_code ec;
  const auto bytes = fs::file_size(path, ec);
  std::printf("wrote %s (%llu bytes)\n", path.string().c_str(),
              static_cast<unsigned long long>(ec ? 0 : bytes));
  std::printf(
      "%zu states (%d x %d positions x %d headings), %d iterations (residual %.3g), "
      "solved in %.2f s\n",
      m.state_count(), m.nodes_per_side(), m.nodes_per_side(), m.heading_bins(),
      policy.solve_info().iterations, policy.solve_info().residual, solve_s);
  return 0;
}

}  // namespace

void add_mdp_solve(CLI::App& app, Action& action) {
  auto o = std::make_shared<MdpSolveOptions>();
  auto* cmd = app.add_subcommand(
      "mdp-solve",
      "Solve the mdp planner's encounter model by value iteration and write its policy file: "
      "into the policy cache ($UAVCA_CACHE_DIR, else $XDG_CACHE_HOME/uavca, else "
      "~/.cache/uavca), where the planner finds it, or to -o FILE.");
  cmd->add_option("-o,--out", o->out, "policy file to write instead of the cache's");
  cmd->add_option("--set", o->sets,
                  "override an mdp parameter: --set mdp.key=value (repeatable); `uavca planners` "
                  "lists them");
  cmd->callback([o, &action] { action = [o] { return run_mdp_solve(*o); }; });
}

}  // namespace uavca::app
