<!-- HECTOR biped form (SPEC section 3): the humanoid without arms and arm motors. -->
<mujoco model="hector_biped">
  <include file="hector_common.xml"/>
  <include file="scene.xml"/>

  <worldbody>
    <body name="trunk" pos="0 0 0.68" childclass="hector">
      <include file="hector_legs.xml"/>
    </body>
  </worldbody>

  <include file="hector_leg_actuators.xml"/>

  <!-- stand: nominal stance (knee -1.25 rad, sole level, whole-robot CoM over the ankle
       projections, trunk origin 0.594 m and CoM 0.461 m above the soles).
       crouch: stand-up start, both feet flat on the ground (knee -2.4 rad). -->
  <keyframe>
    <key name="stand" qpos="0 0 0.5937 1 0 0 0 0 0 0.6312 -1.25 0.6188 0 0 0.6312 -1.25 0.6188"/>
    <key name="crouch" qpos="0 0 0.3959 1 0 0 0 0 0 1.2708 -2.4 1.1292 0 0 1.2708 -2.4 1.1292"/>
  </keyframe>
</mujoco>
