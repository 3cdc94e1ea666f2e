#pragma once
// A folder of the test bed's course files as a study's scenarios (`uavca study --courses DIR`):
// each `*.course` file is one scenario, named by its file name, in file-name order.
#include <filesystem>
#include <vector>

#include "sim/sim_params.hpp"
#include "study/study_spec.hpp"

namespace uavca {

// Every course of `dir`, read and checked before a run starts: a malformed file is an
// InputError naming it and its line; so is a folder with no course, or two files whose names
// spell the same run id.
[[nodiscard]] std::vector<GivenScenario> read_course_folder(const std::filesystem::path& dir,
                                                            const WorldDefaults& defaults);

}  // namespace uavca
