#!/bin/bash
# The uncertainty sweep (docs/study.md, "Uncertainty levels"): OR and NR,
# with our planner and with the paper's (config/planner_paper.yaml), on
# SCENES random 16-object scenes from SEED, at the levels below, in the order
# that answers the most first. Each block appends to its own CSV and resumes
# where it stopped, so the same command again goes on.
#
#   scripts/uncertainty_sweep.sh OUT_DIR [SCENES=30] [SEED=70000]
#
# EXPERIMENT (default build/devel/lib/grasp_in_clutter/experiment) and
# CONFIG_DIR (default config) choose the build, e.g. a snapshot of the
# commit the study is run on.
set -euo pipefail
out=${1:?usage: uncertainty_sweep.sh OUT_DIR [SCENES] [SEED]}
scenes=${2:-30}
seed=${3:-70000}
experiment=${EXPERIMENT:-build/devel/lib/grasp_in_clutter/experiment}
config=${CONFIG_DIR:-config}
mkdir -p "$out"

run() {  # name planner_config levels [more experiment flags]
  "$experiment" --scenes "$scenes" --seed "$seed" --levels "$3" --planners OR,NR --time-limit 120 --threads 1 \
    --planner-config "$2" --out "$out/$1.csv" "${@:4}" > "$out/$1.log" 2>&1
}

# Both noises together, up to where both planners fail (x8 drops most runs
# of both), with traces to look at the failures.
run ours_both "$config/planner.yaml" high,x4,x6,x8 --trace "$out/traces"
# The planning world's noise apart from Eq. (3)'s: which one drops objects.
run ours_apart "$config/planner.yaml" p8e3,p3e8 --trace "$out/traces"
run paper_both "$config/planner_paper.yaml" high,x4,x6,x8 --trace "$out/traces_paper"
run paper_apart "$config/planner_paper.yaml" p8e3,p3e8 --trace "$out/traces_paper"
# The planning world's figures read as variances (Eq. 3's as variances is
# more than a table holds: uncertainty.h).
run ours_variance "$config/planner.yaml" var-p1e0,var-p2e0
run paper_variance "$config/planner_paper.yaml" var-p1e0,var-p2e0
# The ends, once the middle is known.
run ours_ends "$config/planner.yaml" low,x12,p12e3,p3e12
run paper_ends "$config/planner_paper.yaml" low,x12,p12e3,p3e12
echo "sweep done" >> "$out/errors.log"
