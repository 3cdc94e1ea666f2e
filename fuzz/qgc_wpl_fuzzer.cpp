// libFuzzer's entry point for fuzz_qgc_wpl (fuzz/targets.hpp).
#include <cstddef>
#include <cstdint>

#include "fuzz/targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // The verdict is for the replay test; libFuzzer learns only from coverage and crashes.
  (void)uavca::fuzz::fuzz_qgc_wpl({data, size});
  return 0;
}
