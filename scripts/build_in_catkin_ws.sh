#!/usr/bin/env bash
# Builds the package in a catkin workspace beside the Robotiq driver's
# package (the stand-in test/robotiq_msgs_ws/src/robotiq_2f_gripper_control,
# a sibling in src/), as the README tells a lab to: with catkin_make, fully,
# then checks that the real Robotiq adapter was built and loads; and with
# catkin build (catkin-tools), one package at a time and up to each one's
# configure, checking that it found the driver's package there too. Both
# build the driver's first only because package.xml names it.
#   scripts/build_in_catkin_ws.sh [WORKSPACE_ROOT]
set -euo pipefail
export PATH=/usr/bin:$PATH
root=$(cd "$(dirname "$0")/.." && pwd)
base=${1:-${TMPDIR:-/tmp}/grasp_in_clutter_ws}
fill() {  # a workspace's src/: this package and the driver's, as siblings
  mkdir -p "$1/src"
  ln -sfn "$root" "$1/src/grasp_in_clutter"
  ln -sfn "$root/test/robotiq_msgs_ws/src/robotiq_2f_gripper_control" "$1/src/robotiq_2f_gripper_control"
}

ws="$base/catkin_make"
# In full each time: a workspace another tree built could be newer than this
# tree's CMakeLists.txt, and catkin_make would then not configure again.
rm -rf "$ws/build" "$ws/devel"
fill "$ws"
(cd "$ws" && catkin_make -j2 -DCMAKE_BUILD_TYPE=Release > "$ws/catkin_make.log" 2>&1) ||
  { tail -40 "$ws/catkin_make.log"; exit 1; }
test -x "$ws/devel/lib/grasp_in_clutter/grasp_demo"
grep -q "the Robotiq adapter is built" "$ws/catkin_make.log" ||
  { echo "catkin_make: the Robotiq adapter was not built beside its driver"; grep -i robotiq "$ws/catkin_make.log"; exit 1; }
# The adapter loads: a nodelet of it advertises the driver's command topic.
(
  set +u
  source "$ws/devel/setup.bash"
  export ROS_MASTER_URI=http://localhost:$((20000 + RANDOM % 20000))
  roscore -p "${ROS_MASTER_URI##*:}" > "$ws/roscore.log" 2>&1 & core=$!
  trap 'kill $core $node 2> /dev/null; wait 2> /dev/null' EXIT
  sleep 3
  rosrun nodelet nodelet standalone grasp_in_clutter/robotiq_adapter > "$ws/adapter.log" 2>&1 & node=$!
  for _ in $(seq 30); do
    rostopic list 2> /dev/null | grep -q Robotiq2FGripperRobotOutput && exit 0
    sleep 0.5
  done
  echo "the Robotiq adapter built by catkin_make did not load:"; cat "$ws/adapter.log"; exit 1
)

ws="$base/catkin_build"
rm -rf "$ws/build" "$ws/devel" "$ws/logs"
fill "$ws"
(cd "$ws" && catkin init > /dev/null && catkin config --cmake-args -DCMAKE_BUILD_TYPE=Release > /dev/null &&
  catkin build --no-status --no-notify -p 1 --make-args cmake_check_build_system > "$ws/build.log" 2>&1) ||
  { tail -40 "$ws/build.log"; exit 1; }
grep -rq "the Robotiq adapter is built" "$ws/logs/grasp_in_clutter" ||
  { echo "catkin build: the driver's package was not found"; grep -ri robotiq "$ws/logs/grasp_in_clutter" | tail; exit 1; }
echo "catkin workspaces OK: catkin_make built and loaded the Robotiq adapter; catkin build found its driver ($base)"
