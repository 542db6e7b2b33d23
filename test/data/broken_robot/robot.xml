<mujoco model="broken">
  <worldbody>
    <body name="gripper">
      <joint name="robot_x" type="slide" axis="1 0 0"/>
      <geom type="box" size="0.01 0.08"/>
    </body>
  </worldbody>
</mujoco>
