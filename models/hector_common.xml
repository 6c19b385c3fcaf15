<!-- Compiler, physics options, default classes and materials shared by the HECTOR models.
     Robot geoms have contype 1 / conaffinity 0: they collide with the floor and with terrain
     (MuJoCo's default contype = conaffinity = 1) but never with each other. -->
<mujoco>
  <compiler angle="radian" inertiafromgeom="false"/>
  <!-- 1 kHz control: two physics steps per tick; implicit-in-velocity integration keeps the
       joint damping and armature stable. Elliptic friction cones with impratio 10: with the
       default pyramidal cone and impratio 1 the soft friction constraint lets a stance foot
       creep (0.5 cm in 1 s under a 5 N tangential load at 79 N normal, far inside the friction
       cone), which is a solver artefact, not slip; impratio 10 makes friction 10x stiffer
       than the normal direction, as MuJoCo recommends for robots that must not slide. -->
  <option timestep="0.0005" integrator="implicit" gravity="0 0 -9.81" cone="elliptic" impratio="10"/>

  <default>
    <default class="hector">
      <!-- every joint is the same QDD actuator (gear 9.1): reflected rotor inertia as armature -->
      <joint type="hinge" limited="true" damping="0.1" armature="0.01"/>
      <geom contype="1" conaffinity="0" condim="3" friction="1.0 0.005 0.0001"
            material="hector_link"/>
      <site size="0.01" rgba="1 0.2 0.2 1" group="4"/>
      <!-- SPEC section 3: peak torque 33.5 N m; MuJoCo 2.2.2 has no actuatorfrcrange, so the
           torque limit is ctrlrange with gear 1 -->
      <motor gear="1" ctrllimited="true" ctrlrange="-33.5 33.5"/>
      <default class="hector_knee">
        <!-- knee: QDD + 1.55 belt, 51.9 N m, 13.6 rad/s -->
        <joint armature="0.025"/>
        <motor ctrlrange="-51.9 51.9"/>
      </default>
      <default class="hector_foot">
        <geom condim="3" friction="1.0 0.005 0.0001" material="hector_foot"/>
      </default>
      <default class="hector_visual">
        <geom contype="0" conaffinity="0" material="hector_foot"/>
      </default>
    </default>
  </default>

  <asset>
    <material name="hector_trunk" rgba="0.85 0.85 0.88 1" specular="0.3" shininess="0.3"/>
    <material name="hector_link" rgba="0.95 0.55 0.15 1" specular="0.3" shininess="0.3"/>
    <material name="hector_motor" rgba="0.2 0.2 0.22 1" specular="0.5" shininess="0.5"/>
    <material name="hector_foot" rgba="0.15 0.15 0.15 1"/>
    <material name="hector_dark" rgba="0.1 0.1 0.12 1"/>
  </asset>
</mujoco>
