#!/usr/bin/env bash
# The whole test suite a second time, in a Debug build with AddressSanitizer and
# UndefinedBehaviorSanitizer (build-asan/). Any report aborts the test that made it, so a green
# run means zero reports. Run after scripts/test.sh (which installs what the suite needs).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=Debug -DUAVCA_SANITIZE=ON \
  -DUAVCA_BUILD_BENCHMARKS=OFF ${UAVCA_CMAKE_ARGS:-} >/dev/null
cmake --build build-asan --parallel "$(nproc)"
# halt_on_error: the first report ends the process, so its test fails; the stack is printed.
export ASAN_OPTIONS=halt_on_error=1:detect_leaks=1:abort_on_error=0:${ASAN_OPTIONS:-}
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1:${UBSAN_OPTIONS:-}
ctest --test-dir build-asan --output-on-failure --parallel "$(nproc)" --timeout 900
