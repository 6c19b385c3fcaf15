// Checks the MJCF models and the RobotModel built from them against SPEC section 3 and
// facts/hector_model.md: masses, composite inertia vs Table 1, plausible link inertias,
// link lengths, foot lengths, joint ranges, torque limits, armature.
#include "hector/model/robot_model.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>

#include "hector/model/kinematics.h"
#include "hector/model/srbd_params.h"
#include "hector/robot/robot_interface.h"
#include "model/model_test_util.h"

namespace hector::model {
namespace {

using test::LoadedModel;

constexpr double kDeg = M_PI / 180.0;

TEST(RobotModelTest, HumanoidMassIsSixteenKilograms) {
  LoadedModel h(true);
  EXPECT_TRUE(h.robot.has_arms);
  EXPECT_EQ(h.robot.num_joints(), 16);
  EXPECT_NEAR(h.robot.total_mass, 16.0, 1e-9);
  double mj_mass = 0.0;
  for (int b = 1; b < h.mj->nbody; ++b) mj_mass += h.mj->body_mass[b];
  EXPECT_NEAR(mj_mass, 16.0, 1e-9);
}

TEST(RobotModelTest, BipedIsHumanoidWithoutArms) {
  LoadedModel h(true);
  LoadedModel b(false);
  EXPECT_FALSE(b.robot.has_arms);
  EXPECT_EQ(b.robot.num_joints(), 10);
  double arms = 0.0;
  for (const ArmChain& arm : h.robot.arms)
    for (const ChainLink& link : arm.links) arms += link.inertia.mass;
  EXPECT_NEAR(b.robot.total_mass, h.robot.total_mass - arms, 1e-9);
  EXPECT_EQ(b.mj->nu, 10);
  EXPECT_EQ(h.mj->nu, 16);
  std::cout << "[model] humanoid mass " << h.robot.total_mass << " kg, biped mass "
            << b.robot.total_mass << " kg, arms " << arms << " kg\n";
}

TEST(RobotModelTest, CompositeInertiaWithinTwentyPercentOfTable1) {
  const Vec3 table1(0.541, 0.520, 0.069);
  for (bool humanoid : {true, false}) {
    LoadedModel m(humanoid);
    const Mat3& I = m.robot.composite_inertia_B;
    const SrbdParameters srbd = ComputeSrbdParameters(m.robot);
    std::cout << "[model] " << m.robot.name << ": whole robot about CoM at stance (B) Ixx "
              << I(0, 0) << " Iyy " << I(1, 1) << " Izz " << I(2, 2) << " Ixz " << I(0, 2)
              << "; SRBD-only (trunk+shoulders+hips+thighs, " << srbd.srbd_only.mass
              << " kg) Ixx " << srbd.srbd_only.inertia_B(0, 0) << " Iyy "
              << srbd.srbd_only.inertia_B(1, 1) << " Izz " << srbd.srbd_only.inertia_B(2, 2)
              << "; trunk origin " << m.robot.nominal_trunk_height << " m, CoM "
              << m.robot.nominal_com_height << " m above the soles\n";
    if (!humanoid) continue;  // Table 1 is the humanoid form
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(I(i, i), table1(i), 0.2 * table1(i)) << "axis " << i;
    }
  }
}

TEST(RobotModelTest, NominalStanceHeights) {
  LoadedModel h(true);
  // SPEC section 3: trunk origin 0.55-0.60 m, CoM 0.45-0.47 m above the soles
  EXPECT_GE(h.robot.nominal_trunk_height, 0.55);
  EXPECT_LE(h.robot.nominal_trunk_height, 0.60);
  EXPECT_GE(h.robot.nominal_com_height, 0.45);
  EXPECT_LE(h.robot.nominal_com_height, 0.47);
  // knee bent about 1.2 rad, the foot line level and pointing forward (the hip roll splays the
  // feet, so the line foot is rolled about its own axis by the hip roll), CoM over the feet,
  // feet 1.5-4 cm outside the hip-width line (models/hector_humanoid.xml keyframe comment)
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec5 q = LegJointsOf(h.robot.q_nominal, leg);
    EXPECT_NEAR(q(kKnee), -1.2, 0.1);
    LegKinematics kin;
    ComputeLegKinematics(h.robot, leg, q, &kin);
    EXPECT_NEAR((kin.R_BE.col(0) - Vec3::UnitX()).norm(), 0.0, 1e-9);
    const double roll = std::atan2(kin.R_BE(2, 1), kin.R_BE(2, 2));
    EXPECT_NEAR(roll, q(kHipRoll), 1e-9);
    EXPECT_NEAR(kin.p_BE.x(), h.robot.p_BC_nominal.x(), 1e-3);
    const double side = leg == kLeft ? 1.0 : -1.0;
    EXPECT_GT(side * kin.p_BE.y(), 0.081 + 0.015);
    EXPECT_LT(side * kin.p_BE.y(), 0.081 + 0.04);
  }
}

