#!/usr/bin/env bash
# The browser test of the replay viewer (CTest runs it): a head-on encounter flown with `none`
# (it crashes) and with `astar-conservative` (it does not), each written as an HTML replay, and a
# small study's index.html, opened in Debian's headless Chromium by playwright-core
# (tests/browser/replay_test.mjs).
# Usage: browser_replay.sh UAVCA_BINARY ARTIFACT_DIR
set -euo pipefail
uavca=$1
artifacts=$2
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$artifacts"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat > "$work/head-on.json" <<'JSON'
{"uavs": [{"id": "a", "start": [100, 250], "waypoints": [[400, 250]]},
          {"id": "b", "start": [400, 250], "waypoints": [[100, 250]]}]}
JSON
"$uavca" simulate "$work/head-on.json" --planner none --html "$artifacts/replay-none.html" >/dev/null
"$uavca" simulate "$work/head-on.json" --planner astar-conservative \
  --html "$artifacts/replay-astar.html" >/dev/null
# A small study with its report: index.html links replays of its worst runs.
"$uavca" study --scenarios 2 --uavs 2,4 --fields 500 --out "$work/study" 2>/dev/null
if [[ ! -d "$here/browser/node_modules/playwright-core" ]]; then
  echo "browser test: run 'npm ci --prefix tests/browser' first (scripts/test.sh does)" >&2
  exit 1
fi
node "$here/browser/replay_test.mjs" "$artifacts/replay-none.html" "$artifacts/replay-astar.html" \
  "$artifacts" "$work/study/index.html"
