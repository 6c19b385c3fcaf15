<!-- Scene shared by the HECTOR models: checker floor (geom "floor"), light, skybox.
     Physics of the robot lives in hector_*.xml; terrain pieces live in terrain/. -->
<mujoco>
  <visual>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.6 0.6 0.6" specular="0.1 0.1 0.1"/>
    <rgba haze="0.15 0.25 0.35 1"/>
    <quality shadowsize="4096"/>
    <global azimuth="140" elevation="-20" offwidth="1280" offheight="720"/>
    <map znear="0.01"/>
  </visual>

  <asset>
    <texture name="skybox" type="skybox" builtin="gradient" rgb1="0.3 0.5 0.7" rgb2="0 0 0"
             width="512" height="3072"/>
    <texture name="floor_checker" type="2d" builtin="checker" rgb1="0.2 0.3 0.4"
             rgb2="0.1 0.2 0.3" mark="edge" markrgb="0.8 0.8 0.8" width="300" height="300"/>
    <material name="floor_checker" texture="floor_checker" texuniform="true" texrepeat="5 5"
              reflectance="0.2"/>
  </asset>

  <worldbody>
    <light name="sun" pos="0 0 4" dir="0 0 -1" directional="true" diffuse="0.6 0.6 0.6"
           castshadow="true"/>
    <light name="spot" pos="1.5 -1.5 3" dir="-0.4 0.4 -1" diffuse="0.3 0.3 0.3"
           castshadow="false"/>
    <!-- friction is the max of the two geoms in contact: lowering ground friction for a
         scenario means lowering the foot friction as well (class "hector_foot"). -->
    <geom name="floor" type="plane" size="50 50 0.05" material="floor_checker"
          friction="1.0 0.005 0.0001" condim="3"/>
  </worldbody>
</mujoco>
