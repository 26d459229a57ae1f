#!/usr/bin/env bash
# The viewer's pages in a real browser (headless chromium, viewer/web/test): makes the page of a
# plan of every strategy of data/strategies/, of a plan on the dart-doc WAM with its meshes, of
# an execution of the force grasp, and of a benchmark report, then runs the Node tests on them.
# Exit 77 (ctest: skipped) only when chromium cannot start.
#   page_tests.sh STRATAGEM_EXE
set -euo pipefail
exe=$1
root=$(cd "$(dirname "$0")/../.." && pwd)
pages=$(mktemp -d)
trap 'rm -rf "$pages"' EXIT
manifest=()

plan_page() {  # NAME STRATEGY [view options...]
  local name=$1 strategy=$2
  shift 2
  "$exe" plan "$strategy" --seed 1 -o "$pages/$name.trajectory.json" "$@" >/dev/null
  "$exe" view "$strategy" "$pages/$name.trajectory.json" -o "$pages/$name.html" "$@" >/dev/null
  manifest+=("{\"page\": \"$name.html\", \"kind\": \"plan\", \"trajectory\": \"$name.trajectory.json\"}")
}

for strategy in "$root"/data/strategies/*.yaml; do
  plan_page "$(basename "$strategy" .yaml)" "$strategy"
done

wam=/usr/share/doc/dart/data/urdf/wam
if [[ -f $wam/wam.urdf ]]; then
  sed "s|WAM_FOLDER|$wam|g" "$root/tests/data/viewer/wam/wam.yaml" >"$pages/wam.yaml"
  plan_page wam_reach "$root/tests/data/viewer/wam/wam_reach.yaml" --robot "$pages/wam.yaml"
else
  echo "page_tests: $wam not installed (dart-doc): no WAM page" >&2
fi

grasp=$root/data/strategies/force_grasp.yaml
"$exe" execute "$grasp" "$pages/force_grasp.trajectory.json" --perturb 3 \
  -o "$pages/force_grasp.execution.json" >/dev/null
"$exe" view "$grasp" "$pages/force_grasp.execution.json" -o "$pages/force_grasp_run.html" >/dev/null
manifest+=("{\"page\": \"force_grasp_run.html\", \"kind\": \"execution\", \"execution\": \"force_grasp.execution.json\"}")

"$exe" bench --experiments D2.3,C --planners tdcsp-birrt,tdcsp-rrt --runs 2 \
  --json "$pages/bench.json" >/dev/null
"$exe" report "$pages/bench.json" -o "$pages/bench.html" >/dev/null
manifest+=("{\"page\": \"bench.html\", \"kind\": \"report\"}")

(IFS=,; echo "[${manifest[*]}]") >"$pages/pages.json"
cd "$root/viewer/web"
STRATAGEM_PAGES=$pages node test/run.mjs
