#pragma once
// Shared by the mdp tests: a coarse model that solves in milliseconds, and a private cache
// folder so that no test touches the user's real cache.
#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <system_error>

#include "core/angle.hpp"
#include "planners/mdp/mdp_params.hpp"
#include "planners/mdp/policy.hpp"

namespace uavca::mdp_test {

inline constexpr double kEast = 0.5 * kPi;  // a heading, clockwise from north

// 20 m cells over +-160 m and 16 headings: 4,624 states.
inline MdpParams coarse_params() {
  MdpParams p;
  p.half_width_m = 160.0;
  p.spacing_m = 20.0;
  p.heading_bins = 16;
  p.tolerance = 1e-5;
  return p;
}

// A fresh folder under the test temp dir, unique to this process and `name`, removed with
// everything in it when the test ends.
class TempFolder {
 public:
  explicit TempFolder(const std::string& name)
      : path_(std::filesystem::path(::testing::TempDir()) /
              ("uavca-mdp-" + name + "-" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempFolder() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// The default model, solved once per test process (about half a second).
inline const Policy& default_policy() {
  static const Policy policy = solve_policy(MdpParams{});
  return policy;
}

}  // namespace uavca::mdp_test
