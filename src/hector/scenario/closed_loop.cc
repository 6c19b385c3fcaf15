#include "hector/scenario/closed_loop.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
#include <span>

#include <mujoco/mujoco.h>

#include "hector/common/error.h"
#include "hector/common/rotation.h"
#include "hector/estimation/estimator_source.h"
#include "hector/estimation/ground_truth_source.h"
#include "hector/gait/gait_scheduler.h"
#include "hector/scenario/command_script.h"
#include "hector/scenario/payloads.h"
#include "hector/sim/terrain.h"

namespace hector::scenario {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// Log columns, declared once: the index of each column (or of the first of a group) in a row.
struct LogColumns {
  int t, com, com_v, trunk, rpy, w_B, foot[kNumLegs], contact[kNumLegs], grf[kNumLegs],
      grm[kNumLegs], cmd;
  int com_ref, com_ref_v, yaw_ref, yaw_rate_W, mpc_F[kNumLegs], mpc_M[kNumLegs], mpc_us, fsm,
      stance[kNumLegs], saturated, push, f_ext, m_ext, f_ext_used, L_legs, L_plan, m_legs,
      ground, foot_pitch, foothold[kNumLegs], mu, mu_lateral, step_recovery, cp_outside;
  int payload_mass, payload_r_o_B, payload_true_mass, payload_true_r_o_W;
  int trunk_v, est_p, est_v, est_rpy, vio_fresh, vio_age, est_slip[kNumLegs];
  int q, qd, tau_cmd, tau;
  int payload_est, payload_held, payload_p_est, payload_p_true;
  int payload_scheduled, hand[kNumArms], hand_target[kNumArms], payload_support;
};

namespace {

// the log's columns for `robot` (names carry unit and frame; joint names from the model)
void DeclareColumns(const model::RobotModel& robot, io::CsvLog* log, LogColumns* c) {
  c->t = log->AddColumn("t_s");
  c->com = log->AddColumns({"com_x_m", "com_y_m", "com_z_m"});
  c->com_v = log->AddColumns({"com_vx_mps", "com_vy_mps", "com_vz_mps"});
  c->trunk = log->AddColumns({"trunk_x_m", "trunk_y_m", "trunk_z_m"});
  c->rpy = log->AddColumns({"roll_rad", "pitch_rad", "yaw_rad"});
  c->w_B = log->AddColumns({"wx_B_radps", "wy_B_radps", "wz_B_radps"});
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const std::string s = model::kSideNames[leg];
    c->foot[leg] = log->AddColumns({s + "_foot_x_m", s + "_foot_y_m", s + "_foot_z_m"});
    c->contact[leg] = log->AddColumn(s + "_contact");
    c->grf[leg] = log->AddColumns({s + "_grf_x_N", s + "_grf_y_N", s + "_grf_z_N"});
    // the ground's moment on the foot about the foot point p_WF (W), as the MPC's mpc_*_M*
    c->grm[leg] = log->AddColumns({s + "_grm_x_Nm", s + "_grm_y_Nm", s + "_grm_z_Nm"});
  }
  c->cmd = log->AddColumns({"cmd_vx_mps", "cmd_vy_mps", "cmd_yaw_rate_radps"});
  c->com_ref = log->AddColumns({"com_ref_x_m", "com_ref_y_m", "com_ref_z_m"});
  c->com_ref_v = log->AddColumns({"com_ref_vx_mps", "com_ref_vy_mps", "com_ref_vz_mps"});
  c->yaw_ref = log->AddColumn("yaw_ref_rad");
  c->yaw_rate_W = log->AddColumn("yaw_rate_W_radps");
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const std::string s = std::string("mpc_") + model::kSideNames[leg] + "_";
    c->mpc_F[leg] = log->AddColumns({s + "Fx_N", s + "Fy_N", s + "Fz_N"});
    c->mpc_M[leg] = log->AddColumns({s + "Mx_Nm", s + "My_Nm", s + "Mz_Nm"});
    c->stance[leg] = log->AddColumn(std::string(model::kSideNames[leg]) + "_stance");
  }
  c->mpc_us = log->AddColumn("mpc_solve_us");
  c->fsm = log->AddColumn("fsm_state");
  c->saturated = log->AddColumn("saturated_joints");
  c->push = log->AddColumns({"push_fx_W_N", "push_fy_W_N", "push_fz_W_N"});
  c->f_ext = log->AddColumns({"ext_fx_W_N", "ext_fy_W_N", "ext_fz_W_N"});
  c->m_ext = log->AddColumns({"ext_mx_W_Nm", "ext_my_W_Nm", "ext_mz_W_Nm"});
  c->f_ext_used = log->AddColumn("ext_wrench_used");
  // the payload as the controller uses it (m_o, r_o from the robot CoM in B) and the truth
  c->payload_mass = log->AddColumn("payload_kg");
  c->payload_r_o_B = log->AddColumns({"payload_rx_B_m", "payload_ry_B_m", "payload_rz_B_m"});
  c->payload_true_mass = log->AddColumn("payload_true_kg");
  c->payload_true_r_o_W =
      log->AddColumns({"payload_true_rx_W_m", "payload_true_ry_W_m", "payload_true_rz_W_m"});
  // the legs' joint-motion angular momentum (control/leg_momentum_plan.h): measured, as the
  // last MPC update planned it for now, and the known moment of that update's first step
  c->L_legs = log->AddColumns({"legs_Lx_W_Nms", "legs_Ly_W_Nms", "legs_Lz_W_Nms"});
  c->L_plan = log->AddColumns({"legs_plan_Lx_W_Nms", "legs_plan_Ly_W_Nms", "legs_plan_Lz_W_Nms"});
  c->m_legs = log->AddColumns({"legs_mx_W_Nm", "legs_my_W_Nm", "legs_mz_W_Nm"});
  // the controller's ground plane (control/ground_plane.h): gradient and height under the CoM
  c->ground = log->AddColumns({"ground_dzdx", "ground_dzdy", "ground_z_m"});
  c->foot_pitch = log->AddColumns({"left_foot_pitch_rad", "right_foot_pitch_rad"});
  // where each swing foot is aimed (the controller's foothold, W), and a stance foot's position
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const std::string s = leg == kLeft ? "left" : "right";
    c->foothold[leg] =
        log->AddColumns({s + "_foothold_x_m", s + "_foothold_y_m", s + "_foothold_z_m"});
  }
  c->mu = log->AddColumn("mpc_mu");  // friction coefficient the MPC planned with (along the soles)
  c->mu_lateral = log->AddColumn("mpc_mu_lateral");  // ... and across them
  c->step_recovery = log->AddColumn("step_recovery");  // stepping to recover (0/1)
  c->cp_outside = log->AddColumn("cp_outside_m");  // capture point outside the support
  // the trunk state the controller ran on (the estimator's, or the truth read at the tick's
  // start with ground truth), the true trunk velocity, the VIO samples and the slip flags
  c->trunk_v = log->AddColumns({"trunk_vx_W_mps", "trunk_vy_W_mps", "trunk_vz_W_mps"});
  c->est_p = log->AddColumns({"est_trunk_x_m", "est_trunk_y_m", "est_trunk_z_m"});
  c->est_v = log->AddColumns({"est_trunk_vx_W_mps", "est_trunk_vy_W_mps", "est_trunk_vz_W_mps"});
  c->est_rpy = log->AddColumns({"est_roll_rad", "est_pitch_rad", "est_yaw_rad"});
  c->vio_fresh = log->AddColumn("vio_fresh");
  c->vio_age = log->AddColumn("est_vio_age_s");
  for (int leg = 0; leg < kNumLegs; ++leg) {
    c->est_slip[leg] = log->AddColumn(std::string("est_") + model::kSideNames[leg] + "_slip");
  }
  // per joint, in the joint order of robot_interface.h
  const auto per_joint = [&](const char* prefix, const char* unit) {
    std::vector<std::string> names;
    for (int j = 0; j < robot.num_joints(); ++j) {
      names.push_back(prefix + model::JointOf(robot, j).joint_name + unit);
    }
    return log->AddColumns(names);
  };
  c->q = per_joint("q_", "_rad");
  c->qd = per_joint("qd_", "_radps");
  c->tau_cmd = per_joint("tau_cmd_", "_Nm");
  c->tau = per_joint("tau_", "_Nm");
  // the payload (issue #15 item 4): the plant's held mass and the controller's online
  // estimate from the arm torques, its pick detection and the load's CoM from the trunk
  // origin in B, estimated and true (NaN when nothing is held)
  c->payload_est = log->AddColumn("payload_mass_est_kg");
  c->payload_held = log->AddColumn("payload_held_est");
  c->payload_p_est = log->AddColumns({"payload_x_B_est_m", "payload_y_B_est_m", "payload_z_B_est_m"});
  c->payload_p_true = log->AddColumns({"payload_x_B_m", "payload_y_B_m", "payload_z_B_m"});
  // the mass of the scenario's load schedule (what the controller uses with payload_source
  // scenario; 0 when nothing is scheduled), the hands from the trunk origin in B (the plant's
  // hand sites) and their targets after the reach clamp (the controller's; NaN without arms
  // and outside balance and walking, where the arms hold a joint pose)
  c->payload_scheduled = log->AddColumn("payload_scheduled_kg");
  for (int arm = 0; arm < kNumArms; ++arm) {
    const std::string s = std::string("hand_") + model::kSideNames[arm] + "_";
    c->hand[arm] = log->AddColumns({s + "x_B_m", s + "y_B_m", s + "z_B_m"});
  }
  for (int arm = 0; arm < kNumArms; ++arm) {
    const std::string s = std::string("hand_") + model::kSideNames[arm] + "_target_";
    c->hand_target[arm] = log->AddColumns({s + "x_B_m", s + "y_B_m", s + "z_B_m"});
  }
  // the scene's vertical contact force on the held payload (a table it still touches)
  c->payload_support = log->AddColumn("payload_support_z_W_N");
}

