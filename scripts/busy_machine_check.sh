#!/bin/bash
# The command stream across back-offs, before and after, quiet and busy
# (issue 29). One OR goal per run through the simulated stack
# (test/ros/backoff.test: paper scene 13, backing off after two re-plans that
# miss; the README's figures were taken on scene 2 with the shipped planner,
# before the test was made to back off whatever the timing), for this build
# and a baseline worktree's, alternated; then the same beside a 2-thread
# experiment process.
# Prints the test's "command stream:" lines (largest gap, zero commands,
# re-plans, wall time).
#
#   scripts/busy_machine_check.sh BASELINE_WORKTREE BASELINE_TEST [RUNS]
#
# BASELINE_TEST: a test file in the baseline's test/ros that runs one goal
# on the same scene and prints the same line (before issue 29 the stack
# test's goal ran scene 3: the scene and the zero count were patched in by hand).
set -u
here=$(cd "$(dirname "$0")/.." && pwd)
base=$1 base_test=$2 runs=${3:-3}
run() {  # label, tree, test file
  (cd "$2" && source build/devel/setup.bash && timeout 400 rostest --text grasp_in_clutter "$3" 2>&1 |
     grep -E "command stream" | sed "s#^#$1 #")
}
load() {  # a 2-thread study, started again whenever it ends
  while true; do
    "$here/build/devel/lib/grasp_in_clutter/experiment" --scenes 20 --seed 50 --levels high --planners OR \
      --threads 2 --time-limit 120 --out "$(mktemp)" > /dev/null 2>&1
  done
}
for i in $(seq "$runs"); do run "quiet before" "$base" "$base_test"; run "quiet after" "$here" backoff.test; done
export -f load; export here
setsid bash -c load & loader=$!
sleep 5
for i in $(seq "$runs"); do run "busy before" "$base" "$base_test"; run "busy after" "$here" backoff.test; done
kill -- -"$loader"
