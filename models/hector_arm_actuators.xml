<!-- Arm motors (humanoid form), after the leg motors: left arm [shoulder yaw, shoulder pitch,
     elbow], then the right arm. -->
<mujoco>
  <actuator>
    <motor name="left_shoulder_yaw" joint="left_shoulder_yaw" class="hector"/>
    <motor name="left_shoulder_pitch" joint="left_shoulder_pitch" class="hector"/>
    <motor name="left_elbow" joint="left_elbow" class="hector"/>
    <motor name="right_shoulder_yaw" joint="right_shoulder_yaw" class="hector"/>
    <motor name="right_shoulder_pitch" joint="right_shoulder_pitch" class="hector"/>
    <motor name="right_elbow" joint="right_elbow" class="hector"/>
  </actuator>
  <custom>
    <numeric name="hector_arm_velocity_limit" data="21.0 21.0 21.0"/>
  </custom>
</mujoco>
