// uavca study / merge / report: the thesis's experiment as a command (SPEC 6).
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <thread>

#include "check/trace_check.hpp"
#include "commands.hpp"
#include "core/error.hpp"
#include "external_script.hpp"
#include "io/course_folder.hpp"
#include "io/results_store.hpp"
#include "io/study_folder.hpp"
#include "io/trace_json.hpp"
#include "planners/registry.hpp"
#include "run_options.hpp"
#include "sim/simulator.hpp"
#include "study/flown_again.hpp"
#include "study/study_plan.hpp"
#include "study/study_presets.hpp"
#include "study/study_runner.hpp"
#include "study/study_settings.hpp"
#include "study/time_left.hpp"
#include "study_command.hpp"
#include "study_ranks.hpp"
#include "world/short_legs.hpp"

namespace uavca::app {
namespace {

// What an interrupted study says before it exits (SPEC 8: 130 after saying what was kept). The
// signal handler may only read lock-free atomics and write(2), so the store's path is kept
// ready as text.
std::atomic<std::size_t> g_runs_stored{0};
std::atomic<std::size_t> g_runs_in_grid{0};
char g_store_text[1024] = "";

void append_text(char* buf, std::size_t& n, std::size_t cap, const char* text) {
  while (*text != '\0' && n + 1 < cap) buf[n++] = *text++;
}
void append_count(char* buf, std::size_t& n, std::size_t cap, std::size_t v) {
  char digits[24];
  std::size_t d = 0;
  do {
    digits[d++] = char('0' + v % 10);
    v /= 10;
  } while (v != 0);
  while (d > 0 && n + 1 < cap) buf[n++] = digits[--d];
}

extern "C" void on_study_interrupt(int signal_number) {
  char buf[1400];
  std::size_t n = 0;
  append_text(buf, n, sizeof buf, "\nstudy: interrupted; ");
  append_count(buf, n, sizeof buf, g_runs_stored.load());
  append_text(buf, n, sizeof buf, " of the grid's ");
  append_count(buf, n, sizeof buf, g_runs_in_grid.load());
  append_text(buf, n, sizeof buf, " runs are stored in ");
  append_text(buf, n, sizeof buf, g_store_text);
  append_text(buf, n, sizeof buf, "; the same command resumes from there\n");
  (void)!::write(STDERR_FILENO, buf, n);
  ::_exit(128 + signal_number);
}

// From here on an interrupt says how many runs are kept, and exits 128 + its number.
void say_what_is_kept_on_interrupt(const std::string& out, std::size_t stored, std::size_t grid) {
  g_runs_stored = stored;
  g_runs_in_grid = grid;
  const std::string text = out + "/results.sqlite";
  std::snprintf(g_store_text, sizeof g_store_text, "%s", text.c_str());
  std::signal(SIGINT, on_study_interrupt);
  std::signal(SIGTERM, on_study_interrupt);
}

Shard parse_shard(const std::string& text) {
  int k = 0, n = 0;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%d/%d%c", &k, &n, &tail) != 2 || n < 1 || k < 1 || k > n) {
    throw InputError("--shard expects K/N with 1 <= K <= N, got '" + text + "'");
  }
  return {k, n};
}

// A run whose trace the independent checker (src/check) disagrees with: the study stops.
class CheckFailed : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// `--check`: the run's trace, kept in memory, checked from its samples; throws CheckFailed
// naming the run and every disagreement. Called on the worker threads: it shares nothing.
void check_traced_run(const RunKey& key, const Scenario& scenario, const Preset& preset,
                      const RunOutput& run) {
  const std::string id = key.id();
  const TraceCheck check =
      check_trace_text(trace_to_json(scenario, preset, run.metrics, *run.trace), "run " + id);
  if (check.agrees()) return;
  std::string what = "run " + id + ": the checker disagrees with the simulator (" +
                     std::to_string(check.disagreements.size()) + "):";
  for (const Disagreement& d : check.disagreements) what += "\n  " + to_text(d);
  throw CheckFailed(what);
}

std::function<void(const RunKey&, const Scenario&, const RunOutput&)> check_hook(
    const Preset& preset) {
  return [&preset](const RunKey& key, const Scenario& scenario, const RunOutput& run) {
    check_traced_run(key, scenario, preset, run);
  };
}

std::string clock_text(double s) {
  char buf[32];
  const int t = int(s + 0.5);
  if (t >= 3600)
    std::snprintf(buf, sizeof buf, "%dh%02dm", t / 3600, t / 60 % 60);
  else
    std::snprintf(buf, sizeof buf, "%dm%02ds", t / 60, t % 60);
  return buf;
}

// A progress line rewritten in place on a terminal; plain lines every 10 s elsewhere.
class ProgressPrinter {
 public:
  ProgressPrinter(std::size_t skipped, const TimeLeft& time_left)
      : tty_(::isatty(2) != 0), skipped_(skipped), time_left_(time_left) {}
  void operator()(const StudyProgress& p) {
    const bool last = p.done == p.total;
    if (!tty_ && !last && p.elapsed_s < next_line_s_) return;
    next_line_s_ = p.elapsed_s + 10.0;
    const double rate = p.elapsed_s > 0 ? double(p.done) / p.elapsed_s : 0.0;
    const double left = time_left_.seconds_left(p.elapsed_s).value_or(0.0);
    std::fprintf(stderr, "%sstudy: %zu/%zu runs (%zu already stored), %.1f runs/s, %s left%s",
                 tty_ ? "\r" : "", p.done, p.total, skipped_, rate, clock_text(left).c_str(),
                 tty_ && !last ? "   " : "\n");
    std::fflush(stderr);
  }

