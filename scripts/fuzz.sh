#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/) with clang and runs each for SECONDS (default 20) on a
# temporary copy of its seed corpus, so the repository never gains corpus entries; as many
# targets at once as there are cores, each a single process. Prints one line per target and
# exits non-zero if any target found a crash, timeout, leak or OOM; the input that did it is
# kept in the artifact folder, to be added to fuzz/regressions/<target>/ once the reader is
# fixed.
#   scripts/fuzz.sh [SECONDS]   build, then fuzz
#   scripts/fuzz.sh --build     build only
#   UAVCA_FUZZ_BUILD_DIR  build folder (default build-fuzz)
#   UAVCA_FUZZ_ARTIFACTS  where findings and logs go (default <build folder>/fuzz-artifacts)
#   UAVCA_FUZZ_JOBS       parallel compile jobs, and targets fuzzed at once (default: every core)
#   UAVCA_FUZZ_TARGETS    the targets to run, separated by spaces (default: all five)
set -euo pipefail
cd "$(dirname "$0")/.."

build_only=0
seconds=${1:-20}
if [[ $seconds == --build ]]; then
  build_only=1
elif ! [[ $seconds =~ ^[1-9][0-9]*$ ]] || (($# > 1)); then
  echo "usage: scripts/fuzz.sh [SECONDS | --build]   (a whole number of seconds per target)" >&2
  exit 2
fi
jobs=${UAVCA_FUZZ_JOBS:-$(nproc)}
all_targets=(scenario_json course_file qgc_wpl trace_json mavlink_frame)
read -r -a targets <<<"${UAVCA_FUZZ_TARGETS:-${all_targets[*]}}"
for t in "${targets[@]}"; do
  if ! [[ " ${all_targets[*]} " == *" $t "* ]]; then
    echo "fuzz: no target '$t' (known: ${all_targets[*]})" >&2
    exit 2
  fi
done
# A single input taking this long is a hang; this much memory is a runaway allocation.
per_input_timeout_s=10
rss_limit_mb=2048

# Debian's clang 14 and its runtimes (libFuzzer and the sanitizers live in libclang-rt-14-dev).
bash scripts/install_packages.sh fuzz clang libclang-rt-14-dev

build=${UAVCA_FUZZ_BUILD_DIR:-build-fuzz}
# RelWithDebInfo: optimised, so the fuzzers run fast, with the line numbers a report needs.
# A unity build (each target compiled as a few large files, README "CI, sanitizers and
# fuzzing"): the same code, in a little over half the compile time.
cmake -S . -B "$build" -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DUAVCA_FUZZ=ON -DCMAKE_UNITY_BUILD=ON -DUAVCA_BUILD_TESTS=OFF -DUAVCA_BUILD_BENCHMARKS=OFF \
  -DUAVCA_BUILD_PYTHON=OFF \
  >/dev/null
cmake --build "$build" --target uavca_fuzzers --parallel "$jobs"
((build_only)) && exit 0

artifacts=${UAVCA_FUZZ_ARTIFACTS:-$build/fuzz-artifacts}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# A field of libFuzzer's last status line ($last), and one of its final stats (-print_final_stats).
status_field() { sed -nE "s/.* $1: ([^ ]+).*/\1/p" <<<"$last"; }
final_stat() { sed -nE "s/^stat::$1: *([0-9]+).*/\1/p" "$log" | tail -n 1; }

# One target: fuzzes a copy of its corpus into its artifact folder, and leaves the fuzzer's exit
# status in status.txt there.
fuzz_target() {
  local t=$1 corpus="$work/corpus/$1" out="$artifacts/$1" status=0
  mkdir -p "$corpus"
  rm -rf "$out" && mkdir -p "$out"
  cp fuzz/corpus/"$t"/* "$corpus"/
  "$build/fuzz/${t}_fuzzer" "$corpus" -max_total_time="$seconds" -timeout="$per_input_timeout_s" \
    -rss_limit_mb="$rss_limit_mb" -artifact_prefix="$out/" -print_final_stats=1 \
    >"$out/fuzz.log" 2>&1 || status=$?
  echo "$status" >"$out/status.txt"
}

# `jobs` targets at a time: each fuzzer is one process on one core.
running=0
for t in "${targets[@]}"; do
  if ((running >= jobs)); then
    wait -n
    running=$((running - 1))
  fi
  fuzz_target "$t" &
  running=$((running + 1))
done
wait

# The report, in the targets' order.
failed=0
for t in "${targets[@]}"; do
  out="$artifacts/$t"
  log="$out/fuzz.log"
  status=$(cat "$out/status.txt")
  # libFuzzer's last status line holds the final coverage: "#N DONE cov: C ft: F corp: U/S ...".
  last=$(grep -E '^#[0-9]+.*cov: ' "$log" | tail -n 1 || true)
  findings=$(find "$out" -maxdepth 1 -type f \
    \( -name 'crash-*' -o -name 'timeout-*' -o -name 'leak-*' -o -name 'oom-*' \) | sort)
  count=$(grep -c . <<<"$findings" || true)
  printf '%-14s executions %-10s (%s/s)  cov %-5s ft %-6s corpus %s units (%s)  findings %s\n' \
    "$t" "$(final_stat number_of_executed_units)" "$(final_stat average_exec_per_sec)" \
    "$(status_field cov)" "$(status_field ft)" "$(status_field corp | cut -d/ -f1)" \
    "$(status_field corp | cut -d/ -f2)" "$count"
  if ((count > 0)); then
    failed=1
    while read -r f; do echo "  finding: $f"; done <<<"$findings"
    echo "  log: $log"
  elif ((status != 0)); then
    failed=1
    echo "  the fuzzer exited with status $status and left no artifact; log: $log"
  fi
done
exit "$failed"
