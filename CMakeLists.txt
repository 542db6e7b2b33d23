cmake_minimum_required(VERSION 3.16)
project(grasp_in_clutter)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(catkin REQUIRED COMPONENTS
  actionlib
  actionlib_msgs
  diagnostic_updater
  geometry_msgs
  message_generation
  nav_msgs
  nodelet
  pluginlib
  roscpp
  rosgraph_msgs
  sensor_msgs
  std_msgs
  tf2_eigen
  tf2_ros
  topic_tools
  visualization_msgs
)
find_package(Eigen3 REQUIRED)
find_package(mujoco REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)

add_message_files(FILES GripperVelocity.msg ObjectState.msg WorldState.msg)
add_service_files(FILES LoadScene.srv)
add_action_files(FILES GraspInClutter.action)
generate_messages(DEPENDENCIES actionlib_msgs geometry_msgs std_msgs)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES grasp_in_clutter_core grasp_in_clutter_nodelets
  CATKIN_DEPENDS actionlib actionlib_msgs diagnostic_updater geometry_msgs message_runtime nav_msgs
    nodelet pluginlib roscpp rosgraph_msgs sensor_msgs std_msgs tf2_eigen tf2_ros topic_tools visualization_msgs
  DEPENDS EIGEN3
)

include_directories(include ${catkin_INCLUDE_DIRS})