// the held payload's centre from the trunk origin in B (ground truth; NaN when none is held)
Vec3 TruePayloadInTrunk(const robot::GroundTruth& truth) {
  if (!(truth.payload_mass > 0.0)) return Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
  const Mat3 R_WB = RotationFromQuat(truth.quat_WB(0), truth.quat_WB(1), truth.quat_WB(2),
                                     truth.quat_WB(3));
  return R_WB.transpose() * (truth.p_WO - truth.p_WB);
}

void Put3(std::span<double> row, int at, const Vec3& v) {
  row[at] = v.x();
  row[at + 1] = v.y();
  row[at + 2] = v.z();
}

// the state source named by the scenario (SPEC section 9); ground truth only when asked for
std::unique_ptr<estimation::StateSource> MakeStateSource(
    const ControlConfig& control, const estimation::EstimatorConfig& estimator,
    const model::RobotModel& robot, double control_period, const InitialPose& pose,
    const robot::GroundTruth* truth) {
  if (control.state_source == estimation::StateSourceKind::kGroundTruth) {
    if (truth == nullptr) {
      throw ConfigError("control.state_source", 0, "state_source",
                        "ground_truth needs the simulator in the same process (across the "
                        "hardware link use estimator)");
    }
    return std::make_unique<estimation::GroundTruthSource>(truth);
  }
  // the estimator starts at the robot's initial pose, at rest: where it was placed (the start
  // frame on hardware)
  auto source = std::make_unique<estimation::EstimatorSource>(robot, estimator, control_period);
  source->Reset(pose.time, pose.p_WB,
                RotationFromQuat(pose.quat_WB(0), pose.quat_WB(1), pose.quat_WB(2),
                                 pose.quat_WB(3)),
                pose.q);
  return source;
}

