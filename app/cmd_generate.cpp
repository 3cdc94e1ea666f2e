// uavca generate: a thesis scenario (4.1), seeded and nested.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>

#include "commands.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "io/scenario_json.hpp"
#include "option_checks.hpp"
#include "run_options.hpp"
#include "world/generator.hpp"

namespace uavca::app {
namespace {

struct GenerateOptions {
  int uavs = 16;
  double field_m = 500.0;
  bool field_given = false;
  std::optional<double> density_per_km2;  // UAVs per square kilometre: sets the field
  std::uint64_t seed = 1;
  std::string out;
  RunOptions run;
};

int run_generate(const GenerateOptions& o) {
  Preset preset = o.run.resolve(nullptr);
  check_writable(o.out);
  double field_m = o.field_m;
  if (o.density_per_km2) {
    if (o.field_given) throw InputError("give --field or --density, not both");
    if (!(*o.density_per_km2 > 0.0)) throw InputError("--density must be positive");
    // The side of the square that holds the UAVs at this density, to the metre.
    field_m = std::round(1000.0 * std::sqrt(double(o.uavs) / *o.density_per_km2));
    std::fprintf(stderr, "generate: %d UAVs at %g per km2: a field of %.0f m\n", o.uavs,
                 *o.density_per_km2, field_m);
  }
  const Field field{field_m, preset.world.cell_m};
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
      ->check(whole_number(1, std::numeric_limits<int>::max()))
      ->capture_default_str();
  cmd->add_option("--field", o->field_m, "side of the square field, metres")
      ->check(positive_number())
      ->capture_default_str();
  cmd->add_option("--density", o->density_per_km2,
                  "UAVs per square kilometre: the field is the square that holds --uavs at this "
                  "density (the thesis's 16 UAVs in 500 m are 64 per km2)")
      ->check(positive_number());
  cmd->add_option("--seed", o->seed, "seed of the random draw")->capture_default_str();
  cmd->add_option("-o,--out", o->out, "scenario file to write (JSON)")->required();
  o->run.add_to(*cmd);
  cmd->callback([o, cmd, &action] {
    o->field_given = cmd->count("--field") > 0;
    action = [o] { return run_generate(*o); };
  });
}

}  // namespace uavca::app
