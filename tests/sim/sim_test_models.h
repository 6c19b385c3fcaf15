// Small inline MJCF for the sim tests (STYLE.md section 9): a 13 kg biped with the HECTOR
// joint, actuator, site and foot geom names, line feet (capsules), the peak joint speeds and a
// "stand" keyframe: what sim::BuildRobotModel needs.
#pragma once

#include <string>

namespace hector::sim::test {

/// Robot only (trunk, legs, actuators, keyframes), for scenes built around it.
inline std::string TestBipedRobotXml(bool with_floor) {
  std::string leg;
  for (const char* side : {"left", "right"}) {
    const std::string s = side;
    const std::string y = s == "left" ? "0.1" : "-0.1";
    leg += R"(
      <body name=")" + s + R"(_hip_yaw" pos="0 )" + y + R"( -0.1">
        <joint name=")" + s + R"(_hip_yaw" axis="0 0 1" range="-0.5 0.5"/>
        <geom type="sphere" size="0.03" mass="0.5"/>
        <body name=")" + s + R"(_hip_roll">
          <joint name=")" + s + R"(_hip_roll" axis="1 0 0" range="-0.5 0.5"/>
          <geom type="sphere" size="0.03" mass="0.5"/>
          <body name=")" + s + R"(_thigh">
            <joint name=")" + s + R"(_thigh" axis="0 1 0" range="-1.5 1.5"/>
            <geom type="capsule" fromto="0 0 0 0 0 -0.22" size="0.02" mass="0.5"/>
            <body name=")" + s + R"(_knee" pos="0 0 -0.22">
              <joint name=")" + s + R"(_knee" axis="0 1 0" range="-2.6 -0.1"/>
              <geom type="capsule" fromto="0 0 0 0 0 -0.22" size="0.02" mass="0.5"/>
              <body name=")" + s + R"(_ankle" pos="0 0 -0.22">
                <joint name=")" + s + R"(_ankle" axis="0 1 0" range="-1.5 1.5"/>
                <geom name=")" + s + R"(_foot" type="capsule" fromto="-0.05 0 -0.03 0.09 0 -0.03" size="0.01"
                      mass="0.5" contype="1" conaffinity="0"/>
                <site name=")" + s + R"(_foot" pos="0 0 -0.04"/>
              </body>
            </body>
          </body>
        </body>
      </body>)";
  }
  std::string actuators;
  for (const char* side : {"left", "right"}) {
    for (const char* j : {"hip_yaw", "hip_roll", "thigh", "knee", "ankle"}) {
      const std::string name = std::string(side) + "_" + j;
      const std::string range = std::string(j) == "knee" ? "-51.9 51.9" : "-33.5 33.5";
      actuators += "    <motor name=\"" + name + "\" joint=\"" + name +
                   "\" gear=\"1\" ctrllimited=\"true\" ctrlrange=\"" + range + "\"/>\n";
    }
  }
  const std::string floor =
      with_floor ? R"(<geom name="floor" type="plane" size="20 20 0.1" conaffinity="1"/>)" : "";
  return R"(<mujoco model="test_biped">
  <compiler angle="radian"/>
  <option timestep="0.0005" integrator="implicit"/>
  <default>
    <joint damping="0.1" armature="0.01" limited="true"/>
    <geom contype="1" conaffinity="0" condim="3" friction="1 0.005 0.0001"/>
  </default>
  <worldbody>
    )" + floor + R"(
    <body name="trunk" pos="0 0 0.6">
      <freejoint name="root"/>
      <geom name="trunk_box" type="box" size="0.06 0.1 0.12" pos="0 0 0.05" mass="8"/>
      <site name="imu" pos="0 0 0"/>)" + leg + R"(
    </body>
  </worldbody>
  <actuator>
)" + actuators + R"(  </actuator>
  <custom>
    <numeric name="hector_leg_velocity_limit" data="21.0 21.0 21.0 13.6 21.0"/>
  </custom>
  <keyframe>
    <key name="stand" qpos="0 0 0.5262 1 0 0 0  0 0 0.5 -1 0.5  0 0 0.5 -1 0.5"/>
    <key name="crouch" qpos="0 0 0.3777 1 0 0 0  0 0 1 -2 1  0 0 1 -2 1"/>
  </keyframe>
</mujoco>
)";
}

}  // namespace hector::sim::test
