// libFuzzer's entry point for fuzz_course_file (fuzz/targets.hpp).
#include <cstddef>
#include <cstdint>

#include "fuzz/targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // The verdict is for the replay test; libFuzzer learns only from coverage and crashes.
  (void)uavca::fuzz::fuzz_course_file({data, size});
  return 0;
}