// bounding box of a body's geoms, in the body's inertial (principal) frame
Vec3 BodyBoundingBox(const mjModel& m, const mjData& d, int body) {
  Vec3 lo = Vec3::Constant(1e9), hi = Vec3::Constant(-1e9);
  Mat3 R_WI;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R_WI(r, c) = d.ximat[9 * body + 3 * r + c];
  const Vec3 p_WI(d.xipos[3 * body], d.xipos[3 * body + 1], d.xipos[3 * body + 2]);
  bool any = false;
  for (int g = 0; g < m.ngeom; ++g) {
    if (m.geom_bodyid[g] != body) continue;
    const mjtNum* s = m.geom_size + 3 * g;
    Vec3 half;
    switch (m.geom_type[g]) {
      case mjGEOM_BOX: half = Vec3(s[0], s[1], s[2]); break;
      case mjGEOM_SPHERE: half = Vec3::Constant(s[0]); break;
      case mjGEOM_CAPSULE: half = Vec3(s[0], s[0], s[1] + s[0]); break;
      case mjGEOM_CYLINDER: half = Vec3(s[0], s[0], s[1]); break;
      default: ADD_FAILURE() << "unexpected geom type in body " << body; continue;
    }
    any = true;
    Mat3 R_WG;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) R_WG(r, c) = d.geom_xmat[9 * g + 3 * r + c];
    const Vec3 p_WG(d.geom_xpos[3 * g], d.geom_xpos[3 * g + 1], d.geom_xpos[3 * g + 2]);
    for (int corner = 0; corner < 8; ++corner) {
      const Vec3 c((corner & 1 ? 1 : -1) * half.x(), (corner & 2 ? 1 : -1) * half.y(),
                   (corner & 4 ? 1 : -1) * half.z());
      const Vec3 p_I = R_WI.transpose() * (p_WG + R_WG * c - p_WI);
      lo = lo.cwiseMin(p_I);
      hi = hi.cwiseMax(p_I);
    }
  }
  EXPECT_TRUE(any) << "body " << mj_id2name(&m, mjOBJ_BODY, body) << " has no geom";
  return hi - lo;
}

TEST(RobotModelTest, EveryLinkInertiaIsPlausible) {
  LoadedModel h(true);
  const mjModel& m = *h.mj;
  sim::DataPtr d(mj_makeData(&m));
  mj_forward(&m, d.get());
  for (int b = 1; b < m.nbody; ++b) {
    const std::string name = mj_id2name(&m, mjOBJ_BODY, b);
    const Vec3 L = BodyBoundingBox(m, *d, b);
    const double mass = m.body_mass[b];
    const Vec3 box(mass / 12 * (L.y() * L.y() + L.z() * L.z()),
                   mass / 12 * (L.x() * L.x() + L.z() * L.z()),
                   mass / 12 * (L.x() * L.x() + L.y() * L.y()));
    const Vec3 I(m.body_inertia[3 * b], m.body_inertia[3 * b + 1], m.body_inertia[3 * b + 2]);
    EXPECT_GT(mass, 0.0) << name;
    for (int i = 0; i < 3; ++i) {
      EXPECT_LE(I(i), 1.5 * box(i)) << name << " axis " << i;
      EXPECT_GT(I(i), 0.0) << name;
      // triangle inequality of principal moments
      EXPECT_LE(I(i), I((i + 1) % 3) + I((i + 2) % 3) + 1e-12) << name;
    }
  }
}

