#!/usr/bin/env bash
# The README's pictures, from the real pages: the pour-in plan at its tilt, experiment C's
# execution at the moment of contact (the force crossing 5 N), and a benchmark report. Writes
# docs/images/{pour_in_tilt,force_grasp_contact,bench_report}.png (headless chromium,
# viewer/web/test/screenshot.mjs). Needs a build (scripts/build.sh); takes a few minutes (the
# benchmark: 10 runs per row and planner, 5 s budget).
set -euo pipefail
cd "$(dirname "$0")/.."
exe=build/stratagem
out=out/screenshots
images=docs/images
mkdir -p "$out" "$images"
shot() { node viewer/web/test/screenshot.mjs "$@" --width 1600 --height 1000; }
node_time() {  # FILE NODE: the node's time in a trajectory or an execution
  python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["node_times"][sys.argv[2]])' "$1" "$2"
}

pour=data/strategies/pour_in.yaml
$exe plan "$pour" --seed 1 -o "$out/pour_in.json" >/dev/null
$exe view "$pour" "$out/pour_in.json" -o "$out/pour_in.html" >/dev/null
tilt=$(python3 -c 'import json, sys; t = json.load(open(sys.argv[1]))["node_times"]
print((t["above_cup"] + t["tilted"]) / 2)' "$out/pour_in.json")
shot "$out/pour_in.html" "$images/pour_in_tilt.png" --time "$tilt"

grasp=data/strategies/force_grasp.yaml
$exe plan "$grasp" --seed 1 -o "$out/force_grasp.json" >/dev/null
$exe execute "$grasp" "$out/force_grasp.json" --perturb 3 -o "$out/force_grasp.execution.json" >/dev/null
$exe view "$grasp" "$out/force_grasp.execution.json" -o "$out/force_grasp_run.html" >/dev/null
contact=$(python3 -c 'import json, sys
events = json.load(open(sys.argv[1]))["events"]
print(next(e["t"] for e in events if e["kind"] in ("guard", "conditional_arc")))' \
  "$out/force_grasp.execution.json")
shot "$out/force_grasp_run.html" "$images/force_grasp_contact.png" --time "$contact"

status=0  # 1: some run found no plan within the budget, which the report shows
$exe bench --planners tdcsp-birrt,tdcsp-rrt --runs 10 --budget 5 --json "$out/bench.json" >/dev/null || status=$?
((status <= 1)) || exit "$status"
$exe report "$out/bench.json" -o "$out/bench.html" >/dev/null
shot "$out/bench.html" "$images/bench_report.png"
echo "screenshots: $images/pour_in_tilt.png $images/force_grasp_contact.png $images/bench_report.png"
