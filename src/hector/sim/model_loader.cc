#include "hector/sim/model_loader.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "hector/common/error.h"
#include "hector/common/rotation.h"
#include "hector/sim/mujoco_util.h"

namespace hector::sim {
namespace {

using model::ChainLink;
using model::LinkInertia;

// pose of a body frame relative to another body frame
struct Pose {
  Vec3 p = Vec3::Zero();
  Mat3 R = Mat3::Identity();
};

Vec3 ToVec3(const mjtNum* v) { return Vec3(v[0], v[1], v[2]); }
Mat3 QuatToMat(const mjtNum* q) { return RotationFromQuat(q[0], q[1], q[2], q[3]); }

class Builder {
 public:
  Builder(const mjModel& m, std::string source) : m_(m), source_(std::move(source)) {}

  model::RobotModel Build() {
    model::RobotModel out;
    out.name = ModelName();
    trunk_ = Id(mjOBJ_BODY, "trunk");
    out.trunk = LinkMass(trunk_);
    out.has_arms =
        mj_name2id(&m_, mjOBJ_JOINT,
                   model::SidedName(kLeft, model::kArmJointSuffixes[model::kShoulderYaw]).c_str()) >= 0;
    const double* leg_speed = Numeric("hector_leg_velocity_limit", kLegJoints);
    for (int side = 0; side < kNumLegs; ++side) {
      int parent = trunk_;
      for (int j = 0; j < kLegJoints; ++j) {
        out.legs[side].links[j] =
            Link(model::SidedName(side, model::kLegJointSuffixes[j]), leg_speed[j], &parent);
      }
      const std::string foot = model::SidedName(side, "foot");
      EndSite(foot, parent, &out.legs[side].p_LE, &out.legs[side].R_LE);
      if (side == kLeft) FootLengths(foot, parent, out.legs[side].p_LE, &out);
    }
    if (out.has_arms) {
      const double* arm_speed = Numeric("hector_arm_velocity_limit", kArmJoints);
      for (int side = 0; side < kNumArms; ++side) {
        int parent = trunk_;
        for (int j = 0; j < kArmJoints; ++j) {
          out.arms[side].links[j] =
              Link(model::SidedName(side, model::kArmJointSuffixes[j]), arm_speed[j], &parent);
        }
        EndSite(model::SidedName(side, "hand"), parent, &out.arms[side].p_LE,
                &out.arms[side].R_LE);
      }
    }
    NominalJoints(&out);
    model::FinalizeRobotModel(&out);
    return out;
  }

 private:
  [[noreturn]] void Fail(const std::string& key, const std::string& reason) const {
    throw ConfigError(source_, 0, key, reason);
  }

  // MuJoCo stores the model name first in the names buffer
  std::string ModelName() const { return std::string(m_.names); }

  int Id(mjtObj type, const std::string& name) const {
    const int id = mj_name2id(&m_, type, name.c_str());
    if (id < 0) Fail(name, std::string("missing ") + mju_type2Str(type));
    return id;
  }

  // a <custom><numeric> of `size` positive values (the peak joint speeds)
  const double* Numeric(const char* name, int size) const {
    const int id = mj_name2id(&m_, mjOBJ_NUMERIC, name);
    if (id < 0) {
      Fail(name, "missing <custom><numeric name=\"" + std::string(name) + "\" data=\"...\"/>: " +
                     std::to_string(size) + " peak joint speeds [rad/s], joint order");
    }
    if (m_.numeric_size[id] != size) {
      Fail(name, "expected " + std::to_string(size) + " values");
    }
    const double* data = m_.numeric_data + m_.numeric_adr[id];
    for (int i = 0; i < size; ++i) {
      if (!(data[i] > 0.0)) Fail(name, "peak joint speeds must be positive");
    }
    return data;
  }

  // pose of body b relative to its ancestor body `ancestor` (composing body_pos/body_quat)
  Pose RelativePose(int b, int ancestor, const std::string& what) const {
    Pose pose;
    while (b != ancestor) {
      if (b <= 0) Fail(what, "is not below the expected parent body");
      const Mat3 R = QuatToMat(m_.body_quat + 4 * b);
      pose.p = ToVec3(m_.body_pos + 3 * b) + R * pose.p;
      pose.R = R * pose.R;
      b = m_.body_parentid[b];
    }
    return pose;
  }