 private:
  bool tty_;
  std::size_t skipped_;
  const TimeLeft& time_left_;
  double next_line_s_ = 0.0;
};

int run_report(const std::string& dir);

// What the registry says of each of the study's planners, for study.json.
std::vector<PlannerAbout> planners_about(const std::vector<std::string>& names,
                                         const std::vector<ExternalPlanner>& external) {
  std::vector<PlannerAbout> about;
  for (const auto& name : names) {
    if (const PlannerEntry* e = find_planner(name)) {
      about.push_back({name, std::string(to_string(e->family)), e->colour, e->source});
    }
    for (const ExternalPlanner& x : external) {
      if (x.name == name) about.push_back({name, std::string(to_string(x.family)), "", x.source});
    }
  }
  return about;
}

// The study's planners in the order it names them: the registry's configured (with the preset's
// defaults and the overrides), the external ones as they came. An external planner's name must
// be one a run id can hold and no registry planner's.
PlannerFactories study_planners(const StudySpec& spec, const std::vector<ExternalPlanner>& external,
                                const std::vector<ParamOverride>& overrides, const Preset& preset) {
  std::vector<std::string> registered;
  for (const auto& name : spec.planners) {
    const bool is_external = std::any_of(external.begin(), external.end(),
                                         [&](const ExternalPlanner& x) { return x.name == name; });
    if (!is_external) registered.push_back(name);
  }
  for (const ExternalPlanner& x : external) {
    if (x.name.empty() || run_id_name(x.name) != x.name) {
      throw InputError("planner name '" + x.name +
                       "': a study's planner is named in lower-case letters, digits and '-'");
    }
    if (find_planner(x.name) != nullptr) {
      throw InputError("planner name '" + x.name +
                       "' is a registered planner's; give the external planner another name");
    }
  }
  PlannerFactories configured = configure_planners(registered, overrides, preset.planner_defaults);
  PlannerFactories factories;
  for (const auto& name : spec.planners) {
    const auto x = std::find_if(external.begin(), external.end(),
                                [&](const ExternalPlanner& e) { return e.name == name; });
    if (x != external.end()) {
      factories.emplace_back(name, x->make);
      continue;
    }
    const auto c = std::find_if(configured.begin(), configured.end(),
                                [&](const auto& f) { return f.first == name; });
    factories.push_back(*c);
  }
  return factories;
}

}  // namespace

