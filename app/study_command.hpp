#pragma once
// `uavca study` as a function: the options of the command and the run of it, for the command
// line and for the Python module (python/), which run the same study the same way.
#include <algorithm>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "plan/planner.hpp"
#include "run_options.hpp"
#include "study/study_spec.hpp"

namespace uavca::app {

// A planner the registry does not hold, flown beside its planners under its own name (a
// planner written in Python). Its runs are stored and resumed by that name: the study cannot
// tell a changed planner of the same name from the one it stored.
struct ExternalPlanner {
  std::string name;
  PlannerFactory make;
  PlannerFamily family = PlannerFamily::kVelocityPolicy;
  std::string source;  // what it is, for study.json and the report
};

struct StudyOptions {
  StudySpec spec;
  int jobs = int(std::max(1u, std::thread::hardware_concurrency()));
  std::string out = "results";
  std::string shard;    // "K/N"
  std::string courses;  // a folder of course files: the study's scenarios
  bool report = true;
  bool check = false;  // every run re-checked from its trace by the independent checker
  RunOptions run;
  // What the command line gave, so that a study preset fills in only the rest.
  bool planners_given = false, uavs_given = false, out_given = false;
  std::vector<std::string> grid_options_given;  // --uavs, --fields, ..., for --courses to refuse
  // Planners beside the registry's, each named in spec.planners too.
  std::vector<ExternalPlanner> external_planners;
  // Whether SIGINT and SIGTERM end the process after saying what is stored (the command line);
  // a host with its own handling of them (Python's KeyboardInterrupt) keeps it.
  bool exit_on_interrupt = true;
  // Called on the calling thread between batches of runs: the host's chance to stop the study
  // (by throwing; what is stored stays stored). Python checks for a KeyboardInterrupt here.
  std::function<void()> poll;
};

// Runs the study of `o` into o.out (resuming what is stored there) and, with o.report, writes
// its report; returns the command's exit status. InputError for bad options.
int run_study_command(StudyOptions& o);

}  // namespace uavca::app
