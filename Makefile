# grasp_in_clutter: the two commands of the README.
#   make demo   install what is needed, build, run the simulated stack headless
#   make test   install what is needed, build, run every test; ends with "N passed, N failed"
# Other targets: demo-core (no ROS), rviz, deps, build, bench, catkin-ws, lint, clean.

SHELL := /bin/bash
# catkin needs Debian's python3 (with catkin_pkg), not a pyenv one on PATH.
export PATH := /usr/bin:$(PATH)
BUILD ?= build
JOBS ?= 2
BIN := $(BUILD)/devel/lib/grasp_in_clutter

DEBIAN_PACKAGES := \
  ros-base-dev catkin ros-message-generation ros-message-runtime \
  libnodeletlib-dev libnodeletlib-tools pluginlib-dev \
  libactionlib-dev python3-actionlib libtopic-tools-dev python3-diagnostic-msgs python3-sensor-msgs python3-tf2-msgs libtf2-ros-dev libtf2-eigen-dev libtf2-geometry-msgs-dev \
  ros-geometry-msgs ros-std-msgs ros-visualization-msgs ros-nav-msgs ros-sensor-msgs \
  librostest-dev python3-rostest python3-roslaunch python3-rosmaster python3-rosnode python3-rostopic \
  libdiagnostic-updater-dev libmujoco-dev libqhull-dev libeigen3-dev libyaml-cpp-dev libgtest-dev \
  python3-matplotlib catkin-lint catkin-tools cmake g++ make clang libclang-rt-14-dev rosbash \
  rviz xvfb imagemagick slurm-wlm munge

.PHONY: demo demo-core rviz test deps build tests bench fuzz catkin-ws lint clean

# The simulated ROS stack, headless, grasping a target (scripts/demo.sh).
# SEED, LEVEL (none|low|medium|high) and STRATEGY (OR|NR) choose the run.
demo: build
	BUILD=$(abspath $(BUILD)) bash scripts/demo.sh $(or $(SEED),3) $(or $(LEVEL),low) $(or $(STRATEGY),OR)

# The same in-process, without ROS: the core alone.
demo-core: build
	$(BIN)/grasp_demo $(DEMO_ARGS)

# The simulated stack with rviz: in a window on $$DISPLAY, or without one a
# screenshot under Xvfb to rviz_shot.png (what make test checks).
rviz: build
	@if [ -n "$$DISPLAY" ]; then \
	  source $(BUILD)/devel/setup.bash && roslaunch grasp_in_clutter sim.launch seed:=$(or $(SEED),3) uncertainty:=$(or $(LEVEL),low) rviz:=true; \
	else \
	  BUILD=$(abspath $(BUILD)) bash scripts/rviz_screenshot.sh rviz_shot.png $(or $(SEED),3) $(or $(LEVEL),low); \
	fi

test: deps
	@bash scripts/run_tests.sh $(BUILD) $(JOBS)

deps:
	@bash scripts/install_deps.sh $(DEBIAN_PACKAGES)

build: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DCATKIN_ENABLE_TESTING=ON > $(BUILD).cmake.log 2>&1 || (cat $(BUILD).cmake.log; exit 1)
	cmake --build $(BUILD) -j$(JOBS)

tests: build
	cmake --build $(BUILD) --target tests -j$(JOBS)

# libFuzzer on the scene-file parser (make test runs it for 5 s).
fuzz: deps
	bash scripts/fuzz.sh $(or $(SECONDS),60)

bench: build
	$(BIN)/bench_world
	$(BIN)/bench_planner --json

# The same package built inside a catkin workspace with catkin_make.
catkin-ws: deps
	bash scripts/build_in_catkin_ws.sh

lint: deps
	catkin_lint --strict -W1 .

clean:
	rm -rf $(BUILD) $(BUILD).cmake.log ws