// ticks the per-tick records hold: the run's duration in control periods, plus the first
int MaxTicks(const RunConfig& config, const ClosedLoopOptions& options) {
  const double duration =
      options.max_duration_s > 0.0 ? options.max_duration_s : config.scenario.duration_s;
  return static_cast<int>(std::llround(duration / config.sim.control_period)) + 1;
}

// the metrics sample of the plant's state after Advance() (ground truth; SPEC section 10):
// CoM, trunk pose and yaw rate, feet and contacts, the largest commanded torque as a fraction
// of peak_torque (per joint, N m) and whether a joint saturated; cmd_* are left to the caller
MetricsSample GroundTruthSample(const sim::MujocoPlant& plant, const JointVector& peak_torque) {
  const robot::GroundTruth& truth = plant.ground_truth();
  const sim::TorqueRecord& torques = plant.torque_record();
  const Mat3 R_WB = RotationFromQuat(truth.quat_WB(0), truth.quat_WB(1), truth.quat_WB(2),
                                     truth.quat_WB(3));
  const Vec3 rpy = EulerZyxFromRotation(R_WB);
  MetricsSample s;
  s.t = plant.time();
  s.p_WC = truth.p_WC;
  s.p_WB = truth.p_WB;
  s.roll = rpy.x();
  s.pitch = rpy.y();
  s.yaw = rpy.z();
  s.yaw_rate_W = (R_WB * truth.w_B).z();
  s.p_WF = truth.p_WF;
  s.contact = truth.foot_contact;
  s.ground_force_z = truth.contact_force_W[kLeft].z() + truth.contact_force_W[kRight].z();
  const sim::PayloadSet& payloads = plant.payloads();
  if (payloads.held() >= 0) {
    s.payload_support_z = payloads.ContactForce(plant.model(), plant.data(), payloads.held()).z();
  }
  for (int j = 0; j < plant.num_joints(); ++j) {
    s.max_torque_fraction =
        std::max(s.max_torque_fraction, torques.commanded_max_abs(j) / peak_torque(j));
  }
  s.saturated = torques.num_saturated() > 0;
  return s;
}

}  // namespace

