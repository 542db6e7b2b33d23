<?xml version="1.0"?>
<package format="3">
  <name>grasp_in_clutter</name>
  <version>0.1.0</version>
  <description>
    Grasping a target through clutter with online re-planning: a physics-based
    stochastic trajectory optimiser over MuJoCo (Agboh and Dogar, Humanoids 2018),
    a ROS-free core library and thin ROS 1 nodelets for a UR5 on a Ridgeback.
  </description>
  <maintainer email="maintainers@grasp-in-clutter.org">grasp_in_clutter developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>

  <build_depend>message_generation</build_depend>
  <depend>actionlib</depend>
  <depend>actionlib_msgs</depend>
  <depend>diagnostic_updater</depend>
  <depend>nav_msgs</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>roscpp</depend>
  <depend>rosgraph_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>tf2_eigen</depend>
  <depend>tf2_ros</depend>
  <depend>topic_tools</depend>
  <depend>visualization_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>std_msgs</depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <depend>mujoco</depend>
  <!-- The Robotiq 2F driver's messages: the adapter is built only where they
       are (CMakeLists.txt). Named, so that a workspace holding both builds
       the driver first; Debian does not package it. -->
  <build_depend>robotiq_2f_gripper_control</build_depend>
  <exec_depend>message_runtime</exec_depend>
  <exec_depend>rviz</exec_depend>
  <exec_depend>tf2_msgs</exec_depend>  <!-- preflight.py reads /tf -->
  <test_depend>gtest</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>tf2_msgs</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
