#!/usr/bin/env bash
# `make demo`: the simulated stack headless (launch/sim.launch), one goal sent
# through the action with its feedback printed, the outcome at the end, and
# the stack shut down. Arguments: seed, uncertainty level, strategy (OR/NR).
set -o pipefail
export PATH=/usr/bin:$PATH
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD:-$root/build}
seed=${1:-3}; level=${2:-low}; strategy=${3:-OR}
# shellcheck disable=SC1091
source "$build/devel/setup.bash"
export ROS_MASTER_URI=http://127.0.0.1:11411   # a master of our own, not a user's
log=$(mktemp /tmp/grasp_in_clutter_demo.XXXXXX.log)
roslaunch -p 11411 grasp_in_clutter sim.launch seed:="$seed" uncertainty:="$level" > "$log" 2>&1 &
launch=$!
trap 'kill -INT $launch 2>/dev/null; wait $launch 2>/dev/null' EXIT
echo "simulated stack: scene $seed, $level uncertainty, $strategy (log: $log)"
for _ in $(seq 100); do rosnode list > /dev/null 2>&1 && break; sleep 0.2; done  # until the master answers
python3 "$root/scripts/send_goal.py" --strategy "$strategy" --server-wait 60
