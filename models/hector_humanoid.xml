<!-- HECTOR humanoid (SPEC section 3): floating trunk, two 5-DoF legs with line feet, two
     3-DoF arms; 16.0 kg. Open with `mujoco-simulate models/hector_humanoid.xml`. -->
<mujoco model="hector_humanoid">
  <include file="hector_common.xml"/>
  <include file="scene.xml"/>

  <worldbody>
    <body name="trunk" pos="0 0 0.68" childclass="hector">
      <include file="hector_legs.xml"/>
      <include file="hector_arms.xml"/>
    </body>
  </worldbody>

  <include file="hector_leg_actuators.xml"/>
  <include file="hector_arm_actuators.xml"/>

  <!-- stand: nominal stance (knee -1.25 rad, sole level, whole-robot CoM over the ankle
       projections, trunk origin 0.594 m and CoM 0.468 m above the soles).
       crouch: stand-up start, both feet flat on the ground (knee -2.4 rad). -->
  <keyframe>
    <key name="stand" qpos="0 0 0.5937 1 0 0 0 0 0 0.6278 -1.25 0.6222 0 0 0.6278 -1.25 0.6222 0 0 -0.5 0 0 -0.5"/>
    <key name="crouch" qpos="0 0 0.3960 1 0 0 0 0 0 1.2607 -2.4 1.1393 0 0 1.2607 -2.4 1.1393 0 0 -0.5 0 0 -0.5"/>
  </keyframe>
</mujoco>
