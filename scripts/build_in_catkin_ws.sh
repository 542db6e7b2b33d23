#!/usr/bin/env bash
# Builds the package as one package of a catkin workspace (ws/src/grasp_in_clutter
# is a link to this folder) with catkin_make, to show it is a normal catkin
# package and not only a CMake project.
set -euo pipefail
export PATH=/usr/bin:$PATH
root=$(cd "$(dirname "$0")/.." && pwd)
ws=${1:-${TMPDIR:-/tmp}/grasp_in_clutter_ws}
mkdir -p "$ws/src"
ln -sfn "$root" "$ws/src/grasp_in_clutter"
cd "$ws"
catkin_make -j2 -DCMAKE_BUILD_TYPE=Release > "$ws/catkin_make.log" 2>&1 || { tail -40 "$ws/catkin_make.log"; exit 1; }
test -x "$ws/devel/lib/grasp_in_clutter/grasp_demo"
echo "catkin workspace build OK: $ws"
