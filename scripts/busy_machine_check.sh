#!/bin/bash
# The command stream across back-offs, quiet and busy (issue 29): one OR goal
# per run through the simulated stack on the scene that backs off
# (test/ros/backoff.test), with the planner's command thread real-time (sim.launch's
# realtime_priority, 10) and without (0), alternated; then the same beside a
# 2-thread experiment process started in its own session (so in its own
# scheduler autogroup, as a process started from another terminal is).
# Prints the test's "command stream:" lines (largest gap, zero commands,
# re-plans, wall time).
#
#   scripts/busy_machine_check.sh [RUNS]
set -u  # (unset while ROS's setup.bash is sourced: it reads unset variables)
here=$(cd "$(dirname "$0")/.." && pwd)
runs=${1:-3}
run() {  # label, realtime priority
  (cd "$here" && set +u && source build/devel/setup.bash &&
     timeout 400 rostest --text grasp_in_clutter backoff.test realtime_priority:="$2" 2>&1 |
     grep -E "command stream|Failure|Expected" | sed "s#^#$1 #")
}
load() {  # a 2-thread study, started again whenever it ends
  while true; do
    "$here/build/devel/lib/grasp_in_clutter/experiment" --scenes 20 --seed 50 --levels high --planners OR \
      --threads 2 --time-limit 120 --out /dev/null > /dev/null 2>&1
  done
}
for i in $(seq "$runs"); do run "quiet realtime" 10; run "quiet normal" 0; done
export -f load; export here
setsid bash -c load & loader=$!
sleep 5
for i in $(seq "$runs"); do run "busy realtime" 10; run "busy normal" 0; done
kill -- -"$loader"
