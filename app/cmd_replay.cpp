// uavca replay: a trace as a self-contained HTML replay; uavca plot-run: a trace as a picture.
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "external_script.hpp"
#include "io/replay_html.hpp"
#include "io/scenario_json.hpp"
#include "option_checks.hpp"

namespace uavca::app {
namespace {

struct ReplayOptions {
  std::string trace;
  std::string out;
  double max_mb = double(kReplayBudgetBytes) / (1024 * 1024);
};

int run_replay(const ReplayOptions& o) {
  check_writable(o.out);
  const auto budget = std::size_t(o.max_mb * 1024 * 1024);
  const ReplayPage page = replay_html(read_text_file(o.trace), o.trace, budget);
  write_file_atomically(o.out, page.html);
  if (page.thinned())
    std::cerr << o.out << ": " << page.note(budget) << " (--max-mb 0 keeps all)\n";
  return 0;
}

int run_plot(const ReplayOptions& o) {
  check_writable(o.out);
  (void)read_text_file(o.trace);  // a clear message for a missing file, before python starts
  return run_python_script(UAVCA_PLOT_RUN_SCRIPT, "UAVCA_PLOT_RUN_SCRIPT", {o.trace, o.out});
}

}  // namespace

void add_replay(CLI::App& app, Action& action) {
  auto o = std::make_shared<ReplayOptions>();
  auto* replay = app.add_subcommand(
      "replay",
      "Write a run's trace (simulate --trace) as one self-contained HTML file that "
      "plays it in any browser, from disk, with no network.");
  replay->add_option("trace", o->trace, "trace file (JSON)")->required();
  replay->add_option("-o,--out", o->out, "HTML file to write")->required();
  replay
      ->add_option("--max-mb", o->max_mb,
                   "size the page keeps to, leaving out parts of the plans if it must (0: no "
                   "limit)")
      ->check(number_in(0.0, 1e6))
      ->capture_default_str();
  replay->callback([o, &action] { action = [o] { return run_replay(*o); }; });

  auto p = std::make_shared<ReplayOptions>();
  auto* plot = app.add_subcommand(
      "plot-run",
      "Draw a run's trajectories (thesis Fig. 4.10): starts, waypoints, crashes and "
      "the closest approach, as PNG (or SVG, by the file name).");
  plot->add_option("trace", p->trace, "trace file (JSON)")->required();
  plot->add_option("-o,--out", p->out, "picture to write (.png or .svg)")->required();
  plot->callback([p, &action] { action = [p] { return run_plot(*p); }; });
}

}  // namespace uavca::app
