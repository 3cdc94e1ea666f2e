// libFuzzer's entry point for fuzz_trace_json (fuzz/targets.hpp).
#include <cstddef>
#include <cstdint>

#include "fuzz/targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // The verdict is for the replay test; libFuzzer learns only from coverage and crashes.
  (void)uavca::fuzz::fuzz_trace_json({data, size});
  return 0;
}