int run_study_command(StudyOptions& o) {
  StudySpec& spec = o.spec;
  std::vector<ParamOverride> planner_overrides;
  const Preset preset = o.run.resolve(&planner_overrides);
  spec.preset = preset.name;
  std::vector<std::string> every_planner;
  for (const auto& e : planner_registry()) every_planner.push_back(e.name);
  apply_study_preset(spec, {o.planners_given, o.uavs_given, o.out_given}, every_planner, o.out);
  if (o.jobs < 1) throw InputError("--jobs must be at least 1");
  check_grid(spec);
  if (!o.courses.empty()) {
    if (!o.grid_options_given.empty()) {
      throw InputError("--courses gives the study's scenarios, so " + o.grid_options_given.front() +
                       " does not apply");
    }
    spec.courses = read_course_folder(o.courses, preset.world);
    for (const auto& c : spec.courses) {
      const std::string legs = describe_short_legs(c.scenario, preset.sim.acceptance_radius_m);
      if (!legs.empty()) std::fprintf(stderr, "study: %s: %s\n", c.name.c_str(), legs.c_str());
    }
    spec.courses_folder = std::filesystem::absolute(o.courses).lexically_normal().string();
  }
  check_study_limits(spec, preset);
  const PlannerFactories factories =
      study_planners(spec, o.external_planners, planner_overrides, preset);
  const Shard shard = o.shard.empty() ? Shard{} : parse_shard(o.shard);

  // Rank 0 (the only rank without MPI) owns the store and decides what is left to run.
  StudyRanks ranks;
  std::string settings = study_settings_json(spec, preset, planner_overrides);
  std::optional<ResultsStore> store;
  StudyPlan plan;
  bool ok = true;
  std::string error;
  if (ranks.coordinator()) {
    try {
      store.emplace(o.out);
      settings = settings_for_store(settings, store->settings(), canonical_planner_key);
      plan = plan_study(spec, shard, settings, *store);
    } catch (const InputError& e) {
      ok = false;
      error = e.what();
    }
  } else {
    plan.runs = runs_of(spec, shard);  // what rank 0's indices point into
  }
  const std::vector<std::uint32_t> share = ranks.deal(plan.pending, ok);
  if (!ok) {
    if (ranks.coordinator()) throw InputError(error);
    return 2;
  }
  std::vector<RunKey> mine;
  for (const std::uint32_t i : share) mine.push_back(plan.runs[i]);

  if (!ranks.coordinator()) {
    try {
      StudyCallbacks callbacks;
      callbacks.on_batch = [&](std::vector<RunRecord>&& batch) { ranks.send(batch); };
      if (o.check) callbacks.inspect_traced_run = check_hook(preset);
      run_study(mine, spec, preset, factories, o.jobs, callbacks);
      ranks.send_done();
    } catch (...) {
      ranks.abort_all(1);
      throw;
    }
    return 0;
  }

  std::fprintf(
      stderr, "study: %zu runs in the grid, %zu already in %s, %zu to do on %d workers%s\n",
      plan.runs.size(), plan.runs.size() - plan.pending.size(), o.out.c_str(), plan.pending.size(),
      o.jobs, ranks.size() > 1 ? (" x " + std::to_string(ranks.size()) + " ranks").c_str() : "");
  // Written now as well as at the end, so that the report of an interrupted study knows its
  // seed, preset and grid.
  write_study_json(o.out, spec, settings, planners_about(spec.planners, o.external_planners), "");
  try {
    std::vector<RunKey> pending;
    for (const std::uint32_t i : plan.pending) pending.push_back(plan.runs[i]);
    TimeLeft time_left(std::move(pending));
    ProgressPrinter progress(plan.runs.size() - plan.pending.size(), time_left);
    if (o.exit_on_interrupt) {
      say_what_is_kept_on_interrupt(o.out, plan.runs.size() - plan.pending.size(),
                                    plan.runs.size());
    }
    std::size_t stored = 0;
    const auto started = std::chrono::steady_clock::now();
    const auto keep = [&](std::vector<RunRecord>&& batch) {
      for (const RunRecord& r : batch) time_left.finished(r.key, r.cost_s);
      store->add(batch);
      stored += batch.size();
      g_runs_stored += batch.size();
    };
    const auto report_progress = [&] {
      progress({stored, plan.pending.size(),
                std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count()});
    };
    StudyCallbacks callbacks;
    callbacks.on_batch = keep;
    callbacks.on_progress = [&](const StudyProgress&) {
      if (o.poll) o.poll();
      ranks.receive(keep, false);
      report_progress();
    };
    if (o.check) callbacks.inspect_traced_run = check_hook(preset);
    run_study(mine, spec, preset, factories, o.jobs, callbacks);
    ranks.receive(keep, true);
    if (ranks.size() > 1) report_progress();
  } catch (const CheckFailed& e) {
    ranks.abort_all(1);
    std::fprintf(stderr, "\nstudy --check: %s\n", e.what());
    return 1;
  } catch (...) {
    ranks.abort_all(1);
    throw;
  }

  store->export_csv(o.out);
  // The trace of Fig. 4.10 and the replays of the worst runs are flown again for the report;
  // without one, they are not (the same command without --no-report, having nothing left to
  // run, flies them and writes the report).
  const auto fly = [&](const RunKey& key) { return fly_again(key, spec, preset, factories); };
  std::string trajectory;
  if (const auto key = o.report ? trajectory_run(*store, spec) : std::nullopt) {
    trajectory = write_trajectory_trace(o.out, fly(*key), preset);
  }
  write_study_json(o.out, spec, settings, planners_about(spec.planners, o.external_planners),
                   trajectory);
  if (o.report) write_replays(o.out, replay_runs(*store, spec), fly, preset);
  std::fprintf(stderr, "study: %zu runs stored in %s/results.sqlite (runs.csv, uavs.csv)\n",
               store->run_count(), o.out.c_str());
  return o.report ? run_report(o.out) : 0;
}