TEST(RobotModelTest, LinkLengthsAndFoot) {
  for (bool humanoid : {true, false}) {
    LoadedModel m(humanoid);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const LegChain& chain = m.robot.legs[leg];
      const double s = leg == kLeft ? 1.0 : -1.0;
      EXPECT_NEAR((chain.links[kHipYaw].p_PL - Vec3(0, s * 0.047, -0.1265)).norm(), 0, 1e-12);
      EXPECT_NEAR((chain.links[kHipRoll].p_PL - Vec3(0.0465, s * 0.015, -0.0705)).norm(), 0,
                  1e-12);
      EXPECT_NEAR((chain.links[kThigh].p_PL - Vec3(-0.06, s * 0.018, 0)).norm(), 0, 1e-12);
      EXPECT_NEAR(chain.links[kKnee].p_PL.norm(), 0.22, 1e-12);   // thigh
      EXPECT_NEAR(chain.links[kAnkle].p_PL.norm(), 0.22, 1e-12);  // shank
      EXPECT_NEAR((chain.links[kHipYaw].axis_L - Vec3::UnitZ()).norm(), 0, 1e-12);
      EXPECT_NEAR((chain.links[kHipRoll].axis_L - Vec3::UnitX()).norm(), 0, 1e-12);
      for (int j : {kThigh, kKnee, kAnkle}) {
        EXPECT_NEAR((chain.links[j].axis_L - Vec3::UnitY()).norm(), 0, 1e-12);
      }
      // contact point: the ankle projection on the sole, 0.04 m below the ankle axis
      EXPECT_NEAR((chain.p_LE - Vec3(0, 0, -0.04)).norm(), 0, 1e-12);
    }
    EXPECT_NEAR(m.robot.toe_length, 0.09, 1e-12);
    EXPECT_NEAR(m.robot.heel_length, 0.05, 1e-12);
    if (humanoid) {
      for (const ArmChain& arm : m.robot.arms) {
        EXPECT_NEAR(arm.links[kElbow].p_PL.norm(), 0.20, 1e-12);
        EXPECT_NEAR(arm.p_LE.norm(), 0.20, 1e-12);
      }
    }
  }
}

TEST(RobotModelTest, JointLimitsTorquesAndArmature) {
  LoadedModel h(true);
  for (int i = 0; i < h.robot.num_joints(); ++i) {
    const JointLimits& l = JointLimitsOf(h.robot, i);
    const bool knee = i < kLegJointsTotal && i % kLegJoints == kKnee;
    EXPECT_DOUBLE_EQ(l.tau_max, knee ? 51.9 : 33.5) << i;
    EXPECT_DOUBLE_EQ(l.qd_max, knee ? 13.6 : 21.0) << i;
    EXPECT_DOUBLE_EQ(l.armature, knee ? 0.025 : 0.01) << i;
    EXPECT_DOUBLE_EQ(l.damping, 0.1) << i;
  }
  for (const LegChain& leg : h.robot.legs) {
    EXPECT_NEAR(leg.links[kHipYaw].limits.q_max, 30 * kDeg, 1e-4);
    EXPECT_NEAR(leg.links[kHipYaw].limits.q_min, -30 * kDeg, 1e-4);
    EXPECT_NEAR(leg.links[kHipRoll].limits.q_max, 30 * kDeg, 1e-4);
    EXPECT_NEAR(leg.links[kKnee].limits.q_min, -160 * kDeg, 1e-4);
    EXPECT_NEAR(leg.links[kKnee].limits.q_max, -15 * kDeg, 1e-4);
    EXPECT_NEAR(leg.links[kAnkle].limits.q_max, 75 * kDeg, 1e-4);
    EXPECT_NEAR(leg.links[kAnkle].limits.q_min, -75 * kDeg, 1e-4);
  }
  // actuator i drives joint i of the robot_interface.h order, gear 1, ctrllimited
  const mjModel& m = *h.mj;
  for (int i = 0; i < m.nu; ++i) {
    const int jnt = m.actuator_trnid[2 * i];
    const std::string expected =
        i < kLegJointsTotal
            ? std::string(kSideNames[i / kLegJoints]) + "_" + kLegJointSuffixes[i % kLegJoints]
            : std::string(kSideNames[(i - kLegJointsTotal) / kArmJoints]) + "_" +
                  kArmJointSuffixes[(i - kLegJointsTotal) % kArmJoints];
    EXPECT_EQ(mj_id2name(&m, mjOBJ_JOINT, jnt), expected);
    EXPECT_DOUBLE_EQ(m.actuator_gear[6 * i], 1.0);
    EXPECT_TRUE(m.actuator_ctrllimited[i]);
    EXPECT_DOUBLE_EQ(m.actuator_ctrlrange[2 * i], -JointLimitsOf(h.robot, i).tau_max);
  }
}

TEST(RobotModelTest, JointOfFollowsTheRobotInterfaceOrder) {
  // one owner of the joint facts: JointOf(i) is joint i of robot_interface.h, by its MJCF name
  LoadedModel h(true);
  const mjModel& m = *h.mj;
  for (int i = 0; i < h.robot.num_joints(); ++i) {
    const ChainLink& link = JointOf(h.robot, i);
    const std::string expected =
        i < kLegJointsTotal
            ? std::string(kSideNames[i / kLegJoints]) + "_" + kLegJointSuffixes[i % kLegJoints]
            : std::string(kSideNames[(i - kLegJointsTotal) / kArmJoints]) + "_" +
                  kArmJointSuffixes[(i - kLegJointsTotal) % kArmJoints];
    EXPECT_EQ(link.joint_name, expected) << i;
    EXPECT_EQ(&JointLimitsOf(h.robot, i), &link.limits) << i;
    const int jnt = mj_name2id(&m, mjOBJ_JOINT, link.joint_name.c_str());
    ASSERT_GE(jnt, 0) << link.joint_name;
    EXPECT_DOUBLE_EQ(link.limits.q_min, m.jnt_range[2 * jnt]) << link.joint_name;
    EXPECT_DOUBLE_EQ(link.limits.q_max, m.jnt_range[2 * jnt + 1]) << link.joint_name;
  }
  EXPECT_EQ(JointOf(h.robot, robot::LegJointIndex(kRight, kKnee)).joint_name, "right_knee");
  EXPECT_EQ(JointOf(h.robot, robot::ArmJointIndex(kLeft, kElbow)).joint_name, "left_elbow");
}

