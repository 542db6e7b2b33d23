#!/usr/bin/env bash
# The README's rviz line, run headless: the simulated stack with rviz under
# Xvfb, one goal sent, screenshots of the screen until the target's red
# marker shows (or 90 s pass). Exit 0 when the last screenshot shows the
# scene: enough of the target's red and of the table's colour
# (scripts/check_screenshot.py). `make test` runs it; `make rviz` is the
# same with a window of your own.
#   bash scripts/rviz_screenshot.sh OUT.png [seed] [level]
set -o pipefail
export PATH=/usr/bin:$PATH
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD:-$root/build}
out=${1:?usage: rviz_screenshot.sh OUT.png [seed] [level]}
seed=${2:-3}; level=${3:-low}
# shellcheck disable=SC1091
source "$build/devel/setup.bash"
export ROS_MASTER_URI=http://127.0.0.1:11412
display=""
for n in $(seq 90 99); do [ -e "/tmp/.X$n-lock" ] || { display=:$n; break; }; done
[ -n "$display" ] || { echo "rviz_screenshot: no free X display in :90-:99"; exit 1; }
Xvfb "$display" -screen 0 1280x800x24 > /dev/null 2>&1 &
xvfb=$!
log=$(mktemp /tmp/grasp_in_clutter_rviz.XXXXXX.log)
launch=""; goal=""
stop_stack() {
  [ -n "$goal" ] && kill "$goal" 2>/dev/null
  [ -n "$launch" ] && { kill -INT "$launch" 2>/dev/null; wait "$launch" 2>/dev/null; }
  goal=""; launch=""
}
cleanup() {
  stop_stack
  kill $xvfb 2>/dev/null; wait $xvfb 2>/dev/null
}
trap cleanup EXIT
for _ in $(seq 100); do DISPLAY=$display import -window root "$out" 2> /dev/null && break; sleep 0.1; done  # until Xvfb answers
# rviz (Debian's 1.14 on OGRE 1.12, software GL) now and then segfaults while
# it sets up OpenGL, before it draws anything (seen once here, 2026-12-15, in
# a make test that passed otherwise). That is rviz's start-up, not the
# stack: start the stack again, once.
for attempt in 1 2; do
  DISPLAY=$display roslaunch -p 11412 grasp_in_clutter sim.launch seed:="$seed" uncertainty:="$level" rviz:=true \
    >> "$log" 2>&1 &
  launch=$!
  for _ in $(seq 100); do rosnode list > /dev/null 2>&1 && break; sleep 0.2; done  # until the master answers
  python3 "$root/scripts/send_goal.py" --server-wait 60 > /dev/null 2>&1 &
  goal=$!
  for _ in $(seq 90); do
    if DISPLAY=$display import -window root "$out" 2> /dev/null &&
       /usr/bin/python3 "$root/scripts/check_screenshot.py" "$out" > /dev/null; then
      /usr/bin/python3 "$root/scripts/check_screenshot.py" "$out"
      exit 0
    fi
    grep -q "\[rviz-[0-9]*\] process has died" "$log" && break
    sleep 1  # rviz renders on its own clock; the check above is the condition waited for
  done
  grep -q "\[rviz-[0-9]*\] process has died" "$log" || break
  echo "rviz_screenshot: rviz died at start-up (attempt $attempt; log: $log)"
  stop_stack
  sed -i 's/\[rviz-\([0-9]*\)\] process has died/[rviz-\1] had died/' "$log"  # the next attempt looks afresh
done
echo "rviz_screenshot: no screenshot showed the scene within 90 s (log: $log)"
/usr/bin/python3 "$root/scripts/check_screenshot.py" "$out"
exit 1
