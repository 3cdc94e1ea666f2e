// uavca: multi-UAV collision avoidance, the command line. The only place that prints and the
// only place that turns errors into exit statuses.
#include <CLI/CLI.hpp>
#include <cstdlib>
#include <exception>
#include <iostream>

#include "commands.hpp"
#include "core/error.hpp"
#include "core/limits.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "uavca: simulate fixed-wing UAVs flying waypoint missions in shared airspace, "
      "detect conflicts by closest point of approach, and resolve them with pluggable "
      "planners."};
  app.set_version_flag("--version", "uavca 0.1.0");
  app.require_subcommand(1);
  uavca::app::Action action;
  uavca::app::add_generate(app, action);
  uavca::app::add_simulate(app, action);
  uavca::app::add_detect(app, action);
  uavca::app::add_catalogue(app, action);
  uavca::app::add_study(app, action);
  uavca::app::add_replay(app, action);
  uavca::app::add_mdp_solve(app, action);
  uavca::app::add_export(app, action);
  uavca::app::add_link(app, action);
  uavca::app::add_check(app, action);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    // The environment is read here, once, and handed to the library.
    if (const char* text = std::getenv("UAVCA_LIMITS"))
      uavca::install_limits(uavca::parse_limits(text));
    return action ? action() : 2;
  } catch (const uavca::InputError& e) {
    std::cerr << "uavca: " << e.what() << "\n";
    return 2;
  } catch (const uavca::WriteError& e) {
    std::cerr << "uavca: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "uavca: internal error: " << e.what() << "\n";
    return 1;
  }
}
