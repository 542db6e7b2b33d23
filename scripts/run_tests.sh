#!/usr/bin/env bash
# `make test`: builds the package and its tests, runs every gtest and rostest
# (catkin's run_tests), then the package checks below, and prints one line
# "N passed, N failed". Exits non-zero on any failure.
#
# Package checks, each reported as one test case:
#   core_is_ros_free   no ros header in the core library (src/core, include/.../core)
#   core_layers_one_way  the core's folders include one way (scripts/check_core_layers.sh)
#   readme_commands    every command, flag, launch argument, topic and path the README names exists
#   rviz_screenshot    the README's rviz line under Xvfb with a goal: the screenshot shows the target and table
#   catkin_lint        catkin_lint finds no error
#   catkin_workspace   the package builds with catkin_make in a workspace
#   fuzz               5 s of libFuzzer on each harness (scene parser, world state) finds no crash
#   mocap_optitrack_config  the driver config script: every body, frames apart from the names
#   stop_mid_goal      robot.launch stopped mid-goal four ways: every node exits, none spins,
#                      one thread real-time (scripts/stop_mid_goal_check.py)
#   slurm_study        a tiny study on a one-node Slurm the check starts: 2 array tasks and
#                      the merge give the same runs as one process (scripts/slurm/)
set -uo pipefail
export PATH=/usr/bin:$PATH
build=${1:-build}
jobs=${2:-2}
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"

results="$build/test_results"
rm -rf "$results"
mkdir -p "$results/package_checks"

# The test workspace: a stand-in for the Robotiq driver's messages, so that
# the Robotiq adapter is built and tested (CMakeLists.txt).
robotiq_devel=$(bash scripts/build_test_workspace.sh "$build") || { echo "0 passed, 1 failed"; exit 1; }
export CMAKE_PREFIX_PATH="$robotiq_devel${CMAKE_PREFIX_PATH:+:$CMAKE_PREFIX_PATH}"
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DCATKIN_ENABLE_TESTING=ON > "$build.cmake.log" 2>&1 ||
  { cat "$build.cmake.log"; echo "0 passed, 1 failed"; exit 1; }
cmake --build "$build" -j"$jobs" && cmake --build "$build" --target tests -j"$jobs" ||
  { echo "build failed"; echo "0 passed, 1 failed"; exit 1; }

# gtests and rostests; failures are counted from the XML below.
make -C "$build" run_tests -j1 2>&1 | grep -vE '^(make|gmake)\[' | tail -n 200

check() {  # name, command...: runs the command, writes a JUnit file
  local name=$1; shift
  local log="$results/package_checks/$name.log"
  if "$@" > "$log" 2>&1; then
    printf '<testsuite name="package_checks" tests="1" failures="0"><testcase name="%s"/></testsuite>\n' "$name" \
      > "$results/package_checks/$name.xml"
    echo "[package check] $name: passed"
  else
    printf '<testsuite name="package_checks" tests="1" failures="1"><testcase name="%s"><failure message="see %s"/></testcase></testsuite>\n' \
      "$name" "$log" > "$results/package_checks/$name.xml"
    echo "[package check] $name: FAILED"; tail -n 30 "$log"
  fi
}
check core_is_ros_free bash -c '! grep -rnE "#include [<\"](ros|nodelet|actionlib|tf2_ros|pluginlib)/" src/core include/grasp_in_clutter/core'
check core_layers_one_way bash scripts/check_core_layers.sh
check readme_commands env BUILD="$(cd "$build" && pwd)" /usr/bin/python3 scripts/check_readme.py --run
check rviz_screenshot env BUILD="$(cd "$build" && pwd)" bash scripts/rviz_screenshot.sh "$build/rviz_shot.png"
check catkin_lint catkin_lint -W0 .
check catkin_workspace bash scripts/build_in_catkin_ws.sh
check fuzz bash scripts/fuzz.sh 5
check mocap_optitrack_config /usr/bin/python3 test/scripts/test_mocap_optitrack_config.py
check slurm_study bash test/scripts/test_slurm_study.sh "$build"
check stop_mid_goal bash -c "source '$build/devel/setup.bash' && /usr/bin/python3 scripts/stop_mid_goal_check.py"

/usr/bin/python3 scripts/summarize_test_results.py "$results"
