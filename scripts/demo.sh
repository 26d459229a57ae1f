#!/usr/bin/env bash
# The main demo: installs what is missing, builds, then decides the pour-in strategy's temporal
# network, draws its strategy graph, plans it on the bimanual robot in the kitchen and checks
# the trajectory with the independent validator, and draws plan, regions and margins as a page.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
mkdir -p out
set -x
build/stratagem consistent data/strategies/pour_in.yaml
build/stratagem dot data/strategies/pour_in.yaml -o out/pour_in.svg
build/stratagem plan data/strategies/pour_in.yaml --seed 1 -o out/pour_in.trajectory.json
build/stratagem check data/strategies/pour_in.yaml out/pour_in.trajectory.json
build/stratagem view data/strategies/pour_in.yaml out/pour_in.trajectory.json -o out/pour_in.html
{ set +x; } 2>/dev/null
echo "Open out/pour_in.html in a browser (from disk, no server): xdg-open out/pour_in.html"
