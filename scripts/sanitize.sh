#!/usr/bin/env bash
# The test suite a second time, built with clang in Debug with AddressSanitizer and
# UndefinedBehaviorSanitizer (build-asan/, a unity build; the libraries and the command line at
# -O1). Any report aborts the process that made it, so its test fails: a green pass means zero
# reports. Run after scripts/test.sh (which installs what the suite needs).
#   scripts/sanitize.sh               build, then run the suite but the tests skipped below
#   scripts/sanitize.sh --build       build only
#   scripts/sanitize.sh --every-test  build, then run every test (about twice as long)
# `ctest --test-dir build-asan` runs every test too.
set -euo pipefail
cd "$(dirname "$0")/.."

build_only=0
every_test=0
for arg in "$@"; do
  case $arg in
    --build) build_only=1 ;;
    --every-test) every_test=1 ;;
    *)
      echo "usage: scripts/sanitize.sh [--build | --every-test]" >&2
      exit 2
      ;;
  esac
done

# Tests the pass skips, each the costliest repeat of code that cheaper tests drive under the
# sanitizers; the Release pass runs them all. Seconds under the sanitizers, on 2 cores:
skipped=(
  # 85 s: a 180-run study killed with SIGKILL, then resumed. Resuming a store is
  # Study.RunningAgainSkipsFinishedRuns's path; that the store survives the kill is SQLite's
  # transactions, which no sanitizer judges.
  Study.KilledWithSigkillResumesToTheUninterruptedResult
  # 26 s: every planner on every course of a folder. The folder's reader and a course study
  # run in CourseStudy.AChangedCourseIsAnotherStudy, every planner and preset in the unit
  # suites (TraceCheck.AgreesWithTheSimulatorOnEveryPlannerAndPreset among them).
  CourseStudy.EveryCourseIsFlownByEveryPlannerAsSimulateFliesIt
  # 67 s: the viewer's JavaScript on a large replay in Chromium. uavca's part, writing the
  # page, runs in browser_replay and the Replay and ReplayPack tests.
  browser_replay_large
  # 69 s: the report script on synthetic data, in Python alone: nothing of uavca runs in it.
  report_selftest
)

# The Python module and its pytest suites are left out of this pass: the extension would need the
# sanitizers' runtime preloaded into /usr/bin/python3, whose own allocations LeakSanitizer then
# reports. What the module calls is the libraries and the command line's code, which this pass
# runs; the module's own conversions run in the Release pass.
# clang, not GCC: the same sanitizers in half of GCC's compile time here (Debian's clang 14
# and its sanitizer runtimes, libclang-rt-14-dev), and a second compiler's warnings.
bash scripts/install_packages.sh sanitizers clang libclang-rt-14-dev
# A build folder that an older sanitize.sh configured with GCC is started afresh.
if [[ -f build-asan/CMakeCache.txt ]] && ! grep -q '^CMAKE_CXX_COMPILER:.*clang++' build-asan/CMakeCache.txt; then
  rm -rf build-asan
fi
cmake -S . -B build-asan -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Debug \
  -DUAVCA_SANITIZE=ON -DCMAKE_UNITY_BUILD=ON -DUAVCA_BUILD_BENCHMARKS=OFF -DUAVCA_BUILD_PYTHON=OFF \
  ${UAVCA_CMAKE_ARGS:-} >/dev/null
cmake --build build-asan --parallel "$(nproc)"
((build_only)) && exit 0

exclude=()
if ((!every_test)); then
  # Test names as one anchored regular expression, their dots literal.
  names=$(printf '%s|' "${skipped[@]}" | sed 's/\./\\./g; s/|$//')
  exclude=(-E "^($names)\$")
fi
# halt_on_error: the first report ends the process, so its test fails; the stack is printed.
export ASAN_OPTIONS=halt_on_error=1:detect_leaks=1:abort_on_error=0:${ASAN_OPTIONS:-}
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1:${UBSAN_OPTIONS:-}
ctest --test-dir build-asan --output-on-failure --parallel "$(nproc)" --timeout 900 "${exclude[@]}"