namespace {

int run_report(const std::string& dir) {
  return run_python_script(UAVCA_REPORT_SCRIPT, "UAVCA_REPORT_SCRIPT", {dir});
}

int run_report_command(const std::string& dir) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) throw InputError("no study folder '" + dir + "'");
  if (std::filesystem::exists(std::filesystem::path(dir) / "results.sqlite")) {
    ResultsStore(dir).export_csv(dir);
  }
  return run_report(dir);
}

int run_merge(const std::string& out, const std::vector<std::string>& shards, bool add) {
  namespace fs = std::filesystem;
  const bool existing = fs::exists(fs::path(out) / "results.sqlite");
  if (existing && !add) {
    throw InputError("'" + out + "' already holds a results store; merge into a new folder, or " +
                     "give --add to add the shards' runs to it");
  }
  // Everything that could refuse the merge is checked before anything is written (SPEC 8: exit
  // status 2 leaves no output): each shard's store, one setting for all (the first store's that
  // has any), no run twice.
  std::string settings, settings_of;  // the settings, and the folder they were first read from
  std::map<std::string, std::string> owner;  // run id -> the folder holding it
  const auto check = [&](const std::string& dir, const ResultsStore& store) {
    const std::string theirs = store.settings();  // empty: a store with no runs yet
    if (!theirs.empty() && settings.empty()) {
      settings = theirs;
      settings_of = dir;
    }
    if (!theirs.empty() && theirs != settings) {
      throw InputError("'" + dir + "' holds runs made with other settings than '" + settings_of +
                       "'");
    }
    for (const auto& id : store.finished_run_ids()) {
      const auto [at, fresh] = owner.emplace(id, dir);
      if (!fresh) {
        throw InputError("run " + id + " is in both '" + at->second + "' and '" + dir + "'");
      }
    }
  };
  if (existing) check(out, ResultsStore(out));
  for (const auto& dir : shards) {
    if (!fs::exists(fs::path(dir) / "results.sqlite")) {
      throw InputError("no results store in '" + dir + "'");
    }
    check(dir, ResultsStore(dir));
  }
  ResultsStore into(out);
  for (const auto& dir : shards) into.merge_from(ResultsStore(dir));
  into.export_csv(out);
  std::fprintf(stderr, "merge: %zu runs in %s/results.sqlite\n", into.run_count(), out.c_str());
  return 0;
}

}  // namespace

