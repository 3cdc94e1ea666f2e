#pragma once
// A seeded generator whose stream is fixed by this file alone (xoshiro256** seeded through
// splitmix64), so the same seed gives the same scenario on any machine and standard library:
// std:: distributions are implementation-defined and are not used.
#include <array>
#include <cstdint>

namespace uavca {

class Rng {
 public:
  explicit Rng(std::uint64_t seed);

  [[nodiscard]] std::uint64_t next_u64();
  // Uniform in [0, 1), 53 random bits.
  [[nodiscard]] double uniform01();
  // Uniform in [lo, hi).
  [[nodiscard]] double uniform(double lo, double hi);

 private:
  std::array<std::uint64_t, 4> s_{};
};

// Derives an independent seed for sub-stream `index` of `seed` (e.g. scenario s of a study).
[[nodiscard]] std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t index);

}  // namespace uavca
