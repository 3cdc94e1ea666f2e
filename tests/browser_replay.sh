#!/usr/bin/env bash
# The browser test of the replay viewer (CTest runs it): a head-on encounter flown with `none`
# (it crashes) and with `astar-conservative` (it does not), each written as an HTML replay, then
# opened in Debian's headless Chromium by playwright-core (tests/browser/replay_test.mjs).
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
if [[ ! -d "$here/browser/node_modules/playwright-core" ]]; then
  echo "browser test: run 'npm ci --prefix tests/browser' first (scripts/test.sh does)" >&2
  exit 1
fi
node "$here/browser/replay_test.mjs" "$artifacts/replay-none.html" "$artifacts/replay-astar.html" \
  "$artifacts"