std::string RobotModelFile(const ScenarioConfig& scenario) {
  return scenario.model_file.empty()
             ? "hector_" + std::string(EnumToName(scenario.robot)) + ".xml"
             : scenario.model_file;
}

std::unique_ptr<sim::MujocoPlant> BuildScenarioPlant(const RunConfig& config) {
  const ScenarioConfig& sc = config.scenario;
  sim::SimConfig sim_config = config.sim;
  if (sc.seed != 0) sim_config.seed = sc.seed;
  const std::string robot_file = RobotModelFile(sc);
  auto plant = std::make_unique<sim::MujocoPlant>(
      sim::BuildScene(sc.terrain, robot_file, "", PayloadSpecs(sc.payloads)), sim_config);
  plant->SetDisturbances(sc.disturbances);
  // initial state: keyframe, then the offset and heading
  plant->Reset(std::string(EnumToName(sc.initial.keyframe)));
  if (sc.initial.position.norm() > 0.0 || sc.initial.yaw != 0.0) {
    const robot::GroundTruth& t0 = plant->ground_truth();
    const Quat q_yaw(Eigen::AngleAxisd(sc.initial.yaw, Vec3::UnitZ()));
    const Quat q0(t0.quat_WB(0), t0.quat_WB(1), t0.quat_WB(2), t0.quat_WB(3));
    const Quat q = q_yaw * q0;
    plant->Reset(plant->true_q(), t0.p_WB + sc.initial.position,
                 Vec4(q.w(), q.x(), q.y(), q.z()));
  }
  return plant;
}

InitialPose PoseOf(const sim::MujocoPlant& plant) {
  InitialPose pose;
  pose.time = plant.time();
  pose.p_WB = plant.ground_truth().p_WB;
  pose.quat_WB = plant.ground_truth().quat_WB;
  pose.q = plant.true_q();
  return pose;
}

control::OperatorCommand ScriptCommand(const ScenarioConfig& scenario, double t) {
  const Command cmd = CommandAt(scenario.control.commands, t);
  control::OperatorCommand op;
  op.vx = cmd.vx;
  op.vy = cmd.vy;
  op.yaw_rate = cmd.yaw_rate;
  op.height = cmd.height;
  if (cmd.gait) op.gait = *cmd.gait;
  return op;
}

control::ArmCommand ScriptArmCommand(const ScenarioConfig& scenario,
                                     const std::array<Vec3, kNumArms>& p_nominal_B, double t) {
  control::ArmCommand arm_command;
  for (int arm = 0; arm < kNumArms; ++arm) {
    const HandTarget h = HandTargetAt(scenario.control.commands, arm, p_nominal_B[arm], t);
    arm_command.active[arm] = h.scripted;
    arm_command.p_BE[arm] = h.p_BE;
    arm_command.v_BE[arm] = h.v_BE;
  }
  return arm_command;
}

void ValidateHandTargets(const std::vector<CommandEntry>& entries,
                         const control::ArmController* arms, const std::string& file) {
  for (std::size_t i = 0; i < entries.size(); ++i) {
    for (int arm = 0; arm < kNumArms; ++arm) {
      const std::optional<Vec3>& p = arm == kLeft ? entries[i].hands.left : entries[i].hands.right;
      if (!p) continue;
      const std::string key = "control.commands[" + std::to_string(i) + "].hands." +
                              (arm == kLeft ? "left" : "right");
      if (arms == nullptr) throw ConfigError(file, 0, key, "the robot form has no arms");
      const double distance = (*p - arms->ShoulderPosition(arm)).norm();
      if (distance > arms->max_reach(arm) + kMaxReachExcess) {
        throw ConfigError(file, 0, key,
                          "out of reach: " + std::to_string(distance) +
                              " m from the shoulder, the arm reaches " +
                              std::to_string(arms->max_reach(arm)) + " m");
      }
    }
  }
}

// ---- the controller's half ----

