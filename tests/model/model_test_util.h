// Shared helpers of the model tests: the project's MJCF models loaded with MuJoCo and as a
// RobotModel, plus qpos helpers.
#pragma once

#include <mujoco/mujoco.h>

#include <random>
#include <string>

#include "hector/common/rotation.h"
#include "hector/common/types.h"
#include "hector/model/robot_model.h"
#include "hector/sim/model_loader.h"
#include "hector/sim/mujoco_util.h"

namespace hector::model::test {

/// The MJCF file of a form: "hector_humanoid.xml" or "hector_biped.xml".
inline std::string ModelFile(bool humanoid) {
  return sim::ModelPath(humanoid ? "hector_humanoid.xml" : "hector_biped.xml");
}

/// One MJCF model with its RobotModel.
struct LoadedModel {
  sim::ModelPtr mj;
  RobotModel robot;
  explicit LoadedModel(bool humanoid)
      : mj(sim::LoadModelFile(ModelFile(humanoid))),
        robot(sim::BuildRobotModel(*mj, ModelFile(humanoid))) {}
};

/// qpos address of joint `index` (joint order of robot_interface.h).
inline int QposAddress(const mjModel& m, const RobotModel& robot, int index) {
  const std::string& name = JointOf(robot, index).joint_name;
  return m.jnt_qposadr[mj_name2id(&m, mjOBJ_JOINT, name.c_str())];
}

/// dof address of joint `index`.
inline int DofAddress(const mjModel& m, const RobotModel& robot, int index) {
  const std::string& name = JointOf(robot, index).joint_name;
  return m.jnt_dofadr[mj_name2id(&m, mjOBJ_JOINT, name.c_str())];
}

/// Random joint angles inside the joint ranges.
inline JointVector RandomJoints(const RobotModel& robot, std::mt19937* rng) {
  JointVector q = JointVector::Zero();
  for (int i = 0; i < robot.num_joints(); ++i) {
    const JointLimits& l = JointLimitsOf(robot, i);
    std::uniform_real_distribution<double> u(l.q_min, l.q_max);
    q(i) = u(*rng);
  }
  return q;
}

/// Random unit quaternion (w, x, y, z).
inline Vec4 RandomQuat(std::mt19937* rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Vec4 q(n(*rng), n(*rng), n(*rng), n(*rng));
  return q.normalized();
}

/// Writes the base pose and joint angles into qpos (free joint first).
inline void SetQpos(const mjModel& m, const RobotModel& robot, const Vec3& p_WB,
                    const Vec4& quat_WB, const JointVector& q, mjData* d) {
  for (int i = 0; i < 3; ++i) d->qpos[i] = p_WB(i);
  for (int i = 0; i < 4; ++i) d->qpos[3 + i] = quat_WB(i);
  for (int i = 0; i < robot.num_joints(); ++i) d->qpos[QposAddress(m, robot, i)] = q(i);
}

}  // namespace hector::model::test
