<class_libraries>
<library path="lib/libgrasp_in_clutter_nodelets">
  <class name="grasp_in_clutter/planner" type="gic::ros_bridge::PlannerNodelet" base_class_type="nodelet::Nodelet">
    <description>Serves the GraspInClutter action with online (Alg. 2) or naive (Alg. 3) re-planning.</description>
  </class>
  <class name="grasp_in_clutter/state_estimator" type="gic::ros_bridge::StateEstimatorNodelet" base_class_type="nodelet::Nodelet">
    <description>Fuses OptiTrack rigid-body poses into /world_state.</description>
  </class>
  <class name="grasp_in_clutter/base_controller" type="gic::ros_bridge::BaseControllerNodelet" base_class_type="nodelet::Nodelet">
    <description>Maps gripper velocities to Ridgeback twists, with limits, a command timeout and an e-stop.</description>
  </class>
  <class name="grasp_in_clutter/arm_monitor" type="gic::ros_bridge::ArmMonitorNodelet" base_class_type="nodelet::Nodelet">
    <description>Presses the e-stop, with its reason, when the UR5 leaves its hold pose or its program stops.</description>
  </class>
  <class name="grasp_in_clutter/sim_world" type="gic::ros_bridge::SimWorldNodelet" base_class_type="nodelet::Nodelet">
    <description>The MuJoCo execution world standing in for the robot and the motion capture.</description>
  </class>
</library>
<!-- The real ones where robotiq_2f_gripper_control's messages are; else stand-ins
     that refuse to start, naming it (CMakeLists.txt). -->
<library path="lib/libgrasp_in_clutter_robotiq">
  <class name="grasp_in_clutter/robotiq_adapter" type="gic::ros_bridge::RobotiqAdapterNodelet" base_class_type="nodelet::Nodelet">
    <description>The stack's gripper topics (opening in metres) over the Robotiq 2F driver's registers.</description>
  </class>
  <class name="grasp_in_clutter/robotiq_emulator" type="gic::ros_bridge::RobotiqEmulatorNodelet" base_class_type="nodelet::Nodelet">
    <description>The Robotiq 2F driver's topics in front of the simulated gripper (emulated_drivers.launch).</description>
  </class>
</library>
</class_libraries>