ControlSide::ControlSide(const RunConfig& config, const model::RobotModel& robot,
                         double control_period, const InitialPose& pose,
                         const robot::GroundTruth* truth, const ClosedLoopOptions& options)
    : config_(config),
      state_source_(MakeStateSource(config.scenario.control, config.estimator, robot,
                                    control_period, pose, truth)) {
  const ScenarioConfig& sc = config_.scenario;
  estimator_ = dynamic_cast<estimation::EstimatorSource*>(state_source_.get());
  // controller: the PD fixture, or the product controller on the robot model
  fixture_ = std::make_unique<control::StandPdController>(robot.q_nominal, robot.num_joints(),
                                                          config_.fixture);
  if (config_.use_fixture) return;
  controller_ = std::make_unique<control::HectorController>();
  controller_->Setup(robot, config_.controller, config_.mpc, config_.gains, config_.gaits,
                     control_period);
  // the payloads: the scenario's schedule, or (payload_source: estimated) nothing but the
  // controller's own estimate; the plant holds the scenario's bodies either way
  if (sc.control.payload_source == control::PayloadSource::kEstimated) {
    controller_->SetPayloadSource(control::PayloadSource::kEstimated);
  } else {
    controller_->SetLoadSchedule(LoadScheduleOf(sc.payloads, robot.has_arms));
  }
  // hand targets: checked against the arms' reach; unnamed hands hold the nominal pose
  ValidateHandTargets(sc.control.commands, controller_->arms(), sc.name);
  if (controller_->arms() != nullptr) {
    for (int arm = 0; arm < kNumArms; ++arm) {
      hand_nominal_B_[arm] =
          controller_->arms()->HandPosition(arm, model::ArmJointsOf(robot.q_nominal, arm));
    }
  }
  if (!options.dump_qp_dir.empty()) {
    std::error_code ec;
    fs::create_directories(options.dump_qp_dir, ec);
    if (ec) {
      throw ConfigError(options.dump_qp_dir, 0, "--dump-qp", "cannot create: " + ec.message());
    }
    controller_->SetQpDumpFolder(options.dump_qp_dir);
  }
  if (options.record) mpc_us_.reserve(static_cast<std::size_t>(MaxTicks(config_, options)));
}

ControlSide::~ControlSide() = default;

void ControlSide::SetOperatorCommand(const control::OperatorCommand& command) {
  command_in_ = command;
  external_command_ = true;
}

void ControlSide::ResetStateSource(const InitialPose& pose) {
  if (estimator_ == nullptr) return;
  estimator_->Reset(pose.time, pose.p_WB,
                    RotationFromQuat(pose.quat_WB(0), pose.quat_WB(1), pose.quat_WB(2),
                                     pose.quat_WB(3)),
                    pose.q);
}

bool ControlSide::Compute(const robot::Sensors& sensors, robot::JointCommand* command,
                          TickInfo* info) {
  // the state the controller is given
  const estimation::FootContactHint contact =
      controller_ != nullptr ? controller_->contact_hint() : estimation::FootContactHint{};
  if (!state_source_->Update(sensors, contact, &base_)) {
    stop_reason_ = state_source_->failure();
    return false;
  }
  // command input: the script, or the external command
  if (!external_command_) command_in_ = ScriptCommand(config_.scenario, sensors.time);

  // controller
  const auto t0 = Clock::now();
  if (controller_ != nullptr) {
    controller_->SetCommand(command_in_);
    controller_->SetArmCommand(ScriptArmCommand(config_.scenario, hand_nominal_B_, sensors.time));
    controller_->Compute(sensors, base_, command);
  } else {
    fixture_->Compute(sensors, command);
  }
  info->control_s = std::chrono::duration<double>(Clock::now() - t0).count();
  if (controller_ != nullptr) {
    const control::ControllerTelemetry& tm = controller_->telemetry();
    if (tm.mpc_updates != mpc_updates_seen_) {
      mpc_updates_seen_ = tm.mpc_updates;
      info->mpc_updated = true;
      info->mpc_s = tm.mpc_solve_s;
      if (mpc_us_.size() < mpc_us_.capacity()) {
        mpc_us_.push_back(static_cast<float>(tm.mpc_solve_s * 1e6));
      }
    }
  }
  return true;
}

// ---- the plant's half ----

namespace {

// linear velocity [m/s, W] of body b's origin
Vec3 BodyVelocity(const mjModel* m, const mjData* d, int b) {
  mjtNum v6[6];
  mj_objectVelocity(m, d, mjOBJ_BODY, b, v6, 0);
  return Vec3(v6[3], v6[4], v6[5]);
}

std::string GeomName(const mjModel* m, int g) {
  if (g < 0) return "";
  const char* name = mj_id2name(m, mjOBJ_GEOM, g);
  return name != nullptr ? name : "geom_" + std::to_string(g);
}

}  // namespace