  // mass properties of body `link` plus every body welded to it, in the link's frame
  LinkInertia LinkMass(int link) const {
    struct Part {
      double mass;
      Vec3 p;
      Mat3 I;
    };
    LinkInertia out;
    Vec3 moment = Vec3::Zero();
    std::vector<Part> parts;
    for (int b = 1; b < m_.nbody; ++b) {
      if (m_.body_weldid[b] != m_.body_weldid[link]) continue;
      const Pose pose = RelativePose(b, link, mj_id2name(&m_, mjOBJ_BODY, b));
      const Mat3 R_LI = pose.R * QuatToMat(m_.body_iquat + 4 * b);
      const Vec3 principal = ToVec3(m_.body_inertia + 3 * b);
      Part part{m_.body_mass[b], pose.p + pose.R * ToVec3(m_.body_ipos + 3 * b),
                R_LI * principal.asDiagonal() * R_LI.transpose()};
      out.mass += part.mass;
      moment += part.mass * part.p;
      parts.push_back(part);
    }
    const char* name = mj_id2name(&m_, mjOBJ_BODY, link);
    if (out.mass <= 0.0) Fail(name ? name : "body", "link has no mass");
    out.p_LC = moment / out.mass;
    for (const Part& part : parts) {
      const Vec3 r = part.p - out.p_LC;
      out.inertia_C += part.I + part.mass * (r.squaredNorm() * Mat3::Identity() - r * r.transpose());
    }
    out.inertia_C = 0.5 * (out.inertia_C + out.inertia_C.transpose());
    return out;
  }

  // one hinge joint, its link and limits; *parent is the previous link body (updated)
  ChainLink Link(const std::string& joint_name, double speed_limit, int* parent) {
    const int jnt = Id(mjOBJ_JOINT, joint_name);
    if (m_.jnt_type[jnt] != mjJNT_HINGE) Fail(joint_name, "must be a hinge joint");
    const int body = m_.jnt_bodyid[jnt];
    if (m_.body_jntnum[body] != 1) Fail(joint_name, "its body must have exactly one joint");
    if (ToVec3(m_.jnt_pos + 3 * jnt).norm() > 1e-12) {
      Fail(joint_name, "joint pos must be the body origin (0 0 0)");
    }
    ChainLink link;
    link.joint_name = joint_name;
    const Pose pose = RelativePose(body, *parent, joint_name);
    link.p_PL = pose.p;
    link.R_PL = pose.R;
    link.axis_L = ToVec3(m_.jnt_axis + 3 * jnt).normalized();
    if (!m_.jnt_limited[jnt]) Fail(joint_name, "joint must have a range");
    link.limits.q_min = m_.jnt_range[2 * jnt];
    link.limits.q_max = m_.jnt_range[2 * jnt + 1];
    link.limits.qd_max = speed_limit;
    const int dof = m_.jnt_dofadr[jnt];
    link.limits.armature = m_.dof_armature[dof];
    link.limits.damping = m_.dof_damping[dof];
    link.limits.tau_max = TorqueLimit(jnt, joint_name);
    link.inertia = LinkMass(body);
    *parent = body;
    return link;
  }

  // symmetric torque limit of the motor driving joint jnt: min |ctrlrange| * |gear|
  double TorqueLimit(int jnt, const std::string& joint_name) const {
    for (int a = 0; a < m_.nu; ++a) {
      if (m_.actuator_trntype[a] != mjTRN_JOINT || m_.actuator_trnid[2 * a] != jnt) continue;
      if (!m_.actuator_ctrllimited[a]) Fail(joint_name, "its motor needs ctrllimited/ctrlrange");
      const double lo = m_.actuator_ctrlrange[2 * a];
      const double hi = m_.actuator_ctrlrange[2 * a + 1];
      return std::min(std::abs(lo), std::abs(hi)) * std::abs(m_.actuator_gear[6 * a]);
    }
    Fail(joint_name, "no motor drives this joint");
  }

  // end site pose in the last link frame
  void EndSite(const std::string& site_name, int link, Vec3* p_LE, Mat3* R_LE) const {
    const int site = Id(mjOBJ_SITE, site_name);
    const int body = m_.site_bodyid[site];
    if (m_.body_weldid[body] != m_.body_weldid[link]) {
      Fail(site_name, "site must be on the chain's last link");
    }
    const Pose pose = RelativePose(body, link, site_name);
    *p_LE = pose.p + pose.R * ToVec3(m_.site_pos + 3 * site);
    *R_LE = pose.R * QuatToMat(m_.site_quat + 4 * site);
  }

