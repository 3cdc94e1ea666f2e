#!/usr/bin/env bash
# Ablations of the thesis statements that a study differs from (issue 17): the thesis study
# again with one model choice changed, each into DIR/ablation/<name>/, then the report of DIR
# again, which evaluates every differing statement under each variant ("Ablations of the
# differences" in DIR/report.md).
#
#   scripts/ablation.sh [DIR [VARIANT ...]]     DIR defaults to results/ (the quickstart's)
#
# Each variant flies the main study's grid (seed, preset, planners, UAV counts, fields,
# scenarios and any parameter it changed, read from DIR/study.json; the defaults if there is
# none) with its own --set on top, and writes DIR/ablation/<name>/variant.json
# ({"name", "hypothesis", "sets"}) before its study, so that an interrupted or failed variant
# shows in the report. Run again, it resumes: `uavca study` skips the runs it already stored.
# Name variants after DIR to fly only those. A variant that fails is reported and the others
# still run; the exit status is then 1.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
if (($# > 0)); then
  dir=$(realpath -m -- "$1")
  shift
else
  dir="$here/results"
fi
cd "$here"
uavca=build/app/uavca
py=/usr/bin/python3

# name | --set values (space-separated) | hypothesis: what the thesis may have done, and where it says so.
variants=(
  "crash-cell|crash_rule=cell|The thesis counts a crash when two UAVs are in the same grid cell at the same time step (4.1 c), not when they come within three wingspans at any moment."
  "eq35-uncapped|astar.aggressive_reach_cells=1000000|The aggressive heuristic sums each intruder's full Manhattan distance as Eq. 3.5 prints it (3.3.3), without our cap, so that far intruders weigh as much as near ones."
  "no-hold|hold_s=0|A UAV avoids only while a conflict is predicted or an intruder is within the alert range (3.3: 'as long as UAVs are too close ... A* remains active'), with no 35 s hold."
  "long-hold|hold_s=120|A UAV flies its plan out: the detection 'is stopped for 35 seconds' when A* starts (3.3) and A* stays active while UAVs are close, so avoidance lasts far beyond 35 s."
  "radius-only|radius_only_reach=true|ArduPilot flies to each waypoint until it is within the acceptance radius (3.3), so a missed waypoint is orbited back to, which lengthens paths and the time in the air."
  "bare-starts|min_start_separation_m=0|Starts are random points of the field (4.1) with no minimum separation, so some dense scenarios start two UAVs already in conflict or about to crash."
  "step-kinematics|kinematics=step|A UAV moves one cell per step (4.1: 'one second to traverse a 5 m x 5 m grid'), turning then flying straight, not along a turn-rate-limited arc."
  "swept-flyable|astar.motion=flyable astar.danger_model=swept|The A* searches moves the Easy Star can fly (3.1, and 3.3.3's 'search over nodes of motion primitives'), with every moment of a move checked against the intruders, not the literal 8-heading grid."
  "start-north|start_north=true|The scenarios give a start point and waypoints but no heading (4.1), so every UAV may have started pointing the same way (north) instead of at its first waypoint."
  "long-legs|leg_max_m=150|The waypoints lie 'a certain radius 50 meters' apart so that 'each UAV will travel at least 200 meters' (4.1): read as legs of at least 50 m, here drawn from 50 to 150 m, so UAVs stay longer in the air."
  "conflict-square|conflict_distance_m=42.43|Conflicts are pairs 'within 6 grids' (4.1 b) on the grid, 6 cells in x and in y (up to 42.4 m on the diagonal), not a 30 m circle; the detector's conflict distance changes with it."
  "thesis-literal|crash_rule=cell min_start_separation_m=0 kinematics=step radius_only_reach=true astar.aggressive_reach_cells=1000000|Every literal reading at once: the cell crash rule, bare starts, one cell per step, waypoints reached only within the radius and Eq. 3.5 uncapped."
)

if [[ ! -f "$uavca" ]]; then
  echo "ablation: $uavca is missing; build first (scripts/setup.sh)" >&2
  exit 2
fi
if [[ ! -f "$dir/runs.csv" ]]; then
  echo "ablation: $dir/runs.csv is missing: run the main study first (uavca study --out $dir)" >&2
  exit 2
fi

# The main study's grid as `uavca study` arguments, one a line: what study.json says, and every
# simulation or planner parameter it ran with that differs from its preset's defaults.
base_args() {
  "$py" - "$dir/study.json" "$uavca" <<'EOF'
import json, os, subprocess, sys
path, uavca = sys.argv[1], sys.argv[2]
if not os.path.isfile(path):
    print(f"ablation: {path} is missing: the variants fly the default thesis study", file=sys.stderr)
    sys.exit(0)
try:
    with open(path, encoding="utf-8") as f:
        s = json.load(f)
    if not isinstance(s, dict):
        raise ValueError("the top level is not an object")
except (OSError, ValueError) as e:
    print(f"ablation: {path}: not valid JSON ({e})", file=sys.stderr)
    sys.exit(2)
if s.get("courses"):
    print(f"ablation: {path}: the study flew course files; the ablations need the generated thesis grid", file=sys.stderr)
    sys.exit(2)
preset = str(s.get("preset", "thesis"))
out = ["--preset", preset]
for key, flag in (("planners", "--planners"), ("uavs", "--uavs"), ("fields", "--fields")):
    if isinstance(s.get(key), list) and s[key]:
        out += [flag, ",".join(f"{x:g}" if isinstance(x, float) else str(x) for x in s[key])]
for key, flag in (("scenarios", "--scenarios"), ("seed", "--seed")):
    if key in s:
        out += [flag, str(s[key])]
defaults = json.loads(subprocess.run([uavca, "params", "--json", "--preset", preset], check=True,
                                     capture_output=True, text=True).stdout)
defaults = {p["name"]: p["default"] for p in defaults["params"]}
for k, v in sorted((s.get("params") or {}).items()):
    if k in defaults and str(v) != defaults[k]:
        out += ["--set", f"{k}={v}"]
for k, v in sorted((s.get("planner_params") or {}).items()):
    out += ["--set", f"{k}={v}"]
print("\n".join(out))
EOF
}

base_text=$(base_args)   # a malformed study.json or a study of course files stops here
base=()
if [[ -n "$base_text" ]]; then mapfile -t base <<<"$base_text"; fi

names=()
for v in "${variants[@]}"; do names+=("${v%%|*}"); done
wanted=("$@")
for w in "${wanted[@]}"; do
  if [[ ! " ${names[*]} " == *" $w "* ]]; then
    echo "ablation: no variant '$w' (variants: ${names[*]})" >&2
    exit 2
  fi
done

mkdir -p "$dir/ablation"
failed=()
t_all=$SECONDS
for v in "${variants[@]}"; do
  IFS='|' read -r name sets hypothesis <<<"$v"
  if ((${#wanted[@]})) && [[ ! " ${wanted[*]} " == *" $name "* ]]; then
    continue
  fi
  out="$dir/ablation/$name"
  mkdir -p "$out"
  read -r -a set_list <<<"$sets"
  # the main study's own --set values, but those this variant changes
  args=()
  for ((i = 0; i < ${#base[@]}; i++)); do
    if [[ "${base[i]}" == --set ]]; then
      key=${base[i + 1]%%=*}
      i=$((i + 1))
      if [[ " ${set_list[*]%%=*} " == *" $key "* ]]; then continue; fi
      args+=(--set "${base[i]}")
    else
      args+=("${base[i]}")
    fi
  done
  for s in "${set_list[@]}"; do args+=(--set "$s"); done
  "$py" -c 'import json, sys; n, h, *s = sys.argv[1:]; print(json.dumps({"name": n, "hypothesis": h, "sets": s}, indent=2))' \
    "$name" "$hypothesis" "${set_list[@]}" >"$out/variant.json.tmp"
  mv "$out/variant.json.tmp" "$out/variant.json"
  echo "ablation: $name ($sets)" >&2
  t0=$SECONDS
  if "$uavca" study --no-report --out "$out" "${args[@]}"; then
    echo "ablation: $name done in $((SECONDS - t0)) s" >&2
  else
    rc=$?
    if ((rc == 130)); then      # interrupted (Ctrl-C): what was stored is kept, the rest waits
      echo "ablation: interrupted in $name; run again to resume" >&2
      exit 130
    fi
    echo "ablation: $name failed (exit status $rc)" >&2
    failed+=("$name")
  fi
done
echo "ablation: variants flown in $((SECONDS - t_all)) s" >&2

"$uavca" report "$dir"
echo "Ablations: the section 'Ablations of the differences' in $dir/report.md" >&2
if ((${#failed[@]})); then
  echo "ablation: failed: ${failed[*]}" >&2
  exit 1
fi