ScenarioMetrics PlantSide::ComputeMetrics() const {
  ScenarioMetrics metrics = recorder_.Finish();
  const sim::PayloadSet& set = plant_->payloads();
  const mjModel* m = plant_->model();
  const mjData* d = plant_->data();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto horizontal = [](const Vec3& a, const Vec3& b) { return (a - b).head<2>().norm(); };
  for (int i = 0; i < set.size(); ++i) {
    const sim::PayloadOutcome& o = set.outcome(i);
    PayloadMetrics p;
    p.picked = set.picked(i);
    p.released = o.released;
    p.release_time = o.released ? o.t_release : nan;
    p.release_point = o.released ? o.p_release_W : Vec3::Constant(nan);
    p.release_speed = o.released ? o.v_release_W.norm() : nan;
    p.hands_speed = o.released ? o.v_hands_release_W.norm() : nan;
    p.landed = o.landed;
    p.landing_time = o.landed ? o.t_land : nan;
    p.landing_point = o.landed ? o.p_land_W : Vec3::Constant(nan);
    p.landing_on = o.landed ? GeomName(m, o.land_geom) : "";
    p.landing_distance_release = o.landed ? horizontal(o.p_land_W, o.p_release_W) : nan;
    p.landing_distance_trunk = o.landed ? horizontal(o.p_land_W, o.p_trunk_release_W) : nan;
    const int b = set.body(i);
    p.final_position = Vec3(d->xpos[3 * b], d->xpos[3 * b + 1], d->xpos[3 * b + 2]);
    const int touched = set.TouchedGeom(m, d, i);
    p.rests_on = GeomName(m, touched);
    Vec3 v_rel = BodyVelocity(m, d, b);
    if (touched >= 0) v_rel -= BodyVelocity(m, d, m->geom_bodyid[touched]);
    p.final_speed_relative = v_rel.norm();
    if (p.picked) {
      p.grasp_offset_B = o.grasp_offset_B;
      const PayloadConfig& entry = config_.scenario.payloads[static_cast<std::size_t>(i)];
      p.ground_force = recorder_.GroundForceRise(entry.t_pick, entry.t_drop);
    }
    metrics.payloads.push_back(p);
  }
  return metrics;
}

PlantSide::PlantSide(const RunConfig& config, const ClosedLoopOptions& options)
    : config_(config),
      options_(options),
      plant_(BuildScenarioPlant(config)),
      recorder_(config.scenario, options.record ? MaxTicks(config, options) : 1) {
  const model::RobotModel& robot = plant_->robot_model();
  for (int j = 0; j < robot.num_joints(); ++j) {
    peak_torque_(j) = model::JointLimitsOf(robot, j).tau_max;
  }
  load_schedule_ = LoadScheduleOf(config_.scenario.payloads, robot.has_arms);
  if (robot.has_arms) {
    for (int arm = 0; arm < kNumArms; ++arm) {
      hand_sites_[arm] = mj_name2id(plant_->model(), mjOBJ_SITE,
                                    model::SidedName(arm, "hand").c_str());
    }
  }
  // the log: header now, rows from the first tick on
  if (options_.record && !options_.log_path.empty()) {
    columns_ = std::make_unique<LogColumns>();
    DeclareColumns(robot, &log_, columns_.get());
    log_.Open(options_.log_path, options_.log_capacity_rows);
    if (options_.row_sink != nullptr) options_.row_sink->Begin(log_.columns());
  }
}

PlantSide::~PlantSide() = default;

void PlantSide::ReadSensors(robot::Sensors* sensors) {
  plant_->ReadSensors(&sensors_);
  truth_at_read_ = plant_->ground_truth();  // for the estimator's metrics (copy, no heap)
  *sensors = sensors_;
}

bool PlantSide::Advance(const robot::JointCommand& command,
                        const control::OperatorCommand& command_in, const ControlSide* control) {
  plant_->WriteCommand(command);
  if (!plant_->Advance()) return false;
  if (options_.record) Record(command_in, control);
  ++tick_;
  return true;
}

void PlantSide::CloseLog() noexcept {
  if (log_.is_open()) log_.Close();
}

// ---- both, in one process ----

ClosedLoop::ClosedLoop(const RunConfig& config, const ClosedLoopOptions& options)
    : config_(config), plant_side_(std::make_unique<PlantSide>(config, options)) {
  const sim::MujocoPlant& plant = plant_side_->plant();
  control_ = std::make_unique<ControlSide>(config_, plant.robot_model(), plant.control_period(),
                                           PoseOf(plant), &plant.ground_truth(), options);
}

ClosedLoop::~ClosedLoop() = default;

TickInfo ClosedLoop::Step() {
  TickInfo info;
  plant_side_->ReadSensors(&sensors_);
  if (!control_->Compute(sensors_, &command_, &info)) {
    info.ok = false;
    stop_reason_ = control_->stop_reason();
    return info;
  }
  if (!plant_side_->Advance(command_, control_->operator_command(), control_.get())) {
    info.ok = false;
    stop_reason_ = "the plant stopped (simulation error)";
  }
  return info;
}

