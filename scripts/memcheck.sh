#!/usr/bin/env bash
# The GoogleTest suites once under valgrind's memcheck (build-memcheck/, RelWithDebInfo): every
# test binary, and every `uavca` the end-to-end tests start, runs under it; an error or a
# definite leak fails the test. Tests driven by node or python (the browser replay, the MAVLink
# cross-check, the report's self-test) are left out: memcheck follows only our binaries. Slow:
# an hour or two on 2 cores. Run after scripts/test.sh (which installs what the suite needs).
#   UAVCA_MEMCHECK_TESTS   a ctest -R pattern, to run only those tests
set -euo pipefail
cd "$(dirname "$0")/.."
command -v valgrind >/dev/null || bash scripts/install_packages.sh memcheck valgrind
cmake -S . -B build-memcheck -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DUAVCA_MEMCHECK=ON \
  -DUAVCA_BUILD_BENCHMARKS=OFF -DUAVCA_BUILD_PYTHON=OFF ${UAVCA_CMAKE_ARGS:-} >/dev/null
cmake --build build-memcheck --parallel "$(nproc)"
ctest --test-dir build-memcheck --output-on-failure --parallel "$(nproc)" \
  -E '^(browser_replay|browser_replay_large|mavlink_cross_check|report_selftest)$' \
  ${UAVCA_MEMCHECK_TESTS:+-R "$UAVCA_MEMCHECK_TESTS"}