void add_study(CLI::App& app, Action& action) {
  auto o = std::make_shared<StudyOptions>();
  auto* cmd = app.add_subcommand(
      "study",
      "Run a study: every planner on the same seeded scenarios over a grid of fields "
      "and UAV counts, in parallel, into DIR/results.sqlite (resumable), then the report. "
      "With no flags, the thesis study; --preset compare runs every planner on the thesis "
      "grid and 32 UAVs into results-compare/.");
  cmd->add_option("--planners", o->spec.planners,
                  "planners, comma-separated (none is the baseline)")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--uavs", o->spec.uav_counts, "UAV counts, comma-separated")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--fields", o->spec.fields_m, "field sizes in metres, comma-separated")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--scenarios", o->spec.scenarios, "scenarios per configuration")
      ->capture_default_str();
  cmd->add_option("--courses", o->courses,
                  "a folder of the test bed's .course files: each is a scenario, flown by every "
                  "planner (instead of the seeded grid of --fields, --uavs, --scenarios)");
  cmd->add_option("--seed", o->spec.seed, "the study's seed (scenario s has its own derived seed)")
      ->capture_default_str();
  cmd->add_option("--jobs", o->jobs, "worker threads (default: all cores)")->capture_default_str();
  cmd->add_option("--out", o->out, "results folder")->capture_default_str();
  cmd->add_option("--shard", o->shard,
                  "run only shard K of N (K/N) of the grid, for batch systems");
  cmd->add_flag("!--no-report", o->report,
                "skip the figures, report.md and the runs flown again for them (the replays of "
                "the worst runs, the trace of Fig. 4.10)");
  cmd->add_flag("--check", o->check,
                "fly every run with its trace (kept in memory) and re-check it with the "
                "independent checker (as `uavca check`); a disagreement stops the study with "
                "exit status 1, naming the run and the disagreements");
  o->run.add_to(*cmd);
  cmd->callback([o, cmd, &action] {
    o->planners_given = cmd->count("--planners") > 0;
    o->uavs_given = cmd->count("--uavs") > 0;
    o->out_given = cmd->count("--out") > 0;
    for (const char* grid : {"--uavs", "--fields", "--scenarios", "--seed"}) {
      if (cmd->count(grid) > 0) o->grid_options_given.push_back(grid);
    }
    action = [o] { return run_study_command(*o); };
  });

  auto report_dir = std::make_shared<std::string>();
  auto* report = app.add_subcommand(
      "report", "Write DIR/figures (PNG, SVG) and DIR/report.md from a study's results.");
  report->add_option("dir", *report_dir, "study folder")->required();
  report->callback(
      [report_dir, &action] { action = [report_dir] { return run_report_command(*report_dir); }; });

  auto merge_out = std::make_shared<std::string>();
  auto merge_in = std::make_shared<std::vector<std::string>>();
  auto merge_add = std::make_shared<bool>(false);
  auto* merge = app.add_subcommand(
      "merge", "Join shard stores into one (refusing duplicate runs and mismatched settings).");
  merge->add_option("--out", *merge_out, "merged results folder (a new one, unless --add)")
      ->required();
  merge->add_flag("--add", *merge_add, "add the shards' runs to the store already in --out");
  merge->add_option("dirs", *merge_in, "shard folders")->required();
  merge->callback([merge_out, merge_in, merge_add, &action] {
    action = [merge_out, merge_in, merge_add] {
      return run_merge(*merge_out, *merge_in, *merge_add);
    };
  });
}

}  // namespace uavca::app
