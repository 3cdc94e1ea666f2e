#pragma once
// The command line's subcommands. Each `add_*` registers a subcommand on the app and the
// action to run when it is chosen; actions return the exit status (SPEC 8: 0 success, 2 bad
// input or usage, 1 anything else) and let InputError propagate to main.
#include <CLI/CLI.hpp>
#include <functional>

namespace uavca::app {

using Action = std::function<int()>;

void add_generate(CLI::App& app, Action& action);
void add_simulate(CLI::App& app, Action& action);
void add_detect(CLI::App& app, Action& action);
void add_catalogue(CLI::App& app, Action& action);  // `planners` and `params`
void add_study(CLI::App& app, Action& action);      // `study`, `merge` and `report`
void add_replay(CLI::App& app, Action& action);     // `replay` and `plot-run`
void add_mdp_solve(CLI::App& app, Action& action);  // `mdp-solve`
void add_export(CLI::App& app, Action& action);     // `export` and `import`
void add_link(CLI::App& app, Action& action);       // `link` and `sitl`
void add_check(CLI::App& app, Action& action);      // `check`

}  // namespace uavca::app
