#include "hector/sim/mujoco_plant.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <string_view>
#include <utility>

#include "hector/common/error.h"
#include "hector/sim/model_loader.h"

namespace hector::sim {
namespace {

// RNG streams of the noise models (sensor_noise.h StreamSeed)
enum NoiseStream : int { kImuStream = 0, kEncoderStream = 1, kVioStream = 2 };

const char* NameOf(const mjModel* m, mjtObj type, int id) {
  const char* name = mj_id2name(m, type, id);
  return name != nullptr ? name : "";
}

}  // namespace

double LimitTorqueSpeed(double tau, double qd, double peak_torque, double peak_speed,
                        bool full_braking) {
  double limit = peak_torque * std::max(0.0, 1.0 - std::abs(qd) / peak_speed);
  if (full_braking && tau * qd < 0.0) limit = peak_torque;
  return std::clamp(tau, -limit, limit);
}

int TorqueRecord::num_saturated() const {
  return static_cast<int>(std::count(saturated.begin(), saturated.end(), true));
}

// ---------------------------------------------------------------- construction

void MujocoPlant::ApplyModelError() {
  // the plant only: the controller's RobotModel was built from the nominal model
  const ModelErrorConfig& e = config_.model_error;
  mjModel* m = model_.get();
  const int b = trunk_body_;
  m->body_mass[b] *= e.trunk_mass_scale;
  for (int i = 0; i < 3; ++i) {
    m->body_inertia[3 * b + i] *= e.trunk_mass_scale * e.trunk_inertia_scale;
    m->body_ipos[3 * b + i] += e.trunk_com_offset_B(i);
  }
  for (int j = 0; j < num_joints_; ++j) {
    peak_torque_[j] *= e.motor_strength;
    const int act = actuator_id_[j];
    m->actuator_ctrlrange[2 * act] *= e.motor_strength;
    m->actuator_ctrlrange[2 * act + 1] *= e.motor_strength;
  }
}

MujocoPlant::MujocoPlant(const std::string& model_path, const SimConfig& config)
    : config_(config), model_(LoadModelFile(model_path)) {
  robot_ = BuildRobotModel(*model_, model_path);
  Setup();
}

MujocoPlant::MujocoPlant(ModelPtr model, const SimConfig& config)
    : config_(config), model_(std::move(model)) {
  HECTOR_DEMAND(model_ != nullptr);
  robot_ = BuildRobotModel(*model_, "model");
  Setup();
}

MujocoPlant::MujocoPlant(Scene scene, const SimConfig& config)
    : config_(config),
      model_(std::move(scene.model)),
      robot_(std::move(scene.robot)),
      keyframes_(std::move(scene.keyframes)),
      seesaw_(std::move(scene.seesaw)),
      payload_specs_(std::move(scene.payloads)),
      start_height_offset_(scene.start_height_offset) {
  Setup();
}

void MujocoPlant::Setup() {
  InstallMujocoErrorHandlers();
  HECTOR_DEMAND(model_ != nullptr);
  mjModel* m = model_.get();
  const std::string where = "model";

  // timing
  if (config_.timestep > 0.0) m->opt.timestep = config_.timestep;
  ValidateSimConfig(config_, m->opt.timestep);
  substeps_ = SubstepsPerTick(config_, m->opt.timestep);

  // trunk with its free joint
  trunk_body_ = mj_name2id(m, mjOBJ_BODY, "trunk");
  if (trunk_body_ < 0) throw ConfigError(where, 0, "trunk", "no body named 'trunk'");
  if (m->body_jntnum[trunk_body_] < 1 || m->jnt_type[m->body_jntadr[trunk_body_]] != mjJNT_FREE) {
    throw ConfigError(where, 0, "trunk", "body 'trunk' has no free joint");
  }
  trunk_qpos_ = m->jnt_qposadr[m->body_jntadr[trunk_body_]];
  trunk_dof_ = m->jnt_dofadr[m->body_jntadr[trunk_body_]];

  // driven joints: the robot model's, found by name; actuators by the joint they drive; the
  // envelope's peak torque and speed are the model's (MJCF ctrlrange x gear, velocity limits)
  num_joints_ = robot_.num_joints();
  actuator_id_.fill(-1);
  for (int j = 0; j < num_joints_; ++j) {
    const model::ChainLink& joint = model::JointOf(robot_, j);
    const std::string& name = joint.joint_name;
    const int jid = mj_name2id(m, mjOBJ_JOINT, name.c_str());
    if (jid < 0) throw ConfigError(where, 0, name, "joint of the robot model is not in the scene");
    int act = -1;
    for (int a = 0; a < m->nu; ++a) {
      if (m->actuator_trntype[a] == mjTRN_JOINT && m->actuator_trnid[2 * a] == jid) act = a;
    }
    if (act < 0) throw ConfigError(where, 0, name, "joint has no actuator");
    qpos_adr_[j] = m->jnt_qposadr[jid];
    dof_adr_[j] = m->jnt_dofadr[jid];
    actuator_id_[j] = act;
    gear_[j] = m->actuator_gear[6 * act];
    if (gear_[j] == 0.0) throw ConfigError(where, 0, name, "actuator gear is 0");
    peak_torque_[j] = joint.limits.tau_max;
    peak_speed_[j] = joint.limits.qd_max;
  }

  // sites
  for (int leg = 0; leg < kNumLegs; ++leg) {
    // the contact point at the sole (ankle projection), as in the robot model
    const std::string site = model::SidedName(leg, "foot");
    foot_site_[leg] = mj_name2id(m, mjOBJ_SITE, site.c_str());
    if (foot_site_[leg] < 0) throw ConfigError(where, 0, site, "missing foot site");
  }
  imu_site_ = mj_name2id(m, mjOBJ_SITE, "imu");

  ApplyModelError();

  // robot mass: the trunk's tree
  robot_mass_ = 0.0;
  for (int b = 1; b < m->nbody; ++b) {
    if (m->body_rootid[b] == m->body_rootid[trunk_body_]) robot_mass_ += m->body_mass[b];
  }

  ClassifyGeoms();
  payloads_.Setup(m, payload_specs_);
  if (config_.foot_friction > 0.0) {
    // MuJoCo uses the larger friction of the two geoms in contact
    for (int g = 0; g < m->ngeom; ++g) {
      if (geom_class_[g] == kFootLeft || geom_class_[g] == kFootRight) {
        m->geom_friction[3 * g] = config_.foot_friction;
      }
    }
  }

  if (seesaw_) {
    const int body = mj_name2id(m, mjOBJ_BODY, seesaw_->body.c_str());
    if (body < 0 || m->body_mocapid[body] < 0) {
      throw ConfigError(where, 0, seesaw_->body, "seesaw body missing or not mocap");
    }
    seesaw_mocap_ = m->body_mocapid[body];
  }

  // keyframes: the scene's, then the model's own (with matching size)
  for (int k = 0; k < m->nkey; ++k) {
    const std::string name = NameOf(m, mjOBJ_KEY, k);
    const bool known = std::any_of(keyframes_.begin(), keyframes_.end(),
                                   [&](const Keyframe& f) { return f.name == name; });
    if (known) continue;
    keyframes_.push_back(Keyframe{name, std::vector<double>(m->key_qpos + k * m->nq,
                                                            m->key_qpos + (k + 1) * m->nq)});
  }
  for (const Keyframe& f : keyframes_) {
    if (static_cast<int>(f.qpos.size()) != m->nq) {
      throw ConfigError(where, 0, "keyframe " + f.name,
                        "qpos has " + std::to_string(f.qpos.size()) + " values, model nq " +
                            std::to_string(m->nq));
    }
  }

  data_ = DataPtr(mj_makeData(m));
  if (!data_) throw ConfigError(where, 0, "", "mj_makeData failed");
  command_history_.assign(static_cast<std::size_t>(config_.command_latency_ticks + 1),
                          robot::JointCommand{});
  vio_.Setup(config_.vio, config_.control_period);

  if (!keyframes_.empty()) {
    const bool has_stand = std::any_of(keyframes_.begin(), keyframes_.end(),
                                       [](const Keyframe& f) { return f.name == "stand"; });
    Reset(has_stand ? std::string("stand") : keyframes_.front().name);
  } else {
    mj_resetData(m, data_.get());
    ResetCommon();
  }
}

void MujocoPlant::ClassifyGeoms() {
  const mjModel* m = model_.get();
  const int root = m->body_rootid[trunk_body_];
  std::array<int, kNumLegs> foot_body{};
  for (int leg = 0; leg < kNumLegs; ++leg) foot_body[leg] = m->site_bodyid[foot_site_[leg]];
  // joints whose links count for the fall check (SPEC section 10): hip yaw, hip roll and
  // thigh of each leg, every arm joint
  std::vector<bool> fall_joint(static_cast<std::size_t>(m->njnt), false);
  for (int j = 0; j < num_joints_; ++j) {
    if (j < kLegJointsTotal && j % kLegJoints > model::kThigh) continue;
    const int jid = mj_name2id(m, mjOBJ_JOINT, model::JointOf(robot_, j).joint_name.c_str());
    fall_joint[static_cast<std::size_t>(jid)] = true;
  }
  geom_class_.assign(static_cast<std::size_t>(m->ngeom), kOther);
  ground_geoms_.clear();
  for (int g = 0; g < m->ngeom; ++g) {
    const int b = m->geom_bodyid[g];
    if (b == 0 || m->body_rootid[b] != root) {
      // world, static bodies and bodies named terrain* are ground for contacts
      const std::string_view name = NameOf(m, mjOBJ_BODY, b);
      const bool is_static = b == 0 || m->body_weldid[b] == 0 || m->body_mocapid[b] >= 0;
      if (is_static) {
        geom_class_[g] = kGround;
      } else if (name.rfind("terrain", 0) == 0) {
        geom_class_[g] = kLooseGround;
      }
      // the terrain height below the trunk (scenario fall check) is measured to static
      // terrain only (floor, ramps, pads, the mocap seesaw plate), never to a loose board
      // nor to a scene object the robot cannot touch (a table, terrain.h kObjectContactBit)
      if (is_static && (m->geom_conaffinity[g] & 1) != 0) ground_geoms_.push_back(g);
      continue;
    }
    // foot: the foot site's body or a body below it
    unsigned char cls = kRobot;
    for (int bb = b; bb != 0; bb = m->body_parentid[bb]) {
      if (bb == foot_body[kLeft]) cls = kFootLeft;
      if (bb == foot_body[kRight]) cls = kFootRight;
    }
    if (cls == kRobot) {
      // trunk, hip, thigh and arm links count for the fall check (SPEC section 10)
      int bb = b;
      while (bb != 0 && m->body_jntnum[bb] == 0) bb = m->body_parentid[bb];
      if (bb == trunk_body_) {
        cls = kFallBody;
      } else if (bb != 0 && fall_joint[static_cast<std::size_t>(m->body_jntadr[bb])]) {
        cls = kFallBody;
      }
    }
    geom_class_[g] = cls;
  }
}

// ---------------------------------------------------------------- reset

std::vector<std::string> MujocoPlant::keyframe_names() const {
  std::vector<std::string> names;
  for (const Keyframe& f : keyframes_) names.push_back(f.name);
  return names;
}

void MujocoPlant::Reset(const std::string& keyframe) {
  const auto it = std::find_if(keyframes_.begin(), keyframes_.end(),
                               [&](const Keyframe& f) { return f.name == keyframe; });
  if (it == keyframes_.end()) {
    std::string known;
    for (const Keyframe& f : keyframes_) known += (known.empty() ? "" : ", ") + f.name;
    throw ConfigError("model", 0, "keyframe",
                      "no keyframe named '" + keyframe + "' (known: " + known + ")");
  }
  mjModel* m = model_.get();
  mjData* d = data_.get();
  mj_resetData(m, d);
  std::copy(it->qpos.begin(), it->qpos.end(), d->qpos);
  d->qpos[trunk_qpos_ + 2] += start_height_offset_;
  ResetCommon();
}

void MujocoPlant::Reset(const JointVector& q, const Vec3& p_WB, const Vec4& quat_WB) {
  mjModel* m = model_.get();
  mjData* d = data_.get();
  mj_resetData(m, d);
  const Vec4 quat = quat_WB.normalized();
  for (int k = 0; k < 3; ++k) d->qpos[trunk_qpos_ + k] = p_WB[k];
  for (int k = 0; k < 4; ++k) d->qpos[trunk_qpos_ + 3 + k] = quat[k];
  for (int j = 0; j < num_joints_; ++j) d->qpos[qpos_adr_[j]] = q[j];
  ResetCommon();
}

void MujocoPlant::ResetCommon() {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  d->time = 0.0;
  tick_ = 0;
  failed_ = false;
  for (robot::JointCommand& c : command_history_) c = robot::JointCommand{};
  latest_command_ = robot::JointCommand{};
  torque_record_ = TorqueRecord{};
  imu_noise_.Reset(config_.imu, StreamSeed(config_.seed, kImuStream));
  vio_.Reset(StreamSeed(config_.seed, kVioStream));
  sensors_ = robot::Sensors{};
  DriveSeesaw(0.0);
  disturbances_.Apply(m, d, 0.0);
  payloads_.Reset(model_.get(), d);
  mj_forward(m, d);
  mj_rnePostConstraint(m, d);
  mj_subtreeVel(m, d);
  warning_count_ = {d->warning[mjWARN_BADQPOS].number, d->warning[mjWARN_BADQVEL].number,
                    d->warning[mjWARN_BADQACC].number};
  encoders_.Reset(config_.encoder, true_q(), StreamSeed(config_.seed, kEncoderStream));
  imu_have_prev_ = false;
  UpdateSensors();
}

void MujocoPlant::SetDisturbances(const std::vector<Disturbance>& disturbances) {
  disturbances_.Clear(data_.get());
  disturbances_.Setup(model_.get(), disturbances);
}

// ---------------------------------------------------------------- the tick

void MujocoPlant::WriteCommand(const robot::JointCommand& command) { latest_command_ = command; }

void MujocoPlant::ReadSensors(robot::Sensors* sensors) { *sensors = sensors_; }

bool MujocoPlant::Advance() {
  if (failed_) return false;
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  try {
    // SPEC section 14: the command of `latency` ticks ago reaches the motor boards
    const auto n = static_cast<std::int64_t>(command_history_.size());
    command_history_[static_cast<std::size_t>(tick_ % n)] = latest_command_;
    const robot::JointCommand& command = command_history_[static_cast<std::size_t>((tick_ + 1) % n)];
    for (int s = 0; s < substeps_; ++s) {
      DriveSeesaw(d->time);
      disturbances_.Apply(m, d, d->time);
      ApplyMotorBoards(command, s == 0);
      payloads_.Update(model_.get(), d);
      mj_step(m, d);
      CheckDivergence();
    }
    // bring everything (contacts, forces, accelerations) to the new state for the sensors
    DriveSeesaw(d->time);
    disturbances_.Apply(m, d, d->time);
    mj_forward(m, d);
    mj_rnePostConstraint(m, d);
    mj_subtreeVel(m, d);
    CheckDivergence();
    ++tick_;
    UpdateSensors();
  } catch (const MujocoError&) {
    RecoverFromError();
    throw;
  }
  return true;
}

void MujocoPlant::ApplyMotorBoards(const robot::JointCommand& command, bool first_substep) {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  const ActuatorConfig& ac = config_.actuator;
  if (first_substep) {
    torque_record_.commanded_max_abs.setZero();
    torque_record_.saturated.fill(false);
  }
  for (int j = 0; j < num_joints_; ++j) {
    const double q = d->qpos[qpos_adr_[j]];
    const double qd = d->qvel[dof_adr_[j]];
    // motor-board PD, evaluated every physics substep
    const double tau_cmd = command.tau_ff[j] + command.kp[j] * (command.q_des[j] - q) +
                           command.kd[j] * (command.qd_des[j] - qd);
    double tau = tau_cmd;
    // torque-speed envelope: peak torque falling linearly to 0 at peak speed (SPEC 14)
    if (ac.torque_speed_envelope) {
      tau = LimitTorqueSpeed(tau, qd, peak_torque_[j], peak_speed_[j], ac.full_braking_torque);
    }
    const int a = actuator_id_[j];
    double ctrl = tau / gear_[j];
    if (ac.ctrlrange_clamp && m->actuator_ctrllimited[a]) {
      ctrl = std::clamp(ctrl, m->actuator_ctrlrange[2 * a], m->actuator_ctrlrange[2 * a + 1]);
    }
    d->ctrl[a] = ctrl;
    const double tau_applied = ctrl * gear_[j];
    torque_record_.commanded[j] = tau_cmd;
    torque_record_.applied[j] = tau_applied;
    torque_record_.commanded_max_abs[j] =
        std::max(torque_record_.commanded_max_abs[j], std::abs(tau_cmd));
    if (std::abs(tau_applied - tau_cmd) > 1e-9) torque_record_.saturated[j] = true;
  }
}

void MujocoPlant::DriveSeesaw(double t) {
  if (seesaw_mocap_ < 0) return;
  mjData* d = data_.get();
  const double angle =
      seesaw_->amplitude * std::sin(2.0 * std::numbers::pi * seesaw_->frequency_hz * t);
  const Vec3 axis = seesaw_->axis_W.normalized();
  for (int k = 0; k < 3; ++k) d->mocap_pos[3 * seesaw_mocap_ + k] = seesaw_->pivot_W[k];
  d->mocap_quat[4 * seesaw_mocap_] = std::cos(0.5 * angle);
  for (int k = 0; k < 3; ++k) {
    d->mocap_quat[4 * seesaw_mocap_ + 1 + k] = std::sin(0.5 * angle) * axis[k];
  }
}

void MujocoPlant::CheckDivergence() const {
  // MuJoCo resets the data itself on bad qpos/qvel/qacc and only warns: make it an error
  const mjData* d = data_.get();
  if (d->warning[mjWARN_BADQPOS].number > warning_count_[0] ||
      d->warning[mjWARN_BADQVEL].number > warning_count_[1] ||
      d->warning[mjWARN_BADQACC].number > warning_count_[2]) {
    throw MujocoError("MuJoCo simulation diverged (bad qpos/qvel/qacc) at tick " +
                      std::to_string(tick_) + "; MuJoCo reset the data");
  }
}

void MujocoPlant::RecoverFromError() {
  // SPEC section 13: after an error from mju_user_error, reset the mjData before reuse
  mjData* d = data_.get();
  mj_resetData(model_.get(), d);
  try {
    mj_forward(model_.get(), d);
  } catch (const MujocoError&) {
    // the data stays reset; Advance() reports false until Reset()
  }
  failed_ = true;
}

// ---------------------------------------------------------------- sensors

JointVector MujocoPlant::true_q() const {
  JointVector q = JointVector::Zero();
  for (int j = 0; j < num_joints_; ++j) q[j] = data_->qpos[qpos_adr_[j]];
  return q;
}

JointVector MujocoPlant::true_qd() const {
  JointVector qd = JointVector::Zero();
  for (int j = 0; j < num_joints_; ++j) qd[j] = data_->qvel[dof_adr_[j]];
  return qd;
}

void MujocoPlant::UpdateSensors() {
  const mjModel* m = model_.get();
  const mjData* d = data_.get();
  const double dt = config_.control_period;
  sensors_.time = d->time;
  sensors_.num_joints = num_joints_;
  ComputeGroundTruth(&truth_);
  const robot::GroundTruth& truth = truth_;

  // IMU: gyro and specific force in B (the trunk frame); orientation only from the opt-in
  // orientation sensor
  robot::ImuReading& imu = sensors_.imu;
  imu.gyro_B = truth.w_B;
  // specific force: the mean over the last tick, (v_IMU(t) - v_IMU(t - dt)) / dt - g, as a real
  // IMU delivers it (its samples integrate the acceleration between outputs: delta velocity,
  // anti-aliasing); a point sample of MuJoCo's acceleration would alias the foot impacts,
  // which last a physics substep, into velocity errors of 0.1 m/s. The first sample after a
  // reset is the instantaneous acceleration.
  const int imu_obj = imu_site_ >= 0 ? mjOBJ_SITE : mjOBJ_XBODY;
  const int imu_id = imu_site_ >= 0 ? imu_site_ : trunk_body_;
  mjtNum vel[6];  // [angular; linear] at the IMU point, world orientation
  mj_objectVelocity(m, d, imu_obj, imu_id, vel, 0);
  const Vec3 v_imu_W(vel[3], vel[4], vel[5]);
  Vec3 f_W;
  if (imu_have_prev_) {
    f_W = (v_imu_W - imu_v_prev_W_) / dt -
          Vec3(m->opt.gravity[0], m->opt.gravity[1], m->opt.gravity[2]);
  } else {
    mjtNum acc[6];  // [angular; linear], world orientation, includes -gravity
    mj_objectAcceleration(m, d, imu_obj, imu_id, acc, 0);
    f_W = Vec3(acc[3], acc[4], acc[5]);
  }
  imu_v_prev_W_ = v_imu_W;
  imu_have_prev_ = true;
  const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R_WB(
      d->xmat + 9 * trunk_body_);
  imu.accel_B.noalias() = R_WB.transpose() * f_W;
  imu_noise_.Apply(dt, &imu);
  imu_noise_.MeasureOrientation(truth.quat_WB, &sensors_.orientation);

  // encoders and torques
  encoders_.Measure(true_q(), true_qd(), dt, &sensors_.joints.q, &sensors_.joints.qd);
  sensors_.joints.tau = torque_record_.applied;

  // VIO
  vio_.Update(tick_, truth.p_WB, truth.quat_WB, truth.v_WB, &sensors_.vio);
}

void MujocoPlant::ComputeGroundTruth(robot::GroundTruth* truth) {
  const mjModel* m = model_.get();
  const mjData* d = data_.get();
  truth->valid = true;
  truth->payload_mass = payloads_.held_mass(m);
  if (payloads_.held() >= 0) {
    const int b = payloads_.body(payloads_.held());
    truth->p_WO = Vec3(d->xpos[3 * b], d->xpos[3 * b + 1], d->xpos[3 * b + 2]);
  }
  const mjtNum* qpos = d->qpos + trunk_qpos_;
  const mjtNum* qvel = d->qvel + trunk_dof_;
  truth->p_WB = Vec3(qpos[0], qpos[1], qpos[2]);
  truth->quat_WB = Vec4(qpos[3], qpos[4], qpos[5], qpos[6]).normalized();
  // free joint: qvel[0:3] linear velocity in W, qvel[3:6] angular velocity in B
  truth->v_WB = Vec3(qvel[0], qvel[1], qvel[2]);
  truth->w_B = Vec3(qvel[3], qvel[4], qvel[5]);
  const mjtNum* com = d->subtree_com + 3 * trunk_body_;
  const mjtNum* vcom = d->subtree_linvel + 3 * trunk_body_;
  truth->p_WC = Vec3(com[0], com[1], com[2]);
  truth->v_WC = Vec3(vcom[0], vcom[1], vcom[2]);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const mjtNum* p = d->site_xpos + 3 * foot_site_[leg];
    truth->p_WF[leg] = Vec3(p[0], p[1], p[2]);
    truth->foot_contact[leg] = false;
    truth->contact_force_W[leg].setZero();
    truth->contact_moment_W[leg].setZero();
  }
  truth->body_touches_ground = false;

