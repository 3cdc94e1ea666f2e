#pragma once
// The policy file and the policy cache of the `mdp` planner. STYLE.md keeps file formats in io/,
// but this one is the planner's own private artifact (a cache of its solved value function, read
// only by this planner) and a planner must not depend on io, so its reader and writer live here.
//
// Format (all little-endian), version 1:
//   8 bytes   magic "UAVCAMDP"
//   u32       format version
//   u32       K, the number of model parameters, then K times:
//               u16 name length, the name (e.g. "mdp.discount"), f64 value
//   u32       grid nodes per side, u32 heading bins, u64 state count
//   u32       value iteration sweeps, f64 last residual
//   f64 x N   V by state index (x node, then y node, then heading bin)
//   u64       FNV-1a 64 of every byte before it
// The same parameters give the same bytes: the solve is deterministic and nothing else (no
// time, no host name) is written.
//
// Mismatch rule: a file read with read_policy_file / decode_policy is checked against the
// planner's parameters, and any difference is an InputError naming each differing key with
// both values. The cache (load_or_solve_policy) names its files by a hash of those parameters,
// so a cache file that fails any check is corrupt or stale: it is solved anew and replaced.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "planners/mdp/mdp_params.hpp"
#include "planners/mdp/policy.hpp"

namespace uavca {

inline constexpr std::string_view kPolicyMagic = "UAVCAMDP";
inline constexpr std::uint32_t kPolicyFormatVersion = 1;

[[nodiscard]] std::string encode_policy(const Policy& policy);
// Throws InputError naming `source` and the problem: wrong magic, other format version,
// truncated, trailing bytes, checksum mismatch, or model parameters other than `expected`'s.
[[nodiscard]] Policy decode_policy(std::string_view bytes, const MdpParams& expected,
                                   std::string_view source);

// Writes to a temporary name in the same folder, then renames it over `path`, so a reader
// never sees half a file. Throws InputError when it cannot.
void write_policy_file(const std::filesystem::path& path, const Policy& policy);
// Throws InputError for a missing file and everything decode_policy rejects.
[[nodiscard]] Policy read_policy_file(const std::filesystem::path& path, const MdpParams& expected);

// "mdp-v1-<16 hex digits>.policy": the hex digits are the FNV-1a 64 of the format version and
// of the model parameters' names and exact values.
[[nodiscard]] std::string policy_cache_name(const MdpParams& params);
// The policy cache folder the environment names: $UAVCA_CACHE_DIR, else $XDG_CACHE_HOME/uavca,
// else $HOME/.cache/uavca; none when none is set. `lookup` reads a variable (null or empty when
// unset): the command line passes std::getenv; no library code reads the environment itself.
using EnvironmentLookup = std::function<const char*(const char*)>;
[[nodiscard]] std::optional<std::filesystem::path> policy_cache_dir(
    const EnvironmentLookup& lookup);

enum class PolicySource {
  kCache,     // read from the cache
  kSolved,    // solved here (no cache folder, or no file in it)
  kReSolved,  // the cache file was invalid: solved here and replaced
};

struct LoadedPolicy {
  std::shared_ptr<const Policy> policy;
  PolicySource source = PolicySource::kSolved;
  std::optional<std::filesystem::path> path;  // the cache file, when there is a cache folder
  bool written = false;  // the solved policy was written to `path` (a failure is not fatal)
};

// Loads the policy of `params` from `cache_dir` (created if missing), or solves it and writes it
// there. Throws InputError only for bad parameters (or a solve that does not converge).
[[nodiscard]] LoadedPolicy load_or_solve_policy(
    const MdpParams& params, const std::optional<std::filesystem::path>& cache_dir);

}  // namespace uavca
