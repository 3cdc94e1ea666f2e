// Every seed of fuzz/corpus and every past finding of fuzz/regressions, run through the fuzz
// targets (fuzz/targets.hpp) in the ordinary build: a finding stays fixed, and the seeds stay
// what their names say. A file named `valid-*` must be read whole and one named `invalid-*` must
// be rejected; any other name (a libFuzzer artifact such as crash-<sha1>) need only not fail.
// An escaping exception other than InputError fails the test; under UAVCA_SANITIZE so does any
// sanitizer report.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "fuzz/targets.hpp"

namespace uavca::fuzz {
namespace {

namespace fs = std::filesystem;

// fuzz/ of the source tree, set by tests/CMakeLists.txt.
const fs::path kFuzzDir = UAVCA_FUZZ_DIR;

struct Target {
  std::string_view name;  // the folder under fuzz/corpus and fuzz/regressions
  Verdict (*run)(std::span<const std::uint8_t>);
};

constexpr Target kTargets[] = {
    {"scenario_json", fuzz_scenario_json},
    {"course_file", fuzz_course_file},
    {"qgc_wpl", fuzz_qgc_wpl},
    {"trace_json", fuzz_trace_json},
    {"mavlink_frame", fuzz_mavlink_frame},
};

// By name in test reports, not as bytes.
void PrintTo(const Target& target, std::ostream* os) { *os << target.name; }

// The files of a folder, by name, so that a failure report reads the same on every machine.
std::vector<fs::path> files_in(const fs::path& folder) {
  std::vector<fs::path> out;
  if (!fs::is_directory(folder)) return out;
  for (const auto& entry : fs::directory_iterator(folder)) {
    if (entry.is_regular_file() && entry.path().filename() != "README.md") {
      out.push_back(entry.path());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::uint8_t> bytes_of(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Runs `file` through `target`, checking the verdict its name promises.
void replay(const Target& target, const fs::path& file) {
  SCOPED_TRACE(file.string());
  const std::vector<std::uint8_t> data = bytes_of(file);
  Verdict verdict = Verdict::kRejected;
  try {
    verdict = target.run(data);
  } catch (const std::exception& e) {
    FAIL() << "escaped the reader: " << e.what();
  }
  const std::string name = file.filename().string();
  if (name.starts_with("valid-")) {
    EXPECT_EQ(verdict, Verdict::kAccepted) << "a valid seed was rejected";
  } else if (name.starts_with("invalid-")) {
    EXPECT_EQ(verdict, Verdict::kRejected) << "an invalid seed was accepted";
  }
}

class ReplayCorpus : public testing::TestWithParam<Target> {};

TEST_P(ReplayCorpus, SeedsReadAsTheirNamesSay) {
  const auto seeds = files_in(kFuzzDir / "corpus" / GetParam().name);
  ASSERT_FALSE(seeds.empty()) << "no seeds in fuzz/corpus/" << GetParam().name;
  const auto valid = std::count_if(seeds.begin(), seeds.end(), [](const fs::path& p) {
    return p.filename().string().starts_with("valid-");
  });
  EXPECT_GT(valid, 0) << "fuzz/corpus/" << GetParam().name << " has no valid-* seed";
  for (const auto& file : seeds) replay(GetParam(), file);
}

TEST_P(ReplayCorpus, PastFindingsStayFixed) {
  // The folder is kept (with its README.md) even when empty, so a missing one is a mistake.
  ASSERT_TRUE(fs::is_directory(kFuzzDir / "regressions" / GetParam().name));
  for (const auto& file : files_in(kFuzzDir / "regressions" / GetParam().name)) {
    replay(GetParam(), file);
  }
}

INSTANTIATE_TEST_SUITE_P(Targets, ReplayCorpus, testing::ValuesIn(kTargets),
                         [](const testing::TestParamInfo<Target>& info) {
                           return std::string(info.param.name);
                         });

// A corpus folder without a target here would never be replayed.
TEST(FuzzCorpus, EveryCorpusFolderHasATarget) {
  for (const auto& entry : fs::directory_iterator(kFuzzDir / "corpus")) {
    const std::string name = entry.path().filename().string();
    EXPECT_TRUE(std::any_of(std::begin(kTargets), std::end(kTargets),
                            [&](const Target& t) { return t.name == name; }))
        << "fuzz/corpus/" << name << " has no target in this test";
  }
}

}  // namespace
}  // namespace uavca::fuzz
