// The policy file: deterministic bytes that round-trip, every kind of bad file rejected with an
// InputError naming the problem, and the cache: solved and written once, then read.
#include "planners/mdp/policy_file.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <string>

#include "core/error.hpp"
#include "mdp_test_support.hpp"

namespace uavca {
namespace {

namespace fs = std::filesystem;

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

// The InputError's message, or "" when `f` does not throw one.
template <class F>
std::string input_error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

class PolicyFile : public testing::Test {
 protected:
  const MdpParams params_ = mdp_test::coarse_params();
  const Policy policy_ = solve_policy(params_);
  const std::string bytes_ = encode_policy(policy_);
};

TEST_F(PolicyFile, SameParametersSameBytes) {
  EXPECT_EQ(encode_policy(solve_policy(params_)), bytes_);
  EXPECT_EQ(bytes_.substr(0, 8), "UAVCAMDP");
  // Header, table of one double per state, checksum.
  EXPECT_GT(bytes_.size(), policy_.model().state_count() * 8 + 8);
}

TEST_F(PolicyFile, RoundTripsByteIdentically) {
  const mdp_test::TempFolder folder("roundtrip");
  const fs::path path = folder.path() / "p.policy";
  write_policy_file(path, policy_);
  EXPECT_EQ(read_bytes(path), bytes_);
  const Policy back = read_policy_file(path, params_);
  EXPECT_EQ(encode_policy(back), bytes_);
  EXPECT_EQ(back.solve_info().iterations, policy_.solve_info().iterations);
  // No temporary file is left beside it.
  EXPECT_EQ(std::distance(fs::directory_iterator(path.parent_path()), fs::directory_iterator{}), 1);
}

TEST_F(PolicyFile, RejectsAWrongMagic) {
  std::string bad = bytes_;
  bad[0] = 'X';
  EXPECT_NE(input_error_of([&] { (void)decode_policy(bad, params_, "f"); }).find("wrong magic"),
            std::string::npos);
  EXPECT_NE(input_error_of([&] { (void)decode_policy("", params_, "f"); }).find("wrong magic"),
            std::string::npos);
}

TEST_F(PolicyFile, RejectsAnotherVersion) {
  std::string bad = bytes_;
  bad[8] = char(kPolicyFormatVersion + 1);
  const std::string e = input_error_of([&] { (void)decode_policy(bad, params_, "f"); });
  EXPECT_NE(e.find("format version 2"), std::string::npos) << e;
}

TEST_F(PolicyFile, RejectsATruncatedFile) {
  for (const std::size_t keep :
       {std::size_t(10), std::size_t(40), std::size_t(300), bytes_.size() / 2, bytes_.size() - 1}) {
    const std::string e =
        input_error_of([&] { (void)decode_policy(bytes_.substr(0, keep), params_, "f"); });
    EXPECT_NE(e.find("truncated"), std::string::npos) << keep << ": " << e;
  }
  const std::string e = input_error_of([&] { (void)decode_policy(bytes_ + "x", params_, "f"); });
  EXPECT_NE(e.find("trailing"), std::string::npos) << e;
}

TEST_F(PolicyFile, RejectsACorruptTable) {
  std::string bad = bytes_;
  bad[bad.size() - 100] ^= 0x10;
  const std::string e = input_error_of([&] { (void)decode_policy(bad, params_, "f"); });
  EXPECT_NE(e.find("checksum"), std::string::npos) << e;
}

TEST_F(PolicyFile, NamesTheModelParametersThatDiffer) {
  MdpParams other = params_;
  other.discount = 0.9;
  other.turn_cost = 0.5;
  const std::string e = input_error_of([&] { (void)decode_policy(bytes_, other, "cached"); });
  EXPECT_NE(e.find("cached"), std::string::npos) << e;
  EXPECT_NE(e.find("mdp.discount is 0.9"), std::string::npos) << e;
  EXPECT_NE(e.find("mdp.turn_cost"), std::string::npos) << e;
  EXPECT_EQ(e.find("mdp.spacing_m"), std::string::npos) << e;
  // The online parameters are not the model's: a policy serves any of them.
  MdpParams online = params_;
  online.fusion = FusionRule::kMin;
  online.route_cost = 3.0;
  EXPECT_EQ(encode_policy(decode_policy(bytes_, online, "f")), bytes_);
  EXPECT_EQ(policy_cache_name(online), policy_cache_name(params_));
}

TEST_F(PolicyFile, MissingOrUnwritableFilesAreInputErrors) {
  const mdp_test::TempFolder folder("missing");
  const fs::path dir = folder.path();
  EXPECT_NE(input_error_of([&] { (void)read_policy_file(dir / "none", params_); }), "");
  EXPECT_NE(input_error_of([&] { write_policy_file(dir / "no" / "such" / "p", policy_); }), "");
}

TEST(PolicyCache, NamedByVersionAndModelParameters) {
  const MdpParams p = mdp_test::coarse_params();
  const std::string name = policy_cache_name(p);
  EXPECT_EQ(name.rfind("mdp-v1-", 0), 0u) << name;
  EXPECT_EQ(name.size(), std::string("mdp-v1-0123456789abcdef.policy").size());
  MdpParams q = p;
  q.intruder_turn_prob = 0.31;
  EXPECT_NE(policy_cache_name(q), name);
}

TEST(PolicyCache, SolvesOnceThenReads) {
  const mdp_test::TempFolder folder("cache");
  const fs::path dir = folder.path() / "sub";  // created when missing
  const MdpParams p = mdp_test::coarse_params();
  const LoadedPolicy first = load_or_solve_policy(p, dir);
  EXPECT_EQ(first.source, PolicySource::kSolved);
  ASSERT_TRUE(first.path.has_value());
  EXPECT_TRUE(first.written);
  EXPECT_EQ(*first.path, dir / policy_cache_name(p));
  const auto written_at = fs::last_write_time(*first.path);

  const LoadedPolicy second = load_or_solve_policy(p, dir);
  EXPECT_EQ(second.source, PolicySource::kCache);
  EXPECT_EQ(fs::last_write_time(*first.path), written_at);  // not written again
  EXPECT_EQ(encode_policy(*second.policy), encode_policy(*first.policy));
}

TEST(PolicyCache, ReplacesACorruptFile) {
  const mdp_test::TempFolder folder("corrupt");
  const fs::path dir = folder.path();
  const MdpParams p = mdp_test::coarse_params();
  write_bytes(dir / policy_cache_name(p), "UAVCAMDP garbage");
  const LoadedPolicy loaded = load_or_solve_policy(p, dir);
  EXPECT_EQ(loaded.source, PolicySource::kReSolved);
  EXPECT_TRUE(loaded.written);
  EXPECT_EQ(read_bytes(dir / policy_cache_name(p)), encode_policy(*loaded.policy));
}

TEST(PolicyCache, AWriteFailureIsNotFatal) {
  const mdp_test::TempFolder folder("unwritable");
  const fs::path dir = folder.path();
  write_bytes(dir / "file", "not a folder");
  const LoadedPolicy loaded = load_or_solve_policy(mdp_test::coarse_params(), dir / "file");
  EXPECT_EQ(loaded.source, PolicySource::kSolved);
  EXPECT_FALSE(loaded.written);
  ASSERT_NE(loaded.policy, nullptr);
  // No cache folder at all: solved in memory.
  EXPECT_FALSE(load_or_solve_policy(mdp_test::coarse_params(), std::nullopt).path.has_value());
}

TEST(PolicyCache, TheFolderTheEnvironmentNames) {
  // The lookup stands for the environment: the library is handed one, never reads its own.
  using Env = std::map<std::string, std::string>;
  const auto folder = [](const Env& env) {
    return policy_cache_dir([&](const char* name) -> const char* {
      const auto it = env.find(name);
      return it == env.end() ? nullptr : it->second.c_str();
    });
  };
  EXPECT_EQ(
      folder({{"UAVCA_CACHE_DIR", "/tmp/u"}, {"XDG_CACHE_HOME", "/tmp/x"}, {"HOME", "/tmp/h"}}),
      fs::path("/tmp/u"));
  EXPECT_EQ(folder({{"XDG_CACHE_HOME", "/tmp/x"}, {"HOME", "/tmp/h"}}), fs::path("/tmp/x/uavca"));
  EXPECT_EQ(folder({{"UAVCA_CACHE_DIR", ""}, {"XDG_CACHE_HOME", ""}, {"HOME", "/tmp/h"}}),
            fs::path("/tmp/h/.cache/uavca"));
  EXPECT_EQ(folder({}), std::nullopt);
}

}  // namespace
}  // namespace uavca
