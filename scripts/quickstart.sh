#!/usr/bin/env bash
# The main job, from a fresh machine: set up, then one thesis scenario (16 UAVs in the 500 m
# field) flown with no avoidance and with both of the thesis's A* heuristics, side by side.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
mkdir -p results
uavca=build/app/uavca
$uavca generate --uavs 16 --field 500 --seed 1 -o results/thesis-16-500.json
echo "Scenario results/thesis-16-500.json: 16 UAVs, 500 m field, seed 1 (thesis preset)"
$uavca simulate results/thesis-16-500.json --planner none,astar-conservative,astar-aggressive
