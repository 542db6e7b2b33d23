#!/bin/bash
# scripts/slurm/submit_study.sh on a one-node Slurm this test starts itself
# (slurm_one_node.sh): a tiny study in 2 array tasks and the merge after them
# gives every run once, each the same as the study run in one process.
#
#   test/scripts/test_slurm_study.sh BUILD_DIR
set -uo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "${1:?usage: test_slurm_study.sh BUILD_DIR}" && pwd)
experiment=$build/devel/lib/grasp_in_clutter/experiment
work=$(mktemp -d /tmp/gic_slurm_test.XXXXXX)
source "$root/test/scripts/slurm_one_node.sh"
trap 'slurm_stop; rm -rf "$work"' EXIT
fail() { echo "test_slurm_study: $*" >&2; exit 1; }

study=(--scenes 2 --seed 3 --levels none,low --planners OR,NR --time-limit 60)
"$experiment" "${study[@]}" --threads 1 --out "$work/direct.csv" > /dev/null 2>&1 || fail "the direct study failed"

slurm_start "$work/cluster" || fail "the one-node Slurm did not start"
merge=$(EXPERIMENT=$experiment bash "$root/scripts/slurm/submit_study.sh" "$work/study" 2 "${study[@]}") ||
  fail "submit_study.sh failed"
[[ $merge =~ ^[0-9]+$ ]] || fail "submit_study.sh printed '$merge', not the merge job's id"
for _ in $(seq 300); do  # until the merge job has left the queue (at most 5 minutes)
  state=$(squeue -h -j "$merge" -o '%r' 2>/dev/null)
  [ -z "$state" ] && break
  [ "$state" = DependencyNeverSatisfied ] &&
    fail "a shard failed, so the merge never runs: $(cat "$work"/study/shard_*.log 2>&1 | tail -20)"
  sleep 1
done
[ -z "$(squeue -h -j "$merge" 2>/dev/null)" ] || fail "the merge job is still queued after 5 minutes: $(squeue -h)"
[ -f "$work/study/study.csv" ] || fail "no merged study.csv; merge.log: $(cat "$work/study/merge.log" 2>&1)"

# Both shards ran, as array tasks, and split the runs between them.
for task in 0 1; do
  rows=$(($(grep -c . "$work/study/shard_$task.csv") - 1))
  [ "$rows" -ge 1 ] || fail "shard $task ran no run: $(cat "$work/study/shard_$task.log" 2>&1)"
done
[ "$(grep -c '^scene_seed' "$work/study/study.csv")" -eq 1 ] || fail "the merged CSV has more than one header"
runs=$(($(grep -c . "$work/study/study.csv") - 1))
[ "$runs" -eq 8 ] || fail "the merged CSV has $runs runs, not 8"
/usr/bin/python3 "$root/scripts/compare_runs.py" "$work/direct.csv" "$work/study/study.csv" ||
  fail "the runs on Slurm differ from the same study in one process"
"$experiment" --summary-only --out "$work/study/study.csv" "${study[@]}" | grep -q '| none | OR | 2 |' ||
  fail "the experiment tool does not read the merged CSV"
echo "test_slurm_study: 8 runs in 2 array tasks, merged, the same as in one process"