# ---------------------------------------------------------------------------
# The ROS-free core, one folder per concept; includes run one way:
# common <- scene <- physics <- planning <- study (base: common only). Checked
# by the core_layers_one_way check of `make test`.
# It must not include ROS headers: the core_is_ros_free check of `make test`.
add_library(grasp_in_clutter_core
  # common/: errors, random numbers, number text, strict YAML, thread priority
  src/core/common/number_format.cpp
  src/core/common/yaml_fields.cpp
  src/core/common/thread_priority.cpp
  # scene/: scenes, scene files, random scenes, uncertainty
  src/core/scene/random_scene.cpp
  src/core/scene/scene.cpp
  src/core/scene/scene_file.cpp
  src/core/scene/uncertainty.cpp
  # physics/: the MuJoCo model, world and state
  src/core/physics/mjcf.cpp
  src/core/physics/random_drive.cpp
  src/core/physics/frozen_objects.cpp
  src/core/physics/world.cpp
  src/core/physics/world_model.cpp
  src/core/physics/world_options.cpp
  # planning/: Eq. (2), PBSTO, OR and NR
  src/core/planning/cost.cpp
  src/core/planning/clutter_field.cpp
  src/core/planning/execution_tracker.cpp
  src/core/planning/action_runner.cpp
  src/core/planning/grasp_attempts.cpp
  src/core/planning/pbsto.cpp
  src/core/planning/size_growth.cpp
  src/core/planning/planner_options.cpp
  src/core/planning/replanning.cpp
  src/core/planning/online_replanning.cpp
  src/core/planning/or_run.cpp
  src/core/planning/blocking_schedule.cpp
  src/core/planning/overlapped_schedule.cpp
  src/core/planning/naive_replanning.cpp
  src/core/planning/recovery.cpp
  src/core/planning/run_result.cpp
  src/core/planning/run_recorder.cpp
  src/core/planning/state_deviation.cpp
  src/core/planning/straight_line.cpp
  src/core/planning/adaptive_lead.cpp
  src/core/planning/approach_paths.cpp
  src/core/planning/back_off.cpp
  src/core/planning/fresh_start.cpp
  src/core/planning/thread_pool.cpp
  # study/: the simulation study
  src/core/study/experiment.cpp
  src/core/study/run_trace.cpp
  src/core/study/sim_execution_world.cpp
  # base/: the robot's hardware side: base control, mocap, arm, gripper
  src/core/base/arm_hold.cpp
  src/core/base/base_transform.cpp
  src/core/base/command_stream.cpp
  src/core/base/mocap_frames.cpp
  src/core/base/pose_tracker.cpp
  src/core/base/robot_config.cpp
  src/core/base/robotiq_activation.cpp
  src/core/base/robotiq_registers.cpp
  src/core/base/velocity_limiter.cpp
)
target_include_directories(grasp_in_clutter_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_compile_options(grasp_in_clutter_core PRIVATE -Wall -Wextra -Werror)
target_compile_definitions(grasp_in_clutter_core PRIVATE
  GIC_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(grasp_in_clutter_core PUBLIC Eigen3::Eigen mujoco::mujoco yaml-cpp Threads::Threads)

# Command-line tools over the core (no ROS master needed).
add_executable(grasp_demo src/tools/grasp_demo.cpp)
target_link_libraries(grasp_demo grasp_in_clutter_core)
add_executable(bench_world src/tools/bench_world.cpp)
target_link_libraries(bench_world grasp_in_clutter_core)
add_executable(count_throws src/tools/count_throws.cpp)
target_link_libraries(count_throws grasp_in_clutter_core)
add_executable(table_holds src/tools/table_holds.cpp)
target_link_libraries(table_holds grasp_in_clutter_core)
add_executable(make_scene src/tools/make_scene.cpp)
target_link_libraries(make_scene grasp_in_clutter_core)
add_executable(experiment src/tools/experiment.cpp)
target_link_libraries(experiment grasp_in_clutter_core)
add_executable(bench_planner src/tools/bench_planner.cpp)
target_link_libraries(bench_planner grasp_in_clutter_core)

# ---------------------------------------------------------------------------
# The ROS layer: thin nodelets over the core, one plugin library.
add_library(grasp_in_clutter_nodelets
  src/ros/arm_monitor_nodelet.cpp
  src/ros/base_controller_nodelet.cpp
  src/ros/ur_modes.cpp
  src/ros/conversions.cpp
  src/ros/memory_policy.cpp
  src/ros/params.cpp
  src/ros/plan_markers.cpp
  src/ros/planner_nodelet.cpp
  src/ros/ros_execution_world.cpp
  src/ros/sim_world_nodelet.cpp
  src/ros/state_estimator_nodelet.cpp
)
target_link_libraries(grasp_in_clutter_nodelets grasp_in_clutter_core ${catkin_LIBRARIES})
target_compile_options(grasp_in_clutter_nodelets PRIVATE -Wall -Wextra)
# A plugin with a missing symbol fails here, not when a manager loads it (a
# symbol lookup error kills the manager with every nodelet in it).
target_link_options(grasp_in_clutter_nodelets PRIVATE -Wl,--no-undefined)
add_dependencies(grasp_in_clutter_nodelets ${${PROJECT_NAME}_EXPORTED_TARGETS} ${catkin_EXPORTED_TARGETS})

# The Robotiq 2F adapter (and the emulator of its driver) speak the driver's
# messages, whose package (robotiq_2f_gripper_control) Debian does not have:
# built when it is found. `make test` builds a stand-in with only its two
# messages (test/robotiq_msgs_ws, never installed), so they are tested.
# package.xml names it (a build_depend), so that a catkin workspace holding
# both builds it first; without it the library holds stand-ins that refuse to
# start, naming it (robotiq_missing_nodelet.cpp).
find_package(robotiq_2f_gripper_control QUIET)
if(robotiq_2f_gripper_control_FOUND)
  add_library(grasp_in_clutter_robotiq
    src/ros/robotiq_adapter_nodelet.cpp
    src/ros/robotiq_emulator_nodelet.cpp
  )
  target_include_directories(grasp_in_clutter_robotiq PRIVATE ${robotiq_2f_gripper_control_INCLUDE_DIRS})
  add_dependencies(grasp_in_clutter_robotiq ${catkin_EXPORTED_TARGETS})
  message(STATUS "robotiq_2f_gripper_control found: the Robotiq adapter is built")
else()
  add_library(grasp_in_clutter_robotiq src/ros/robotiq_missing_nodelet.cpp)
  message(WARNING "robotiq_2f_gripper_control not found: the Robotiq adapter is NOT built, and robot.launch "
    "with gripper:=robotiq stops at once naming it. Build this package in one catkin workspace beside "
    "robotiq_2f_gripper_control (README, \"On the real robot\"), or run with gripper:=topics.")
endif()
target_link_libraries(grasp_in_clutter_robotiq grasp_in_clutter_nodelets ${catkin_LIBRARIES})
target_compile_options(grasp_in_clutter_robotiq PRIVATE -Wall -Wextra)
target_link_options(grasp_in_clutter_robotiq PRIVATE -Wl,--no-undefined)
install(TARGETS grasp_in_clutter_robotiq LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})

install(TARGETS grasp_in_clutter_core grasp_in_clutter_nodelets
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})
install(TARGETS grasp_demo bench_world count_throws table_holds make_scene experiment bench_planner
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY config launch models DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
catkin_install_python(PROGRAMS scripts/send_goal.py scripts/preflight.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# ---------------------------------------------------------------------------
if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_core
    test/core/common/test_thread_priority.cpp
    test/core/scene/test_scene.cpp
    test/core/scene/test_scene_file.cpp
    test/core/scene/test_random_scene.cpp
    test/core/scene/test_difficult_scene.cpp
    test/core/scene/test_uncertainty.cpp
    test/core/physics/test_dense_scenes.cpp
    test/core/physics/test_frozen_objects.cpp
    test/core/physics/test_world.cpp
    test/core/physics/test_physics.cpp
    test/core/physics/test_servos.cpp
    test/core/physics/test_base_limited_commands.cpp
    test/core/planning/test_adaptive_lead.cpp
    test/core/planning/test_cost.cpp
    test/core/planning/test_clutter_field.cpp
    test/core/planning/test_control_walk.cpp
    test/core/planning/test_size_growth.cpp
    test/core/planning/test_approach_paths.cpp
    test/core/planning/test_back_off.cpp
    test/core/planning/test_fresh_start.cpp
    test/core/planning/test_pbsto.cpp
    test/core/planning/test_executors.cpp
    test/core/planning/test_run_budget.cpp
    test/core/planning/test_recovery.cpp
    test/core/planning/test_overlap.cpp
    test/core/study/test_experiment.cpp
    test/core/study/test_run_trace.cpp
    test/core/study/test_committed_configs.cpp
    test/core/base/test_arm_hold.cpp
    test/core/base/test_base_control.cpp
    test/core/base/test_command_stream.cpp
    test/core/common/test_latest_value.cpp
    test/core/base/test_mocap_frames.cpp
    test/core/base/test_pose_tracker.cpp
    test/core/base/test_robotiq_activation.cpp
    test/core/base/test_robotiq_registers.cpp
    test/core/test_main.cpp
  )
  target_link_libraries(test_core grasp_in_clutter_core)
  target_include_directories(test_core PRIVATE test/core)
  add_dependencies(test_core experiment)

  catkin_add_gtest(test_conversions test/ros/test_conversions.cpp)
  target_link_libraries(test_conversions grasp_in_clutter_nodelets ${catkin_LIBRARIES})

  # rostests: the nodelets in the simulated stack.
  find_package(rostest REQUIRED)
  # A gtest client of the nodelets, started by its .test launch file.
  function(add_nodelet_rostest name launch_file source)
    add_rostest_gtest(${name} ${launch_file} ${source})
    target_link_libraries(${name} ${catkin_LIBRARIES})
    add_dependencies(${name} grasp_in_clutter_nodelets ${${PROJECT_NAME}_EXPORTED_TARGETS})
  endfunction()
  add_nodelet_rostest(test_stack test/ros/stack.test test/ros/test_stack.cpp)
  target_link_libraries(test_stack grasp_in_clutter_core)  # the difficult scene to compare with
  add_rostest(test/ros/hz.test DEPENDENCIES grasp_in_clutter_nodelets)
  add_rostest(test/ros/late.test DEPENDENCIES test_stack grasp_in_clutter_nodelets)
  add_rostest(test/ros/coast.test DEPENDENCIES test_stack grasp_in_clutter_nodelets)
  add_rostest(test/ros/backoff.test DEPENDENCIES test_stack grasp_in_clutter_nodelets)
  add_rostest(test/ros/busy.test DEPENDENCIES test_stack experiment grasp_in_clutter_nodelets)
  add_nodelet_rostest(test_faults test/ros/faults.test test/ros/test_faults.cpp)
  add_nodelet_rostest(test_no_state test/ros/no_state.test test/ros/test_no_state.cpp)
  add_nodelet_rostest(test_arm_monitor test/ros/arm_monitor.test test/ros/test_arm_monitor.cpp)
  add_nodelet_rostest(test_mocap test/ros/mocap.test test/ros/test_mocap.cpp)
  add_nodelet_rostest(test_soak test/ros/soak.test test/ros/test_soak.cpp)
  add_nodelet_rostest(test_sim_time test/ros/sim_time.test test/ros/test_sim_time.cpp)
  add_nodelet_rostest(test_start_up test/ros/start_up.test test/ros/test_start_up.cpp)
  add_nodelet_rostest(test_execution_world test/ros/execution_world.test test/ros/test_execution_world.cpp)
  target_link_libraries(test_execution_world grasp_in_clutter_nodelets)
  # robot.launch against the emulated drivers (needs the Robotiq adapter).
  if(robotiq_2f_gripper_control_FOUND)
    add_nodelet_rostest(test_robot test/ros/robot_optitrack.test test/ros/test_robot.cpp)
    add_dependencies(test_robot grasp_in_clutter_robotiq)
    add_rostest(test/ros/robot_vrpn.test DEPENDENCIES test_robot)
    add_rostest(test/ros/robot_lost_activation.test DEPENDENCIES test_robot)
    add_rostest(test/ros/robot_startup_fault.test DEPENDENCIES test_robot)
    add_rostest(test/ros/robot_startup_never_activates.test DEPENDENCIES test_robot)
    add_rostest(test/ros/preflight.test DEPENDENCIES grasp_in_clutter_robotiq)
    add_rostest(test/ros/robot_faults.test DEPENDENCIES test_robot)
    add_rostest(test/ros/robot_lying_down.test DEPENDENCIES test_robot)
    add_rostest(test/ros/robot_static_table.test DEPENDENCIES test_robot)
    add_rostest(test/ros/robot_z_up.test DEPENDENCIES test_robot)
  endif()
  target_compile_definitions(test_start_up PRIVATE GIC_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  target_compile_definitions(test_core PRIVATE
    GIC_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/test/data"
    GIC_EXPERIMENT_BIN="$<TARGET_FILE:experiment>"
    GIC_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
endif()
