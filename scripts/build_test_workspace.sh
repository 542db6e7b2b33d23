#!/usr/bin/env bash
# Builds the test workspace (test/robotiq_msgs_ws: a stand-in for the Robotiq
# driver's message package, never installed) into BUILD/robotiq_msgs_ws, and
# prints its devel space for CMAKE_PREFIX_PATH, so that the package's build
# finds robotiq_2f_gripper_control and builds the Robotiq adapter.
set -euo pipefail
export PATH=/usr/bin:$PATH
build=$(mkdir -p "${1:-build}" && cd "${1:-build}" && pwd)
root=$(cd "$(dirname "$0")/.." && pwd)
ws="$build/robotiq_msgs_ws"
cmake -S "$root/test/robotiq_msgs_ws/src/robotiq_2f_gripper_control" -B "$ws/build" \
  -DCATKIN_DEVEL_PREFIX="$ws/devel" -DCMAKE_BUILD_TYPE=Release > "$ws.log" 2>&1 || { cat "$ws.log" >&2; exit 1; }
cmake --build "$ws/build" >> "$ws.log" 2>&1 || { cat "$ws.log" >&2; exit 1; }
echo "$ws/devel"
