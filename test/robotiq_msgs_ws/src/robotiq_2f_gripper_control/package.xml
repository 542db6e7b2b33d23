<?xml version="1.0"?>
<package format="2">
  <name>robotiq_2f_gripper_control</name>
  <version>0.0.0</version>
  <description>
    Test stand-in for the Robotiq 2F driver's message package (not packaged for
    Debian): only its two message definitions, with the driver's field names and
    types, so that grasp_in_clutter's robotiq_adapter is built and tested. Never
    installed; a robot uses the real driver's package.
  </description>
  <maintainer email="grasp-in-clutter@example.org">grasp_in_clutter developers</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
</package>
