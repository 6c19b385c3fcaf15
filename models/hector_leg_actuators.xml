<!-- Leg motors, in the joint order of src/hector/robot/robot_interface.h: left leg
     [hip yaw, hip roll, thigh, knee, ankle], then the right leg. Torque = ctrl (gear 1). -->
<mujoco>
  <actuator>
    <motor name="left_hip_yaw" joint="left_hip_yaw" class="hector"/>
    <motor name="left_hip_roll" joint="left_hip_roll" class="hector"/>
    <motor name="left_thigh" joint="left_thigh" class="hector"/>
    <motor name="left_knee" joint="left_knee" class="hector_knee"/>
    <motor name="left_ankle" joint="left_ankle" class="hector"/>
    <motor name="right_hip_yaw" joint="right_hip_yaw" class="hector"/>
    <motor name="right_hip_roll" joint="right_hip_roll" class="hector"/>
    <motor name="right_thigh" joint="right_thigh" class="hector"/>
    <motor name="right_knee" joint="right_knee" class="hector_knee"/>
    <motor name="right_ankle" joint="right_ankle" class="hector"/>
  </actuator>
  <!-- peak joint speeds (rad/s) per leg joint, read by src/hector/sim/model_loader: QDD
       21.0 rad/s, knee (1.55 belt) 13.6 rad/s. MJCF itself has no velocity limit. -->
  <custom>
    <numeric name="hector_leg_velocity_limit" data="21.0 21.0 21.0 13.6 21.0"/>
  </custom>
</mujoco>
