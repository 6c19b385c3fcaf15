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
       projections, trunk origin 0.592 m and CoM about 0.461 m above the soles). Hip roll
       +-0.05 rad puts the feet 2 cm outside the hips (foot lines at y = +-0.100 m, 0.20 m
       apart instead of 0.16 m): a sustained 20 N lateral push at the trunk needs the centre of
       pressure 7.3 cm from the CoM, which hip-width line feet (8.1 cm) cannot give with any
       margin (wider would raise the composite Izz past Table 1 + 20 %). The line foot rolls
       about its own axis, so it still lies flat on its line.
       crouch: stand-up start, both feet flat on the ground (knee -2.4 rad), feet at the same
       lateral place as in the stance (hip roll +-0.1 rad). -->
  <keyframe>
    <key name="stand" qpos="0 0 0.5923 1 0 0 0 0 0.05 0.6312 -1.25 0.6188 0 -0.05 0.6312 -1.25 0.6188"/>
    <key name="crouch" qpos="0 0 0.39315 1 0 0 0 0 0.1 1.2708 -2.4 1.1292 0 -0.1 1.2708 -2.4 1.1292"/>
  </keyframe>
</mujoco>
