<!-- HECTOR arms (humanoid form only), included inside <body name="trunk"> after the legs.
     Per arm: shoulder yaw (z) at (0, +-0.047, 0.1725) from the trunk origin, shoulder pitch
     (y) 0.0723 m further out in y, elbow pitch (y) 0.20 m below the shoulder pitch axis, hand
     (site "<side>_hand") 0.20 m below the elbow. All angles zero = arm hanging straight down;
     negative pitch swings the arm / forearm forward. The arms are light (the released arms
     total about 0.5 kg): shoulder link 0.10, upper arm 0.12, forearm with hand 0.08 kg. -->
<mujoco>
      <body name="left_shoulder" pos="0 0.047 0.1725">
        <joint name="left_shoulder_yaw" axis="0 0 1" range="-1.5708 1.5708"/>
        <inertial mass="0.1" pos="0 0.036 0" diaginertia="7.5e-05 2.5e-05 7.5e-05"/>
        <geom name="left_shoulder" type="capsule" fromto="0 0 0 0 0.0723 0" size="0.02"/>
        <geom name="left_shoulder_post" type="capsule" fromto="0 0 -0.04 0 0 0" size="0.015"/>
        <body name="left_upper_arm" pos="0 0.0723 0">
          <joint name="left_shoulder_pitch" axis="0 1 0" range="-3.1416 1.5708"/>
          <inertial mass="0.12" pos="0 0 -0.1" diaginertia="4.2e-04 4.2e-04 1.9e-05"/>
          <geom name="left_upper_arm" type="capsule" fromto="0 0 0 0 0 -0.2" size="0.018"/>
          <body name="left_forearm" pos="0 0 -0.2">
            <joint name="left_elbow" axis="0 1 0" range="-2.618 0"/>
            <inertial mass="0.08" pos="0 0 -0.11" diaginertia="3.0e-04 3.0e-04 1.0e-05"/>
            <geom name="left_forearm" type="capsule" fromto="0 0 -0.01 0 0 -0.18" size="0.015"/>
            <geom name="left_forearm_hand" type="sphere" pos="0 0 -0.2" size="0.025"/>
            <site name="left_hand" pos="0 0 -0.2"/>
          </body>
        </body>
      </body>
      <body name="right_shoulder" pos="0 -0.047 0.1725">
        <joint name="right_shoulder_yaw" axis="0 0 1" range="-1.5708 1.5708"/>
        <inertial mass="0.1" pos="0 -0.036 0" diaginertia="7.5e-05 2.5e-05 7.5e-05"/>
        <geom name="right_shoulder" type="capsule" fromto="0 0 0 0 -0.0723 0" size="0.02"/>
        <geom name="right_shoulder_post" type="capsule" fromto="0 0 -0.04 0 0 0" size="0.015"/>
        <body name="right_upper_arm" pos="0 -0.0723 0">
          <joint name="right_shoulder_pitch" axis="0 1 0" range="-3.1416 1.5708"/>
          <inertial mass="0.12" pos="0 0 -0.1" diaginertia="4.2e-04 4.2e-04 1.9e-05"/>
          <geom name="right_upper_arm" type="capsule" fromto="0 0 0 0 0 -0.2" size="0.018"/>
          <body name="right_forearm" pos="0 0 -0.2">
            <joint name="right_elbow" axis="0 1 0" range="-2.618 0"/>
            <inertial mass="0.08" pos="0 0 -0.11" diaginertia="3.0e-04 3.0e-04 1.0e-05"/>
            <geom name="right_forearm" type="capsule" fromto="0 0 -0.01 0 0 -0.18" size="0.015"/>
            <geom name="right_forearm_hand" type="sphere" pos="0 0 -0.2" size="0.025"/>
            <site name="right_hand" pos="0 0 -0.2"/>
          </body>
        </body>
      </body>
</mujoco>
