#pragma once
// Drives the real `uavca` binary (its path is compiled in as UAVCA_BINARY): each test gets a
// fresh temporary folder for its scenario files and outputs.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace uavca::e2e {

namespace fs = std::filesystem;

struct CliResult {
  bool exited = false;  // false: killed by a signal (never allowed)
  int status = -1;
  std::string out;
  std::string err;
};

inline std::string quoted(const std::string& s) {
  std::string q = "'";
  for (const char c : s) {
    if (c == '\'')
      q += "'\\''";
    else
      q += c;
  }
  return q + "'";
}

inline std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream buf;
  buf << in.rdbuf();
  return buf.str();
}

// Whether `done` comes true within `patience`, asked every 10 ms: how these tests wait for a
// process they started, however slow the machine (the sanitizers, valgrind, a loaded CI).
template <class Done>
bool eventually(const Done& done, std::chrono::minutes patience = std::chrono::minutes(5)) {
  const auto deadline = std::chrono::steady_clock::now() + patience;
  while (!done()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

class CliTest : public testing::Test {
 protected:
  void SetUp() override {
    const auto* info = testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("uavca_e2e_" + std::to_string(::getpid()) + "_" +
                                        info->test_suite_name() + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "io");
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A file in the test's folder; returns its path.
  std::string write(const std::string& name, const std::string& text) const {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
  [[nodiscard]] std::string path(const std::string& name) const { return (dir_ / name).string(); }

  // Runs `uavca ARGS` (ARGS already shell-quoted where needed) with stdout and stderr captured,
  // after the environment assignments `env` (`NAME=value `, shell-quoted), if any.
  CliResult run_with_env(const std::string& env, const std::string& args) const {
    const fs::path out = dir_ / "io" / "stdout", err = dir_ / "io" / "stderr";
    const std::string cmd = env + quoted(UAVCA_BINARY) + " " + args + " >" + quoted(out.string()) +
                            " 2>" + quoted(err.string()) + " </dev/null";
    const int raw = std::system(cmd.c_str());
    CliResult r;
    r.exited = raw != -1 && WIFEXITED(raw);
    r.status = r.exited ? WEXITSTATUS(raw) : -1;
    r.out = read_all(out);
    r.err = read_all(err);
    return r;
  }
  CliResult run(const std::string& args) const { return run_with_env("", args); }

  // Runs and parses stdout as JSON, failing the test on a non-zero status.
  nlohmann::json run_json(const std::string& args) const {
    const CliResult r = run(args);
    EXPECT_TRUE(r.exited);
    EXPECT_EQ(r.status, 0) << args << "\n" << r.err;
    try {
      return nlohmann::json::parse(r.out);
    } catch (const std::exception& e) {
      ADD_FAILURE() << "stdout is not JSON (" << e.what() << "): " << r.out;
      return {};
    }
  }

  // Every file in the test folder but the captured stdout/stderr.
  [[nodiscard]] std::vector<std::string> files() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) {
      if (e.path().filename() != "io") names.push_back(e.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
  }

  fs::path dir_;
};

// Hand-built encounters (SPEC 8 scenario format, defaults for everything else).
inline constexpr const char* kHeadOn =
    R"({"uavs":[{"id":"a","start":[100,250],"waypoints":[[400,250]]},)"
    R"({"id":"b","start":[400,250],"waypoints":[[100,250]]}]})";
// Both reach (250, 250) at t = 30 s.
inline constexpr const char* kCrossing90 =
    R"({"uavs":[{"id":"a","start":[100,250],"waypoints":[[400,250]]},)"
    R"({"id":"b","start":[250,100],"waypoints":[[250,400]]}]})";
// Head-on on lines 20 m apart.
inline constexpr const char* kMiss20 =
    R"({"uavs":[{"id":"a","start":[100,250],"waypoints":[[400,250]]},)"
    R"({"id":"b","start":[400,270],"waypoints":[[100,270]]}]})";

}  // namespace uavca::e2e
