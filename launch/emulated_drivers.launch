<!-- The real drivers' interfaces, emulated over the MuJoCo execution world,
     so that robot.launch runs unchanged without the robot: mocap_optitrack's
     (mocap:=optitrack) or vrpn_client_ros's (mocap:=vrpn) pose topics in
     their `world` frame, with the table standing somewhere in it and pivots
     off the object centres (config/emulated_drivers.yaml); the Robotiq 2F
     driver's Robotiq2FGripperRobotOutput/Input as its RTU node loops (the
     latest command only, once a loop of about 0.46 s); the
     UR driver's /joint_states and robot_program_running; the Ridgeback's
     /cmd_vel (a body twist at base_link) and e-stop; and
     /sim_world/ground_truth as in sim.launch. The mocap driver broadcasts
     its own tf, world -> each rigid body, as its sample launch does
     (mocap_tf:=false turns it off).

     roslaunch grasp_in_clutter emulated_drivers.launch seed:=3 uncertainty:=low
     rosrun grasp_in_clutter make_scene seed 3 level low out scene.yaml
     roslaunch grasp_in_clutter robot.launch scene:=scene.yaml

     Faults, injected: arm drift (rostopic pub /emulator/arm_drift
     std_msgs/Float64 0.05), the UR program stopped (/emulator/program_running
     false), a gripper fault (/emulator/robotiq_fault std_msgs/UInt8 14), and
     at start-up an object lying down (lying_down:=target), Motive
     streaming Z-up through mocap_optitrack's swap (motive_up_axis:=z), or
     the Robotiq driver losing its first commands (robotiq_lose_first_outputs:=2),
     or the gripper starting active, in a fault or never activating
     (robotiq_startup:=active|fault|never_activates). -->
<launch>
  <arg name="seed" default="0" doc="the random paper scene the world holds"/>
  <arg name="objects" default="15" doc="other objects in the random scene besides the target"/>
  <arg name="difficult" default="false" doc="the random scene's target behind a packed wall of the others (sim.launch)"/>
  <arg name="scene" default="" doc="a scene file instead of the random scene 'seed'"/>
  <arg name="uncertainty" default="none" doc="none, low, medium, high, xM, pMeN or var-LEVEL (sim.launch): how far the world is from the planning scene"/>
  <arg name="mocap" default="optitrack" doc="optitrack (mocap_optitrack) or vrpn (vrpn_client_ros)"/>
  <arg name="mocap_tf" default="true" doc="the mocap driver's own tf, world -> each rigid body's name (vrpn_client_ros's sample.launch broadcast_tf; mocap_optitrack's tf and child_frame_id)"/>
  <arg name="lying_down" default="" doc="fault: a body reported lying on its side"/>
  <arg name="motive_up_axis" default="y" doc="fault z: Motive streams Z-up and mocap_optitrack swaps y and z anyway"/>
  <arg name="robot_config" default="$(find grasp_in_clutter)/config/robot.yaml"/>
  <arg name="emulator_config" default="$(find grasp_in_clutter)/config/emulated_drivers.yaml"/>
  <arg name="robotiq_lose_first_outputs" default="0" doc="fault: the Robotiq driver drops this many commands first (not yet subscribed)"/>
  <arg name="robotiq_startup" default="reset" doc="the gripper at start-up: reset (just powered on), active, fault (gFLT robotiq_startup_fault), never_activates"/>
  <arg name="robotiq_startup_fault" default="13" doc="with robotiq_startup:=fault: gFLT (13 = 0x0D, an obstructed activation; 15 = 0x0F, an automatic release)"/>

  <node pkg="nodelet" type="nodelet" name="emulator_manager" args="manager" output="screen"/>

  <node pkg="nodelet" type="nodelet" name="sim_world" args="load grasp_in_clutter/sim_world emulator_manager" output="screen">
    <rosparam command="load" file="$(arg robot_config)"/>
    <rosparam command="load" file="$(arg emulator_config)"/>
    <param name="scene_file" value="$(arg scene)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="objects" value="$(arg objects)"/>
    <param name="difficult" value="$(arg difficult)"/>
    <param name="uncertainty" value="$(arg uncertainty)"/>
    <param name="mocap_topic" value="mocap_node/{body}/pose" if="$(eval mocap == 'optitrack')"/>
    <param name="mocap_topic" value="vrpn_client_node/{body}/pose" if="$(eval mocap == 'vrpn')"/>
    <param name="mocap_tf" value="$(arg mocap_tf)"/>
    <param name="lying_down" value="$(arg lying_down)"/>
    <param name="motive_up_axis" value="$(arg motive_up_axis)"/>
    <!-- The simulated gripper sits behind the emulated Robotiq driver. -->
    <remap from="gripper/command" to="emulator/gripper/command"/>
    <remap from="gripper/opening" to="emulator/gripper/opening"/>
  </node>

  <node pkg="nodelet" type="nodelet" name="robotiq_driver" args="load grasp_in_clutter/robotiq_emulator emulator_manager" output="screen">
    <rosparam command="load" file="$(arg robot_config)"/>
    <rosparam command="load" file="$(arg emulator_config)"/>
    <param name="lose_first_outputs" value="$(arg robotiq_lose_first_outputs)"/>
    <param name="robotiq/startup" value="$(arg robotiq_startup)"/>
    <param name="robotiq/startup_fault" value="$(arg robotiq_startup_fault)"/>
  </node>
</launch>