void PlantSide::Record(const control::OperatorCommand& command_in,
                       const ControlSide* control) {
  // judge the state reached at the end of this tick, on ground truth
  const sim::MujocoPlant& plant = *plant_;
  const robot::GroundTruth& truth = plant.ground_truth();
  const sim::TorqueRecord& torques = plant.torque_record();
  MetricsSample s = GroundTruthSample(plant, peak_torque_);
  s.cmd_vx = command_in.vx;
  s.cmd_vy = command_in.vy;
  s.cmd_yaw_rate = command_in.yaw_rate;
  // the controller's state and estimate: only with the controller in this process
  const control::HectorController* controller =
      control != nullptr ? control->controller() : nullptr;
  const estimation::EstimatorSource* estimator =
      control != nullptr ? control->estimator() : nullptr;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  estimation::BaseState base;
  base.p_WB.setConstant(nan);
  base.v_WB.setConstant(nan);
  base.R_WB.setConstant(nan);
  if (control != nullptr) base = control->base_state();
  if (estimator != nullptr) {
    // the estimate of this tick against the truth its sensors were read at
    const robot::GroundTruth& at_read = truth_at_read_;
    const Mat3 R_true = RotationFromQuat(at_read.quat_WB(0), at_read.quat_WB(1),
                                         at_read.quat_WB(2), at_read.quat_WB(3));
    s.has_estimate = true;
    s.est_p_WB = base.p_WB;
    s.true_p_WB = at_read.p_WB;
    s.est_v_err_W = base.v_WB - at_read.v_WB;
    s.est_rpy_err = EulerZyxFromRotation(R_true.transpose() * base.R_WB);
  }
  s.payload_mass_true = truth.payload_mass;
  const bool has_payload_estimate = controller != nullptr && controller->model().has_arms;
  const Vec3 p_BO_true = TruePayloadInTrunk(truth);
  if (has_payload_estimate) {
    const control::PayloadEstimate& pe = controller->telemetry().payload_estimate;
    s.payload_mass_est = pe.mass;
    s.payload_offset_err = (pe.p_BO - p_BO_true).norm();
  }
  recorder_.Record(s, truth);

  if (columns_ == nullptr || tick_ % config_.scenario.log_decimation != 0) return;
  const LogColumns& col = *columns_;
  std::span<double> row = log_.AppendRow();
  row[col.t] = s.t;
  Put3(row, col.com, truth.p_WC);
  Put3(row, col.com_v, truth.v_WC);
  Put3(row, col.trunk, truth.p_WB);
  Put3(row, col.rpy, Vec3(s.roll, s.pitch, s.yaw));
  Put3(row, col.w_B, truth.w_B);
  row[col.payload_true_mass] = truth.payload_mass;
  Put3(row, col.payload_true_r_o_W,
       truth.payload_mass > 0.0 ? Vec3(truth.p_WO - truth.p_WC) : Vec3::Zero());
  for (int leg = 0; leg < kNumLegs; ++leg) {
    Put3(row, col.foot[leg], truth.p_WF[leg]);
    row[col.contact[leg]] = truth.foot_contact[leg] ? 1.0 : 0.0;
    Put3(row, col.grf[leg], truth.contact_force_W[leg]);
    Put3(row, col.grm[leg], truth.contact_moment_W[leg]);
  }
  Put3(row, col.cmd, Vec3(command_in.vx, command_in.vy, command_in.yaw_rate));
  if (controller != nullptr) {
    const control::ControllerTelemetry& tm = controller->telemetry();
    Put3(row, col.com_ref, tm.p_ref_W);
    Put3(row, col.com_ref_v, tm.v_ref_W);
    row[col.yaw_ref] = tm.yaw_ref;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      Put3(row, col.mpc_F[leg], tm.wrench_W.segment<3>(3 * leg));
      Put3(row, col.mpc_M[leg], tm.wrench_W.segment<3>(6 + 3 * leg));
      row[col.stance[leg]] = tm.stance[leg] ? 1.0 : 0.0;
    }
    row[col.mpc_us] = tm.mpc_solve_s * 1e6;
    row[col.fsm] = static_cast<double>(tm.state);
    Put3(row, col.f_ext, tm.f_ext_W);
    Put3(row, col.m_ext, tm.m_ext_W);
    row[col.f_ext_used] = tm.f_ext_used ? 1.0 : 0.0;
    row[col.payload_mass] = tm.payload.held ? tm.payload.mass : 0.0;
    Put3(row, col.payload_r_o_B, tm.payload.r_o_B);
    Put3(row, col.L_legs, tm.L_legs_W);
    Put3(row, col.L_plan, tm.L_legs_plan_W);
    Put3(row, col.m_legs, tm.m_legs_W);
    Put3(row, col.ground, Vec3(tm.ground_gradient.x(), tm.ground_gradient.y(), tm.ground_height));
    row[col.foot_pitch] = tm.foot_pitch[kLeft];
    row[col.foot_pitch + 1] = tm.foot_pitch[kRight];
    for (int leg = 0; leg < kNumLegs; ++leg) Put3(row, col.foothold[leg], tm.foothold_W[leg]);
    row[col.mu] = tm.mu;
    row[col.mu_lateral] = tm.mu_lateral;
    row[col.step_recovery] = tm.step_recovery ? 1.0 : 0.0;
    row[col.cp_outside] = tm.cp_outside;
  }
  Put3(row, col.trunk_v, truth.v_WB);
  Put3(row, col.est_p, base.p_WB);
  Put3(row, col.est_v, base.v_WB);
  Put3(row, col.est_rpy, control != nullptr ? EulerZyxFromRotation(base.R_WB)
                                            : Vec3::Constant(nan));
  row[col.vio_fresh] = sensors_.vio.fresh ? 1.0 : 0.0;
  row[col.vio_age] = estimator != nullptr ? estimator->estimate().vio_age_s : nan;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    row[col.est_slip[leg]] =
        estimator != nullptr ? (estimator->estimate().slipping[leg] ? 1.0 : 0.0) : nan;
  }
  row[col.yaw_rate_W] = s.yaw_rate_W;
  row[col.saturated] = torques.num_saturated();
  Put3(row, col.push, plant.disturbance_force_W());
  const JointVector q = plant.true_q();
  const JointVector qd = plant.true_qd();
  for (int j = 0; j < plant.num_joints(); ++j) {
    row[col.q + j] = q(j);
    row[col.qd + j] = qd(j);
    row[col.tau_cmd + j] = torques.commanded(j);
    row[col.tau + j] = torques.applied(j);
  }
  if (has_payload_estimate) {
    const control::PayloadEstimate& pe = controller->telemetry().payload_estimate;
    row[col.payload_est] = pe.mass;
    row[col.payload_held] = pe.held ? 1.0 : 0.0;
    Put3(row, col.payload_p_est, pe.p_BO);
  } else {
    row[col.payload_est] = row[col.payload_held] = nan;
    Put3(row, col.payload_p_est, Vec3::Constant(nan));
  }
  Put3(row, col.payload_p_true, p_BO_true);
  row[col.payload_scheduled] = load_schedule_.MassAt(s.t);
  row[col.payload_support] = s.payload_support_z;
  const Mat3 R_WB = RotationFromQuat(truth.quat_WB(0), truth.quat_WB(1), truth.quat_WB(2),
                                     truth.quat_WB(3));
  // the hand targets exist while the arms track them (the MPC states; joint PD before)
  const bool arms = controller != nullptr && controller->arms() != nullptr &&
                    (controller->telemetry().state == control::FsmState::kBalance ||
                     controller->telemetry().state == control::FsmState::kWalk);
  for (int arm = 0; arm < kNumArms; ++arm) {
    const int site = hand_sites_[arm];
    if (site >= 0) {
      const mjtNum* p = plant.data()->site_xpos + 3 * site;
      Put3(row, col.hand[arm], R_WB.transpose() * (Vec3(p[0], p[1], p[2]) - truth.p_WB));
    } else {
      Put3(row, col.hand[arm], Vec3::Constant(nan));
    }
    Put3(row, col.hand_target[arm],
         arms ? controller->telemetry().p_BE_des[arm] : Vec3::Constant(nan));
  }
  if (options_.row_sink != nullptr) options_.row_sink->OnRow(s.t, row);
  // keep file I/O out of most ticks: flush when half full
  if (log_.buffered_rows() * 2 > log_.capacity_rows()) log_.Flush();
}

MpcStats ControlSide::ComputeMpcStats() const {
  MpcStats stats;
  if (controller_ == nullptr) return stats;
  stats.updates = controller_->telemetry().mpc_updates;
  stats.failures = controller_->telemetry().mpc_failures;
  if (mpc_us_.empty()) return stats;
  std::vector<float> sorted = mpc_us_;
  std::sort(sorted.begin(), sorted.end());
  const auto at = [&](double q) {
    return static_cast<double>(sorted[static_cast<std::size_t>(q * (sorted.size() - 1) + 0.5)]);
  };
  stats.median_us = at(0.5);
  stats.p99_us = at(0.99);
  stats.max_us = sorted.back();
  return stats;
}

}  // namespace hector::scenario
