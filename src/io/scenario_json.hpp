#pragma once
// The scenario file (SPEC 8), read strictly: unknown keys, wrong types, NaN or infinite
// numbers, points outside the field, non-positive speeds or turn rates, duplicate ids and empty
// waypoint lists are InputErrors that name the field and the UAV.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <string_view>

#include "sim/sim_params.hpp"
#include "world/scenario.hpp"

namespace uavca {

// `source` names the input in messages (a file name). What the file leaves out comes from
// `defaults`; what it states wins over them, but for the keys in `given` (those the user set
// explicitly, `--set speed_mps=10`), whose defaults win over the file: the field's size and cell,
// and every UAV's speed and turn rate, its own included.
[[nodiscard]] Scenario parse_scenario(std::string_view json_text, const WorldDefaults& defaults,
                                      std::string_view source,
                                      std::span<const std::string> given = {});
// As parse_scenario, of a document already parsed (one built in memory: the Python module's
// scenarios), with the same checks and messages.
[[nodiscard]] Scenario parse_scenario_document(const nlohmann::json& document,
                                               const WorldDefaults& defaults,
                                               std::string_view source,
                                               std::span<const std::string> given = {});
[[nodiscard]] Scenario load_scenario(const std::filesystem::path& path,
                                     const WorldDefaults& defaults,
                                     std::span<const std::string> given = {});
[[nodiscard]] std::string scenario_to_json(const Scenario& scenario);

// Reads a whole file; InputError when it cannot be read.
[[nodiscard]] std::string read_text_file(const std::filesystem::path& path);

}  // namespace uavca
