#!/bin/bash
# Runs a study on a Slurm cluster: one array task per shard of the
# experiment's runs (--shard i/N), then a job that merges the shards' CSVs
# into OUT_DIR/study.csv once every task has ended well.
#
#   scripts/slurm/submit_study.sh OUT_DIR SHARDS EXPERIMENT_ARGS...
#   e.g. scripts/slurm/submit_study.sh /scratch/sweep 50 --scenes 100 --seed 0 \
#          --levels none,low,medium,high --planners OR,NR --time-limit 120
#
# Prints the merge job's id. EXPERIMENT (default: this checkout's
# build/devel/lib/grasp_in_clutter/experiment) is the binary every task runs;
# SBATCH_ARGS (e.g. "--partition=short --time=4:00:00") go to both sbatch calls.
# The same command again resumes: each task skips the runs its CSV has.
set -euo pipefail
[ $# -ge 3 ] || { sed -n '2,13p' "$0" >&2; exit 2; }
root=$(cd "$(dirname "$0")/../.." && pwd)
out=$(mkdir -p "$1" && cd "$1" && pwd)
shards=$2
shift 2
[[ $shards =~ ^[1-9][0-9]*$ ]] || { echo "submit_study.sh: SHARDS must be a whole number >= 1, not '$shards'" >&2; exit 2; }
experiment=$(readlink -f "${EXPERIMENT:-$root/build/devel/lib/grasp_in_clutter/experiment}")
[ -x "$experiment" ] || { echo "submit_study.sh: no experiment binary at $experiment (build first, or set EXPERIMENT)" >&2; exit 2; }
read -r -a extra <<< "${SBATCH_ARGS:-}"
array=$(sbatch --parsable "${extra[@]}" --array="0-$((shards - 1))" --output="$out/shard_%a.log" \
  --export=ALL,GIC_EXPERIMENT="$experiment",GIC_STUDY_DIR="$out" \
  "$root/scripts/slurm/study_shard.sbatch" "$@")
sbatch --parsable "${extra[@]}" --job-name=gic_merge --dependency="afterok:${array%%;*}" --output="$out/merge.log" \
  --wrap="/usr/bin/python3 '$root/scripts/merge_shards.py' '$out/study.csv' '$out'/shard_*.csv"
