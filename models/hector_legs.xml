<!-- HECTOR trunk and legs: the part shared by hector_humanoid.xml and hector_biped.xml.
     Included inside <body name="trunk"> of both (MJCF <include> pastes the children of this
     <mujoco> element in place). Frames: x forward, y left, z up; left leg at +y, the right leg
     mirrors every y offset. Angles in radians.

     Kinematics (facts/hector_model.md, authors' URDF): hip yaw (z) at (0, +-0.047, -0.1265)
     from the trunk origin; hip roll (x) at (0.0465, +-0.015, -0.0705) from hip yaw; thigh / hip
     pitch (y) at (-0.06, +-0.018, 0) from hip roll; knee (y) 0.22 m below the thigh joint;
     ankle (y) 0.22 m below the knee. All joint angles zero = leg straight down, sole level.
     Positive pitch turns -z towards -x, so with the knee range -160..-15 deg the knee points
     backwards (as on the real robot); the nominal stance has thigh > 0, knee < 0, ankle =
     -(thigh + knee).

     Line foot: the sole is 0.04 m below the ankle axis. The contact geom of each foot is a
     capsule of radius 0.01 m whose segment runs along x from the heel (x = -0.05) to the toe
     (x = +0.09), 0.01 m above the sole. Against a plane MuJoCo makes one contact at each end
     of the capsule segment, so the foot touches the ground at exactly two points, toe and heel,
     on a line under the ankle: it carries pitch and yaw moments (through the two points) but
     essentially no roll moment (its width in y is the capsule's 0.02 m diameter and the two
     contacts lie on its axis). Site "<side>_foot" is the ankle projection on the sole (the
     contact point of SPEC section 4). The box "<side>_foot_visual" is for looks only (no
     collision).

     Mass: released link masses (trunk 5.7 kg, hip yaw 0.224, hip roll 0.095, thigh 0.642,
     calf 0.303, foot 0.214 kg, four 0.65 kg motor housings per leg at the hip and upper thigh)
     with link CoMs from the URDF, except: the link CoMs of thigh, calf and foot are put on the
     joint line (released: about 0.02 m outboard), the knee and ankle motor housings sit inboard
     on the upper thigh and the hip roll motor just behind the roll joint. Those moves keep the
     kinematics and masses but bring the whole-robot yaw inertia to Table 1 (Izz 0.069; with
     the released placement it is about 0.12). The trunk carries 1.544 kg more than the
     released 5.7 kg (battery, computer, camera; CoM 0.015 m above the trunk origin) so that
     the humanoid totals 16.0 kg. Link inertias are plausible for their geometry (no principal
     moment above 1.5x that of a uniform box of the body's bounding box at its mass); the
     released thigh and calf inertias exceed that bound (they look like inertias about the
     joint, not the CoM) and were replaced. The motor housings are separate welded bodies (no joint) so each keeps its own
     geometry; the controller's model (src/hector/model) merges them into their link.

     Joint ranges: hip yaw +-30 deg, hip roll +-30 deg (URDF; the MATLAB model's +-18 deg is
     left to the controller), thigh -1.6..2.6 rad ("wide"), knee -160..-15 deg, ankle +-75 deg.
     Robot geoms do not collide with each other (class "hector", hector_common.xml). -->
<mujoco>
      <freejoint name="root"/>
      <inertial mass="7.244" pos="0 0 0.015" diaginertia="0.052 0.042 0.013"/>
      <geom name="trunk_box" type="box" size="0.0625 0.095 0.124" material="hector_trunk"/>
      <geom name="trunk_head" type="box" pos="0 0 0.149" size="0.03 0.03 0.025" material="hector_dark"/>
      <site name="imu" pos="0 0 0" size="0.01"/>
      <body name="left_hip_yaw" pos="0 0.047 -0.1265">
        <joint name="left_hip_yaw" axis="0 0 1" range="-0.5236 0.5236"/>
        <inertial mass="0.224" pos="0.0251 -0.0023 -0.0247" diaginertia="9e-05 1.1e-04 6e-05"/>
        <geom name="left_hip_yaw_bracket" type="box" pos="0.025 0.005 -0.035" size="0.03 0.02 0.04"/>
        <!-- hip roll motor housing (0.65 kg), coaxial with the hip roll axis, in front of it -->
        <body name="left_hip_roll_motor" pos="0.03 0.015 -0.0705">
          <inertial mass="0.65" pos="0 0 0" diaginertia="6.58e-04 4.39e-04 4.39e-04"/>
          <geom name="left_hip_roll_motor" type="cylinder" size="0.045 0.02" zaxis="1 0 0" material="hector_motor"/>
        </body>
        <body name="left_hip_roll" pos="0.0465 0.015 -0.0705">
          <joint name="left_hip_roll" axis="1 0 0" range="-0.5236 0.5236"/>
          <inertial mass="0.095" pos="-0.03 0 0" diaginertia="2.6e-05 5.6e-05 5.0e-05"/>
          <geom name="left_hip_roll_bracket" type="box" pos="-0.03 0 0" size="0.04 0.02 0.025"/>
          <!-- thigh (hip pitch) motor housing (0.65 kg), axis y, inboard of the thigh joint -->
          <body name="left_thigh_motor" pos="-0.06 -0.015 0">
            <inertial mass="0.65" pos="0 0 0" diaginertia="4.39e-04 6.58e-04 4.39e-04"/>
            <geom name="left_thigh_motor" type="cylinder" size="0.045 0.02" zaxis="0 1 0" material="hector_motor"/>
          </body>
          <body name="left_thigh" pos="-0.06 0.018 0">
            <joint name="left_thigh" axis="0 1 0" range="-1.6 2.6"/>
            <inertial mass="0.642" pos="-0.0001 0 -0.0811" diaginertia="0.0021 0.0022 0.00018"/>
            <geom name="left_thigh" type="box" pos="0 0 -0.11" size="0.025 0.02 0.11"/>
            <!-- knee motor housing (0.65 kg), coaxial with the hip pitch axis; drives the knee
                 through the 1.55 belt -->
            <body name="left_knee_motor" pos="0 -0.0225 -0.03">
              <inertial mass="0.65" pos="0 0 0" diaginertia="4.39e-04 6.58e-04 4.39e-04"/>
              <geom name="left_knee_motor" type="cylinder" size="0.045 0.02" zaxis="0 1 0" material="hector_motor"/>
            </body>
            <!-- ankle motor housing (0.65 kg) on the upper thigh; drives the ankle through the
                 1:1 parallelogram linkage -->
            <body name="left_ankle_motor" pos="0 -0.0225 -0.12">
              <inertial mass="0.65" pos="0 0 0" diaginertia="4.39e-04 6.58e-04 4.39e-04"/>
              <geom name="left_ankle_motor" type="cylinder" size="0.045 0.02" zaxis="0 1 0" material="hector_motor"/>
            </body>
            <body name="left_calf" pos="0 0 -0.22">
              <joint name="left_knee" class="hector_knee" axis="0 1 0" range="-2.7925 -0.2618"/>
              <inertial mass="0.303" pos="0 0 -0.1141" diaginertia="0.0012 0.0012 3.4e-05"/>
              <geom name="left_calf" type="capsule" fromto="0 0 -0.01 0 0 -0.2" size="0.015"/>
              <body name="left_foot" pos="0 0 -0.22">
                <joint name="left_ankle" axis="0 1 0" range="-1.309 1.309"/>
                <inertial mass="0.214" pos="0.0106 0 -0.0171" diaginertia="4.5e-05 2.9e-04 2.5e-04"/>
                <!-- line contact: see the comment at the top of this file -->
                <geom name="left_foot" class="hector_foot" type="capsule" fromto="-0.05 0 -0.03 0.09 0 -0.03" size="0.01"/>
                <geom name="left_foot_visual" class="hector_visual" type="box" pos="0.02 0 -0.0125" size="0.075 0.015 0.0125"/>
                <site name="left_foot" pos="0 0 -0.04"/>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="right_hip_yaw" pos="0 -0.047 -0.1265">
        <joint name="right_hip_yaw" axis="0 0 1" range="-0.5236 0.5236"/>
        <inertial mass="0.224" pos="0.0251 0.0023 -0.0247" diaginertia="9e-05 1.1e-04 6e-05"/>
        <geom name="right_hip_yaw_bracket" type="box" pos="0.025 -0.005 -0.035" size="0.03 0.02 0.04"/>
        <!-- hip roll motor housing (0.65 kg), coaxial with the hip roll axis, in front of it -->
        <body name="right_hip_roll_motor" pos="0.03 -0.015 -0.0705">
          <inertial mass="0.65" pos="0 0 0" diaginertia="6.58e-04 4.39e-04 4.39e-04"/>
          <geom name="right_hip_roll_motor" type="cylinder" size="0.045 0.02" zaxis="1 0 0" material="hector_motor"/>
        </body>
        <body name="right_hip_roll" pos="0.0465 -0.015 -0.0705">
          <joint name="right_hip_roll" axis="1 0 0" range="-0.5236 0.5236"/>
          <inertial mass="0.095" pos="-0.03 0 0" diaginertia="2.6e-05 5.6e-05 5.0e-05"/>
          <geom name="right_hip_roll_bracket" type="box" pos="-0.03 0 0" size="0.04 0.02 0.025"/>
          <!-- thigh (hip pitch) motor housing (0.65 kg), axis y, inboard of the thigh joint -->
          <body name="right_thigh_motor" pos="-0.06 0.015 0">
            <inertial mass="0.65" pos="0 0 0" diaginertia="4.39e-04 6.58e-04 4.39e-04"/>
            <geom name="right_thigh_motor" type="cylinder" size="0.045 0.02" zaxis="0 1 0" material="hector_motor"/>
          </body>
          <body name="right_thigh" pos="-0.06 -0.018 0">
            <joint name="right_thigh" axis="0 1 0" range="-1.6 2.6"/>
            <inertial mass="0.642" pos="-0.0001 -0 -0.0811" diaginertia="0.0021 0.0022 0.00018"/>
            <geom name="right_thigh" type="box" pos="0 -0 -0.11" size="0.025 0.02 0.11"/>
            <!-- knee motor housing (0.65 kg), coaxial with the hip pitch axis; drives the knee
                 through the 1.55 belt -->
            <body name="right_knee_motor" pos="0 0.0225 -0.03">
              <inertial mass="0.65" pos="0 0 0" diaginertia="4.39e-04 6.58e-04 4.39e-04"/>
              <geom name="right_knee_motor" type="cylinder" size="0.045 0.02" zaxis="0 1 0" material="hector_motor"/>
            </body>
            <!-- ankle motor housing (0.65 kg) on the upper thigh; drives the ankle through the
                 1:1 parallelogram linkage -->
            <body name="right_ankle_motor" pos="0 0.0225 -0.12">
              <inertial mass="0.65" pos="0 0 0" diaginertia="4.39e-04 6.58e-04 4.39e-04"/>
              <geom name="right_ankle_motor" type="cylinder" size="0.045 0.02" zaxis="0 1 0" material="hector_motor"/>
            </body>
            <body name="right_calf" pos="0 0 -0.22">
              <joint name="right_knee" class="hector_knee" axis="0 1 0" range="-2.7925 -0.2618"/>
              <inertial mass="0.303" pos="0 -0 -0.1141" diaginertia="0.0012 0.0012 3.4e-05"/>
              <geom name="right_calf" type="capsule" fromto="0 -0 -0.01 0 -0 -0.2" size="0.015"/>
              <body name="right_foot" pos="0 0 -0.22">
                <joint name="right_ankle" axis="0 1 0" range="-1.309 1.309"/>
                <inertial mass="0.214" pos="0.0106 -0 -0.0171" diaginertia="4.5e-05 2.9e-04 2.5e-04"/>
                <!-- line contact: see the comment at the top of this file -->
                <geom name="right_foot" class="hector_foot" type="capsule" fromto="-0.05 -0 -0.03 0.09 -0 -0.03" size="0.01"/>
                <geom name="right_foot_visual" class="hector_visual" type="box" pos="0.02 -0 -0.0125" size="0.075 0.015 0.0125"/>
                <site name="right_foot" pos="0 -0 -0.04"/>
              </body>
            </body>
          </body>
        </body>
      </body>
</mujoco>