  // contacts with the ground: force and moment of the ground on each foot, in W, about p_WF
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    const unsigned char c1 = geom_class_[c.geom1];
    const unsigned char c2 = geom_class_[c.geom2];
    unsigned char robot_class = kOther;
    double sign = 0.0;
    auto ground = [](unsigned char k) { return k == kGround || k == kLooseGround; };
    auto robot = [&](unsigned char k) { return !ground(k) && k != kOther; };
    // MuJoCo: the contact force (normal along frame row 0, from geom1 to geom2) acts on
    // geom2 with + and on geom1 with -
    unsigned char ground_class = kOther;
    if (ground(c1) && robot(c2)) {
      robot_class = c2;
      ground_class = c1;
      sign = 1.0;
    } else if (ground(c2) && robot(c1)) {
      robot_class = c1;
      ground_class = c2;
      sign = -1.0;
    } else {
      continue;
    }
    if (robot_class == kFallBody) {
      if (ground_class == kGround) truth->body_touches_ground = true;
      continue;
    }
    if (robot_class != kFootLeft && robot_class != kFootRight) continue;
    const int leg = robot_class == kFootLeft ? kLeft : kRight;
    mjtNum f[6];
    mj_contactForce(m, d, i, f);
    Vec3 force_W = Vec3::Zero();
    Vec3 torque_W = Vec3::Zero();
    for (int r = 0; r < 3; ++r) {
      const Vec3 axis(c.frame[3 * r], c.frame[3 * r + 1], c.frame[3 * r + 2]);
      force_W += f[r] * axis;
      torque_W += f[3 + r] * axis;
    }
    force_W *= sign;
    torque_W *= sign;
    const Vec3 p_contact(c.pos[0], c.pos[1], c.pos[2]);
    truth->contact_force_W[leg] += force_W;
    truth->contact_moment_W[leg] += (p_contact - truth->p_WF[leg]).cross(force_W) + torque_W;
    if (f[0] > 0.0) truth->foot_contact[leg] = true;
  }
  truth->terrain_height_below = TerrainHeightBelow(qpos);
}

double MujocoPlant::TerrainHeightBelow(const mjtNum* p_W) const {
  const mjModel* m = model_.get();
  const mjData* d = data_.get();
  const mjtNum vec[3] = {0.0, 0.0, -1.0};
  double best = -1.0;
  for (const int g : ground_geoms_) {
    double dist = -1.0;
    if (m->geom_type[g] == mjGEOM_HFIELD) {
      dist = mj_rayHfield(m, d, g, p_W, vec);
    } else if (m->geom_type[g] == mjGEOM_MESH) {
      dist = mj_rayMesh(m, d, g, p_W, vec);
    } else {
      dist = mju_rayGeom(d->geom_xpos + 3 * g, d->geom_xmat + 9 * g, m->geom_size + 3 * g, p_W,
                         vec, m->geom_type[g]);
    }
    if (dist >= 0.0 && (best < 0.0 || dist < best)) best = dist;
  }
  return best >= 0.0 ? p_W[2] - best : 0.0;
}

}  // namespace hector::sim
