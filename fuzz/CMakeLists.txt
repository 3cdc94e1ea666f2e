# libFuzzer targets for the readers of untrusted input (fuzz/targets.hpp), built only with
# -DUAVCA_FUZZ=ON under clang; the top-level CMakeLists.txt compiles every library with
# -fsanitize=fuzzer-no-link,address,undefined for this build. scripts/fuzz.sh builds and runs them.
add_library(uavca_fuzz_targets STATIC targets.cpp)
target_include_directories(uavca_fuzz_targets PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uavca_fuzz_targets PUBLIC uavca::io uavca::link)

set(UAVCA_FUZZERS scenario_json course_file qgc_wpl trace_json mavlink_frame)
add_custom_target(uavca_fuzzers)
foreach(name IN LISTS UAVCA_FUZZERS)
  add_executable(${name}_fuzzer ${name}_fuzzer.cpp)
  target_link_libraries(${name}_fuzzer PRIVATE uavca_fuzz_targets)
  # libFuzzer's main() and driver; the sanitizers' runtimes come with it.
  target_link_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
  add_dependencies(uavca_fuzzers ${name}_fuzzer)
endforeach()