  // toe / heel lengths from the foot contact capsule: its segment ends relative to the site
  void FootLengths(const std::string& geom_name, int link, const Vec3& p_LF,
                   model::RobotModel* out) const {
    const int geom = Id(mjOBJ_GEOM, geom_name);
    if (m_.geom_type[geom] != mjGEOM_CAPSULE) Fail(geom_name, "foot geom must be a capsule");
    const int body = m_.geom_bodyid[geom];
    const Pose pose = RelativePose(body, link, geom_name);
    const Mat3 R_LG = pose.R * QuatToMat(m_.geom_quat + 4 * geom);
    const Vec3 p_LG = pose.p + pose.R * ToVec3(m_.geom_pos + 3 * geom);
    const Vec3 half = R_LG.col(2) * m_.geom_size[3 * geom + 1];
    if (std::abs(std::abs(R_LG(0, 2)) - 1.0) > 1e-9) {
      Fail(geom_name, "foot capsule must lie along the foot's x axis");
    }
    const double x_a = (p_LG + half).x() - p_LF.x();
    const double x_b = (p_LG - half).x() - p_LF.x();
    out->toe_length = std::max(x_a, x_b);
    out->heel_length = -std::min(x_a, x_b);
  }

  // nominal joint angles from keyframe "stand" (zeros when absent)
  void NominalJoints(model::RobotModel* out) const {
    out->q_nominal.setZero();
    const int key = mj_name2id(&m_, mjOBJ_KEY, "stand");
    if (key < 0) return;
    const mjtNum* qpos = m_.key_qpos + key * m_.nq;
    for (int i = 0; i < out->num_joints(); ++i) {
      const int jnt = mj_name2id(&m_, mjOBJ_JOINT, model::JointOf(*out, i).joint_name.c_str());
      out->q_nominal(i) = qpos[m_.jnt_qposadr[jnt]];
    }
  }

  const mjModel& m_;
  std::string source_;
  int trunk_ = -1;
};

}  // namespace

model::RobotModel BuildRobotModel(const mjModel& m, const std::string& source) {
  return Builder(m, source).Build();
}

model::RobotModel LoadRobotModel(const std::string& path) {
  ModelPtr m = LoadModelFile(path);
  return BuildRobotModel(*m, path);
}

MeasuredInertia MeasureCompositeInertia(const mjModel& m, const std::string& key) {
  InstallMujocoErrorHandlers();
  const int trunk = mj_name2id(&m, mjOBJ_BODY, "trunk");
  if (trunk < 0) throw ConfigError("mjModel", 0, "trunk", "missing body");
  DataPtr d(mj_makeData(&m));
  const int k = mj_name2id(&m, mjOBJ_KEY, key.c_str());
  if (k < 0) throw ConfigError("mjModel", 0, key, "missing keyframe");
  mj_resetDataKeyframe(&m, d.get(), k);
  mj_forward(&m, d.get());
  MeasuredInertia out;
  Vec3 moment = Vec3::Zero();
  const int root = m.body_rootid[trunk];
  for (int b = 1; b < m.nbody; ++b) {
    if (m.body_rootid[b] != root) continue;
    out.mass += m.body_mass[b];
    moment += m.body_mass[b] * ToVec3(d->xipos + 3 * b);
  }
  out.p_WC = moment / out.mass;
  for (int b = 1; b < m.nbody; ++b) {
    if (m.body_rootid[b] != root) continue;
    // ximat is row-major: maps the inertia frame to W
    Mat3 R_WI;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) R_WI(r, c) = d->ximat[9 * b + 3 * r + c];
    const Vec3 principal = ToVec3(m.body_inertia + 3 * b);
    const Vec3 r = ToVec3(d->xipos + 3 * b) - out.p_WC;
    out.inertia_W += R_WI * principal.asDiagonal() * R_WI.transpose() +
                     m.body_mass[b] * (r.squaredNorm() * Mat3::Identity() - r * r.transpose());
  }
  out.p_WB = ToVec3(d->xpos + 3 * trunk);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out.R_WB(r, c) = d->xmat[9 * trunk + 3 * r + c];
  out.inertia_B = out.R_WB.transpose() * out.inertia_W * out.R_WB;
  return out;
}

}  // namespace hector::sim
