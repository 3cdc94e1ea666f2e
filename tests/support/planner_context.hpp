#pragma once
// The planners' context for tests: the policy cache folder CTest sets (UAVCA_CACHE_DIR, in the
// build folder), so that the mdp planner's policy is solved once for the whole suite. Tests,
// like the command line, read the environment; the library does not.
#include <cstdlib>

#include "planners/registry.hpp"

namespace uavca::testing_support {

inline PlannerContext test_planner_context() {
  const char* dir = std::getenv("UAVCA_CACHE_DIR");
  return {dir && *dir ? std::optional<std::filesystem::path>(dir) : std::nullopt};
}

}  // namespace uavca::testing_support
