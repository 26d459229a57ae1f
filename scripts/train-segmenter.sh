#!/usr/bin/env bash
# Trains the shipped keyframe model, data/models/segmenter.json, on the project's own synthetic
# demonstrations: `stratagem demo-gen` makes N demonstrations (fixed seeds) of each of pour_in
# (in the kitchen_demo scene), d2_1_slide and force_grasp, with their true keyframes. The model
# is first trained with the last HOLDOUT demonstrations of each strategy held out and scored on
# them (keyframe F1 within 0.2 s), then trained on all of them and written.
#
# Feature options: demo-gen's sensor noise (1 mm, 0.5 deg, 0.005 rad, 0.2 N per component)
# gives still entities windowed rates up to ~0.035 m/s, ~0.3 rad/s, ~0.3 rad/s and ~5 N/s, so
# the still thresholds sit above them (an entity that only jitters is not "moving"; forces
# are noise alone there), the pause speed above the positional noise rate, and the rates are
# taken over a wider window (0.15 s each side). The context reaches 0.75 s each side (5 slices
# 0.15 s apart), so that the model sees where a slow stretch begins and ends: with the 0.3 s
# of the default options it scored a held-out F1 of 0.59 against 0.77 (10 demonstrations of
# each strategy). 20 of each, rather than 10, steady the model: with 10, small changes to
# demo-gen moved the held-out F1 between 0.68 and 0.77.
#
# Usage: scripts/train-segmenter.sh [STRATAGEM_EXECUTABLE]
#   (default: build/stratagem; N=20, HOLDOUT=6, OUT=data/models/segmenter.json from the
#   environment; KEEP=DIR keeps the demonstrations in DIR)
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
stratagem=${1:-$root/build/stratagem}
n=${N:-20}
holdout=${HOLDOUT:-6}
out=${OUT:-$root/data/models/segmenter.json}
work=${KEEP:-$(mktemp -d)}
[[ -n ${KEEP:-} ]] || trap 'rm -rf "$work"' EXIT
mkdir -p "$work"

# name strategy seed [demo-gen options...]
generate() {
  local name=$1 strategy=$2 seed=$3
  shift 3
  "$stratagem" demo-gen "$root/data/strategies/$strategy.yaml" --n "$n" --seed "$seed" \
    --name "$name" -o "$work/$name" "$@" >&2
}

generate pour_in pour_in 1 --scene "$root/data/scenes/kitchen_demo.yaml"
generate slide d2_1_slide 2
generate grasp force_grasp 3

train=()
held=()
for name in pour_in slide grasp; do
  mapfile -t files < <(ls "$work/$name"/*.csv | sort)
  count=${#files[@]}
  train+=("${files[@]:0:count-holdout}")
  held+=("${files[@]:count-holdout}")
done

features=(--still-speed 0.05 --pause-speed 0.04 --still-angular-speed 0.5 --still-joint-speed 0.5
  --still-force-rate 10 --half-window 0.15 --context 5 --context-step 0.15)

echo "== held-out evaluation (${#train[@]} trained, ${#held[@]} held out)"
"$stratagem" learn-segmenter "${train[@]}" "${held[@]}" --holdout "${#held[@]}" \
  -o "$work/holdout_model.json" "${features[@]}"
echo "== shipped model (all ${#train[@]} + ${#held[@]} demonstrations)"
mkdir -p "$(dirname "$out")"
"$stratagem" learn-segmenter "${train[@]}" "${held[@]}" -o "$out" "${features[@]}"
