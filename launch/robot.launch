<!-- The real robot: UR5 on a Ridgeback with a Robotiq 2F gripper, objects
     tracked by OptiTrack. Start the drivers yourself first (README, "On the
     real robot"): mocap_optitrack (mocap:=optitrack, /mocap_node/<body>/pose)
     or vrpn_client_ros (mocap:=vrpn, /vrpn_client_node/<body>/pose), the
     Ridgeback's base driver (takes /cmd_vel at base_link), ur_robot_driver
     holding the arm still (/joint_states; robot_program_running, safety_mode
     and robot_mode under /ur_hardware_interface), and the
     Robotiq 2F driver (robotiq_2f_gripper_control: Robotiq2FGripperRobotOutput
     and Robotiq2FGripperRobotInput). launch/emulated_drivers.launch stands in
     for all of them.

     The planner can run on a separate workstation: set planner_machine and
     planner_address (a <machine> entry; the machine needs this package and
     env-loader set up, see the ROS machine tag documentation). -->
<launch>
  <arg name="scene" doc="the planning scene: shapes, masses and frictions of the objects on the table"/>
  <arg name="mocap" default="optitrack" doc="the mocap driver's topic names: optitrack (mocap_optitrack) or vrpn (vrpn_client_ros)"/>
  <arg name="gripper" default="robotiq" doc="robotiq: the robotiq_adapter speaks to the Robotiq 2F driver; topics: a gripper driver that takes gripper/command and reports gripper/opening (std_msgs/Float64, metres) itself"/>
  <arg name="position_noise" default="0.0" doc="artificial mocap noise [m] (paper: 0.005, 0.01, 0.015)"/>
  <arg name="threads" default="0"/>
  <arg name="overlap" default="true" doc="OR re-plans while the action runs (issue 10); false: the paper's blocking Alg. 2"/>
  <arg name="overlap_lead" default="" doc="s before an action's end its overlapped re-plan starts (a longer one is late); empty: replan.overlap_lead of config/planner.yaml"/>
  <!-- The lab's own config files, so that nothing in the package is edited. -->
  <arg name="frame_prefix" default="gic/" doc="before the stack's tf frames (gic/table, gic/gripper, gic/&lt;object&gt;), apart from the drivers' frames named after the rigid bodies"/>
  <arg name="robot_config" default="$(find grasp_in_clutter)/config/robot.yaml" doc="the gripper's mount on the base and the base's limits"/>
  <arg name="mocap_config" default="$(find grasp_in_clutter)/config/mocap.yaml" doc="the rigid bodies and their timeouts"/>
  <arg name="planner_config" default="$(find grasp_in_clutter)/config/planner.yaml" doc="the planner's settings (every key optional)"/>
  <arg name="world_config" default="$(find grasp_in_clutter)/config/world.yaml" doc="the planning world's physics and task regions"/>
  <arg name="planner_machine" default="localhost"/>
  <arg name="realtime_priority" default="10" doc="the planner's command thread, and only it, runs SCHED_FIFO at this priority, so that the command stream does not pause on a busy machine (0: off; without the privilege: a warning, normal priority)"/>
  <arg name="planner_address" default="localhost"/>
  <arg name="planner_env_loader" default="/opt/ros/env.sh"/>

  <machine name="$(arg planner_machine)" address="$(arg planner_address)"
           env-loader="$(arg planner_env_loader)" default="never"
           unless="$(eval planner_machine == 'localhost')"/>

  <node pkg="nodelet" type="nodelet" name="robot_manager" args="manager" output="screen"/>

  <node pkg="nodelet" type="nodelet" name="state_estimator" args="load grasp_in_clutter/state_estimator robot_manager" output="screen">
    <rosparam command="load" file="$(arg robot_config)"/>
    <rosparam command="load" file="$(arg mocap_config)"/>
    <param name="world_config" value="$(arg world_config)"/>
    <param name="scene_file" value="$(arg scene)"/>
    <param name="position_noise" value="$(arg position_noise)"/>
    <param name="frame_prefix" value="$(arg frame_prefix)"/>
    <param name="pose_topic" value="mocap_node/{body}/pose" if="$(eval mocap == 'optitrack')"/>
    <param name="pose_topic" value="vrpn_client_node/{body}/pose" if="$(eval mocap == 'vrpn')"/>
  </node>

  <!-- The gripper's opening in metres over the Robotiq driver's registers. -->
  <!-- required: built without robotiq_2f_gripper_control it refuses to start,
       naming it, and the launch stops at once. -->
  <node pkg="nodelet" type="nodelet" name="robotiq_adapter" args="load grasp_in_clutter/robotiq_adapter robot_manager" output="screen"
        if="$(eval gripper == 'robotiq')" required="true">
    <rosparam command="load" file="$(arg robot_config)"/>
  </node>

  <!-- Presses the e-stop when the UR5 leaves its hold pose, its program stops,
       or its safety or robot mode says it is stopped. -->
  <node pkg="nodelet" type="nodelet" name="arm_monitor" args="load grasp_in_clutter/arm_monitor robot_manager" output="screen">
    <rosparam command="load" file="$(arg robot_config)"/>
    <remap from="robot_program_running" to="/ur_hardware_interface/robot_program_running"/>
    <remap from="safety_mode" to="/ur_hardware_interface/safety_mode"/>
    <remap from="robot_mode" to="/ur_hardware_interface/robot_mode"/>
  </node>

  <node pkg="nodelet" type="nodelet" name="base_controller" args="load grasp_in_clutter/base_controller robot_manager" output="screen">
    <rosparam command="load" file="$(arg robot_config)"/>
  </node>

  <!-- Standalone, so that it can run on the planning workstation. -->
  <node pkg="nodelet" type="nodelet" name="planner" args="standalone grasp_in_clutter/planner" output="screen"
        machine="$(arg planner_machine)" if="$(eval planner_machine != 'localhost')">
    <rosparam command="load" file="$(arg robot_config)"/>
    <param name="scene_file" value="$(arg scene)"/>
    <param name="planner_config" value="$(arg planner_config)"/>
    <param name="world_config" value="$(arg world_config)"/>
    <param name="threads" value="$(arg threads)"/>
    <param name="overlap" value="$(arg overlap)"/>
    <param name="overlap_lead" value="$(arg overlap_lead)" if="$(eval overlap_lead != '')"/>
    <param name="realtime_priority" value="$(arg realtime_priority)"/>
    <param name="frame_prefix" value="$(arg frame_prefix)"/>
  </node>
  <node pkg="nodelet" type="nodelet" name="planner" args="standalone grasp_in_clutter/planner" output="screen"
        if="$(eval planner_machine == 'localhost')">
    <rosparam command="load" file="$(arg robot_config)"/>
    <param name="scene_file" value="$(arg scene)"/>
    <param name="planner_config" value="$(arg planner_config)"/>
    <param name="world_config" value="$(arg world_config)"/>
    <param name="threads" value="$(arg threads)"/>
    <param name="overlap" value="$(arg overlap)"/>
    <param name="overlap_lead" value="$(arg overlap_lead)" if="$(eval overlap_lead != '')"/>
    <param name="realtime_priority" value="$(arg realtime_priority)"/>
    <param name="frame_prefix" value="$(arg frame_prefix)"/>
  </node>
</launch>