TEST(RobotModelTest, NamesTheCheckersRelyOn) {
  LoadedModel h(true);
  const mjModel& m = *h.mj;
  EXPECT_GE(mj_name2id(&m, mjOBJ_GEOM, "floor"), 0);
  EXPECT_GE(mj_name2id(&m, mjOBJ_SITE, "imu"), 0);
  EXPECT_GE(mj_name2id(&m, mjOBJ_KEY, "stand"), 0);
  EXPECT_GE(mj_name2id(&m, mjOBJ_KEY, "crouch"), 0);
  for (const char* site : {"left_foot", "right_foot", "left_hand", "right_hand"}) {
    EXPECT_GE(mj_name2id(&m, mjOBJ_SITE, site), 0) << site;
  }
  // every robot geom name starts with its body's name ("left_thigh", "trunk_box")
  for (int g = 0; g < m.ngeom; ++g) {
    const char* name = mj_id2name(&m, mjOBJ_GEOM, g);
    ASSERT_NE(name, nullptr) << "geom " << g << " has no name";
    if (m.geom_bodyid[g] == 0) continue;
    const std::string body = mj_id2name(&m, mjOBJ_BODY, m.geom_bodyid[g]);
    const std::string geom = name;
    EXPECT_EQ(geom.rfind(body, 0), 0u) << geom << " in " << body;
  }
}

TEST(RobotModelTest, CrouchKeyframeHasBothFeetFlatOnTheGround) {
  for (bool humanoid : {true, false}) {
    LoadedModel m(humanoid);
    sim::DataPtr d(mj_makeData(m.mj.get()));
    double stand_foot_y = 0.0;
    for (const char* key : {"stand", "crouch"}) {
      mj_resetDataKeyframe(m.mj.get(), d.get(), mj_name2id(m.mj.get(), mjOBJ_KEY, key));
      mj_forward(m.mj.get(), d.get());
      // two contacts per foot (toe and heel), at the floor, nothing else touching
      int foot_contacts = 0;
      for (int c = 0; c < d->ncon; ++c) {
        const std::string g1 = mj_id2name(m.mj.get(), mjOBJ_GEOM, d->contact[c].geom1);
        const std::string g2 = mj_id2name(m.mj.get(), mjOBJ_GEOM, d->contact[c].geom2);
        EXPECT_TRUE(g1.find("foot") != std::string::npos || g2.find("foot") != std::string::npos)
            << key << ": " << g1 << " - " << g2;
        EXPECT_NEAR(d->contact[c].pos[2], 0.0, 1e-3);
        ++foot_contacts;
      }
      EXPECT_EQ(foot_contacts, 4) << key;
      // the soles (foot sites) are at most 0.2 mm into the floor and the foot lines level (the
      // foot's x axis horizontal; the line foot may be rolled about it by the hip roll)
      for (const char* site : {"left_foot", "right_foot"}) {
        const int s = mj_name2id(m.mj.get(), mjOBJ_SITE, site);
        EXPECT_LE(d->site_xpos[3 * s + 2], 0.0) << key << " " << site;
        EXPECT_GT(d->site_xpos[3 * s + 2], -2e-4) << key << " " << site;
        EXPECT_NEAR(d->site_xmat[9 * s + 6], 0.0, 1e-8) << key << " " << site;
      }
      // the crouch keeps the feet where the stance has them (stand-up does not drag them)
      if (std::string(key) == "crouch") {
        for (const char* site : {"left_foot", "right_foot"}) {
          const int s = mj_name2id(m.mj.get(), mjOBJ_SITE, site);
          EXPECT_NEAR(std::abs(d->site_xpos[3 * s + 1]), stand_foot_y, 1e-3) << site;
        }
      } else {
        stand_foot_y = std::abs(d->site_xpos[3 * mj_name2id(m.mj.get(), mjOBJ_SITE, "left_foot") + 1]);
      }
    }
  }
}

}  // namespace
}  // namespace hector::model
