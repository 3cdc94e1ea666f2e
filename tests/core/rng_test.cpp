// The seeded generator: the same seed gives the same stream, on any machine (the algorithm is
// pinned against an independent implementation of splitmix64 + xoshiro256**).
#include "core/rng.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <set>
#include <vector>

namespace uavca {
namespace {

// Reference implementations, from the published algorithms (Vigna; Blackman and Vigna 2018).
std::uint64_t ref_splitmix64(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

struct RefXoshiro {
  std::array<std::uint64_t, 4> s;
  explicit RefXoshiro(std::uint64_t seed) {
    for (auto& w : s) w = ref_splitmix64(seed);
  }
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t next() {
    const std::uint64_t result = rotl(s[1] * 5, 7) * 9;
    const std::uint64_t t = s[1] << 17;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = rotl(s[3], 45);
    return result;
  }
};

TEST(Rng, SplitmixReferenceVector) {
  // The well-known first outputs of splitmix64 from state 0: checks the reference itself.
  std::uint64_t state = 0;
  EXPECT_EQ(ref_splitmix64(state), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(ref_splitmix64(state), 0x6e789e6aa1b965f4ULL);
}

TEST(Rng, StreamIsXoshiro256StarStarSeededBySplitmix) {
  for (const std::uint64_t seed : {0ULL, 1ULL, 42ULL, 0xdeadbeefULL, ~0ULL}) {
    Rng rng(seed);
    RefXoshiro ref(seed);
    for (int i = 0; i < 1000; ++i) ASSERT_EQ(rng.next_u64(), ref.next()) << "seed " << seed;
  }
}

TEST(Rng, SameSeedSameStream) {
  Rng a(2024), b(2024);
  for (int i = 0; i < 1000; ++i) {
    ASSERT_EQ(a.next_u64(), b.next_u64());
    ASSERT_EQ(a.uniform01(), b.uniform01());
    ASSERT_EQ(a.uniform(-3.0, 8.0), b.uniform(-3.0, 8.0));
  }
}

TEST(Rng, DifferentSeedsDiffer) {
  std::set<std::uint64_t> firsts;
  for (std::uint64_t seed = 0; seed < 100; ++seed) {
    Rng rng(seed);
    firsts.insert(rng.next_u64());
  }
  EXPECT_EQ(firsts.size(), 100u);
  Rng a(1), b(2);
  int same = 0;
  for (int i = 0; i < 100; ++i) same += a.next_u64() == b.next_u64();
  EXPECT_EQ(same, 0);
}

TEST(Rng, Uniform01InHalfOpenUnitIntervalAndSpread) {
  Rng rng(99);
  double sum = 0.0, lo = 1.0, hi = 0.0;
  const int n = 200000;
  std::array<int, 10> bins{};
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform01();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    lo = std::min(lo, u);
    hi = std::max(hi, u);
    ++bins[std::size_t(u * 10.0)];
  }
  EXPECT_NEAR(sum / n, 0.5, 0.005);
  EXPECT_LT(lo, 1e-4);
  EXPECT_GT(hi, 1.0 - 1e-4);
  for (const int b : bins) EXPECT_NEAR(b, n / 10, n / 100);  // each decile within 10 %
}

TEST(Rng, Uniform01UsesTop53Bits) {
  Rng a(5), b(5);
  for (int i = 0; i < 100; ++i) {
    const std::uint64_t bits = a.next_u64();
    EXPECT_EQ(b.uniform01(), double(bits >> 11) / 9007199254740992.0);
  }
}

TEST(Rng, UniformStaysInRange) {
  Rng rng(3);
  for (int i = 0; i < 10000; ++i) {
    const double v = rng.uniform(15.0, 485.0);
    ASSERT_GE(v, 15.0);
    ASSERT_LT(v, 485.0);
  }
}

TEST(DeriveSeed, DeterministicAndDistinctPerIndex) {
  EXPECT_EQ(derive_seed(7, 3), derive_seed(7, 3));
  std::set<std::uint64_t> seeds;
  for (std::uint64_t i = 0; i < 1000; ++i) seeds.insert(derive_seed(7, i));
  EXPECT_EQ(seeds.size(), 1000u);
  EXPECT_NE(derive_seed(7, 0), derive_seed(8, 0));
}

}  // namespace
}  // namespace uavca
