#!/bin/bash
# The difficult scenes' study (docs/study.md): OR and NR on the committed
# difficult scenes (seeds 80000-80029, make_scene --difficult) at none and
# high, in the planner's physics and in physics unlike it
# (config/world_execution_unlike.yaml, the paper's "NR fails even with no
# added noise"). Resumes where it stopped.
#
#   scripts/difficult_study.sh OUT_DIR [SCENES=30] [SEED=80000]
#
# EXPERIMENT and CONFIG_DIR choose the build, as in uncertainty_sweep.sh.
set -euo pipefail
out=${1:?usage: difficult_study.sh OUT_DIR [SCENES] [SEED]}
scenes=${2:-30}
seed=${3:-80000}
experiment=${EXPERIMENT:-build/devel/lib/grasp_in_clutter/experiment}
config=${CONFIG_DIR:-config}
mkdir -p "$out"
common=(--scenes "$scenes" --seed "$seed" --difficult --levels none,high --planners OR,NR --time-limit 120 --threads 1)
"$experiment" "${common[@]}" --out "$out/difficult.csv" > "$out/difficult.log" 2>&1
"$experiment" "${common[@]}" --execution-world-config "$config/world_execution_unlike.yaml" \
  --out "$out/difficult_unlike.csv" > "$out/difficult_unlike.log" 2>&1
echo "difficult study done" >> "$out/difficult.log"
