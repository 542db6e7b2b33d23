<!-- The simulated stack: the MuJoCo execution world standing in for the UR5,
     the Ridgeback, the Robotiq and the OptiTrack, and the same state
     estimator, base controller and planner as on the real robot, all in one
     nodelet manager. Send a goal to /grasp_in_clutter (see README). -->
<launch>
  <arg name="scene" default="" doc="a scene file; empty: random paper scene 'seed'"/>
  <arg name="seed" default="0"/>
  <arg name="objects" default="15" doc="other objects in the random scene besides the target (the paper's 15)"/>
  <arg name="difficult" default="false" doc="the random scene's target at the back of the table behind a packed wall of the others"/>
  <arg name="planner_config" default="$(find grasp_in_clutter)/config/planner.yaml" doc="the planner's settings"/>
  <arg name="world_config" default="$(find grasp_in_clutter)/config/world.yaml" doc="the planning world's physics (the planner's and the estimator's)"/>
  <arg name="execution_world_config" default="" doc="the simulated world's own physics, an overlay on world_config of what differs (config/world_execution_unlike.yaml); empty: the planner's"/>
  <arg name="uncertainty" default="none" doc="none, low, medium, high, or beyond: xM (M times low), pMeN (planning noise M, Eq. 3 noise N times low), var-LEVEL (the figures read as variances; docs/study.md)"/>
  <arg name="rviz" default="false"/>
  <arg name="threads" default="0" doc="planner threads, 0 = one per core"/>
  <arg name="overlap" default="true" doc="OR re-plans while the action runs (issue 10); false: the paper's blocking Alg. 2"/>
  <arg name="overlap_lead" default="" doc="s before an action's end its overlapped re-plan starts (a longer one is late); empty: replan.overlap_lead of config/planner.yaml"/>
  <arg name="coast_limit" default="" doc="s a late plan may run past its action's end, the robot slowing down, before the command stream zeroes (a hung planner); empty: the planner's 2 s"/>
  <arg name="manager" default="grasp_in_clutter_manager"/>
  <arg name="manager_prefix" default="" doc="a launch-prefix for the manager, e.g. gdb -ex run --args"/>
  <arg name="realtime_priority" default="10" doc="the planner's command thread, and only it, runs SCHED_FIFO at this priority, so that the command stream does not pause on a busy machine (0: off; without the privilege: a warning, normal priority)"/>
  <arg name="use_sim_time" default="false" doc="the simulator publishes /clock"/>
  <arg name="speedup" default="1.0" doc="with use_sim_time: how many times faster than real time"/>
  <param name="/use_sim_time" value="$(arg use_sim_time)"/>

  <group>
    <param name="scene_file" value="$(arg scene)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="objects" value="$(arg objects)"/>
    <param name="difficult" value="$(arg difficult)"/>
    <param name="uncertainty" value="$(arg uncertainty)"/>

    <node pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen" launch-prefix="$(arg manager_prefix)">
    </node>

    <node pkg="nodelet" type="nodelet" name="sim_world" args="load grasp_in_clutter/sim_world $(arg manager)" output="screen">
      <rosparam command="load" file="$(find grasp_in_clutter)/config/robot.yaml"/>
      <param name="scene_file" value="$(arg scene)"/>
      <param name="seed" value="$(arg seed)"/>
      <param name="uncertainty" value="$(arg uncertainty)"/>
      <param name="speedup" value="$(arg speedup)"/>
      <param name="objects" value="$(arg objects)"/>
      <param name="difficult" value="$(arg difficult)"/>
      <param name="world_config" value="$(arg world_config)"/>
      <param name="execution_world_config" value="$(arg execution_world_config)"/>
    </node>

    <node pkg="nodelet" type="nodelet" name="state_estimator" args="load grasp_in_clutter/state_estimator $(arg manager)" output="screen">
      <rosparam command="load" file="$(find grasp_in_clutter)/config/robot.yaml"/>
      <rosparam command="load" file="$(find grasp_in_clutter)/config/mocap.yaml"/>
      <!-- The simulator speaks the stack's own convention: object centres in the table frame. -->
      <param name="table_body" value=""/>
      <param name="pivot" value="centre"/>
      <param name="scene_file" value="$(arg scene)"/>
      <param name="seed" value="$(arg seed)"/>
      <param name="uncertainty" value="$(arg uncertainty)"/>
      <param name="objects" value="$(arg objects)"/>
      <param name="difficult" value="$(arg difficult)"/>
      <param name="world_config" value="$(arg world_config)"/>
    </node>

    <node pkg="nodelet" type="nodelet" name="base_controller" args="load grasp_in_clutter/base_controller $(arg manager)" output="screen">
      <rosparam command="load" file="$(find grasp_in_clutter)/config/robot.yaml"/>
    </node>

    <node pkg="nodelet" type="nodelet" name="planner" args="load grasp_in_clutter/planner $(arg manager)" output="screen">
      <rosparam command="load" file="$(find grasp_in_clutter)/config/robot.yaml"/>
      <param name="scene_file" value="$(arg scene)"/>
      <param name="seed" value="$(arg seed)"/>
      <param name="uncertainty" value="$(arg uncertainty)"/>
      <param name="objects" value="$(arg objects)"/>
      <param name="difficult" value="$(arg difficult)"/>
      <param name="world_config" value="$(arg world_config)"/>
      <param name="planner_config" value="$(arg planner_config)"/>
      <param name="threads" value="$(arg threads)"/>
      <param name="overlap" value="$(arg overlap)"/>
      <param name="overlap_lead" value="$(arg overlap_lead)" if="$(eval overlap_lead != '')"/>
      <param name="coast_limit" value="$(arg coast_limit)" if="$(eval coast_limit != '')"/>
      <param name="realtime_priority" value="$(arg realtime_priority)"/>
    </node>
  </group>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find grasp_in_clutter)/config/grasp_in_clutter.rviz"/>
</launch>
