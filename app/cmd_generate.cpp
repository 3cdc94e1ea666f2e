// uavca generate: a thesis scenario (4.1), seeded and nested.
#include <cstdint>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "core/atomic_file.hpp"
#include "io/scenario_json.hpp"
#include "run_options.hpp"
#include "world/generator.hpp"

namespace uavca::app {
namespace {

struct GenerateOptions {
  int uavs = 16;
  double field_m = 500.0;
  std::uint64_t seed = 1;
  std::string out;
  RunOptions run;
};

int run_generate(const GenerateOptions& o) {
  Preset preset = o.run.resolve(nullptr);
  check_writable(o.out);
  const Field field{o.field_m, preset.world.cell_m};
  const UavSpec spec = preset.world.uav_spec();
  const Scenario s = generate_scenario(field, spec, o.uavs, o.seed, preset.generator);
  write_file_atomically(o.out, scenario_to_json(s));
  return 0;
}

}  // namespace

void add_generate(CLI::App& app, Action& action) {
  auto o = std::make_shared<GenerateOptions>();
  auto* cmd = app.add_subcommand(
      "generate",
      "Write a thesis scenario: each UAV a random start and waypoints one leg apart (thesis 4.1). "
      "The N-UAV scenario of a seed is the first N UAVs of any larger one.");
  cmd->add_option("--uavs", o->uavs, "number of UAVs")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--field", o->field_m, "side of the square field, metres")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "seed of the random draw")->capture_default_str();
  cmd->add_option("-o,--out", o->out, "scenario file to write (JSON)")->required();
  o->run.add_to(*cmd);
  cmd->callback([o, &action] { action = [o] { return run_generate(*o); }; });
}

}  // namespace uavca::app
