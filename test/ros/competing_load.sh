#!/bin/bash
# busy.test's competing load: a 2-thread study beside the stack. roslaunch
# appends __name:= and __log:= to a node's arguments, which experiment
# refuses, so they are dropped here. The binary is the devel space's, the
# first of CMAKE_PREFIX_PATH (what setup.bash sets).
exec "${CMAKE_PREFIX_PATH%%:*}/lib/grasp_in_clutter/experiment" --scenes 100 --seed 50 --levels high --planners OR --threads 2 \
  --time-limit 120 --out /dev/null
