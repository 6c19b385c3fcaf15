#include "hector/scenario/control_log.h"

#include <limits>

#include "hector/common/error.h"
#include "hector/common/rotation.h"
#include "hector/control/hector_controller.h"

namespace hector::scenario {
namespace {

void Put3(std::span<double> row, int at, const Vec3& v) {
  row[at] = v.x();
  row[at + 1] = v.y();
  row[at + 2] = v.z();
}

}  // namespace

ControlLog::ControlLog(const model::RobotModel& robot, const std::string& path,
                       LogRowSink* sink, int decimation)
    : num_joints_(robot.num_joints()), decimation_(decimation), sink_(sink) {
  HECTOR_DEMAND(decimation >= 1);
  io::CsvLog& log = log_;
  t_ = log.AddColumn("t_s");
  fsm_ = log.AddColumn("fsm_state");
  cmd_ = log.AddColumns({"cmd_vx_mps", "cmd_vy_mps", "cmd_yaw_rate_radps"});
  est_p_ = log.AddColumns({"est_trunk_x_m", "est_trunk_y_m", "est_trunk_z_m"});
  est_v_ = log.AddColumns({"est_trunk_vx_W_mps", "est_trunk_vy_W_mps", "est_trunk_vz_W_mps"});
  est_rpy_ = log.AddColumns({"est_roll_rad", "est_pitch_rad", "est_yaw_rad"});
  est_w_ = log.AddColumns({"est_wx_W_radps", "est_wy_W_radps", "est_wz_W_radps"});
  gyro_ = log.AddColumns({"imu_gyro_x_B_radps", "imu_gyro_y_B_radps", "imu_gyro_z_B_radps"});
  accel_ = log.AddColumns({"imu_accel_x_B_mps2", "imu_accel_y_B_mps2", "imu_accel_z_B_mps2"});
  vio_fresh_ = log.AddColumn("vio_fresh");
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const std::string s = std::string("mpc_") + model::kSideNames[leg] + "_";
    mpc_F_[leg] = log.AddColumns({s + "Fx_N", s + "Fy_N", s + "Fz_N"});
    mpc_M_[leg] = log.AddColumns({s + "Mx_Nm", s + "My_Nm", s + "Mz_Nm"});
    stance_[leg] = log.AddColumn(std::string(model::kSideNames[leg]) + "_stance");
  }
  mpc_us_ = log.AddColumn("mpc_solve_us");
  mpc_status_ = log.AddColumn("mpc_status");
  stale_ = log.AddColumn("state_stale_ticks");
  saturated_ = log.AddColumn("saturated_joints");
  f_ext_ = log.AddColumns({"ext_fx_W_N", "ext_fy_W_N", "ext_fz_W_N"});
  const auto per_joint = [&](const char* prefix, const char* unit) {
    std::vector<std::string> names;
    for (int j = 0; j < robot.num_joints(); ++j) {
      names.push_back(prefix + model::JointOf(robot, j).joint_name + unit);
    }
    return log.AddColumns(names);
  };
  q_ = per_joint("q_", "_rad");
  qd_ = per_joint("qd_", "_radps");
  tau_ff_ = per_joint("tau_ff_", "_Nm");
  tau_cmd_ = per_joint("tau_cmd_", "_Nm");
  if (!path.empty()) {
    log.Open(path);
  } else {
    row_.assign(static_cast<std::size_t>(log.num_columns()),
                std::numeric_limits<double>::quiet_NaN());
  }
  if (sink_ != nullptr) sink_->Begin(log.columns());
}

void ControlLog::Append(const robot::Sensors& sensors, const ControlSide& control,
                        const robot::JointCommand& command) {
  if (ticks_++ % decimation_ != 0) return;
  std::span<double> row;
  if (log_.is_open()) {
    row = log_.AppendRow();
  } else {
    row = std::span<double>(row_);
    std::fill(row.begin(), row.end(), std::numeric_limits<double>::quiet_NaN());
  }
  row[t_] = sensors.time;
  const control::OperatorCommand& op = control.operator_command();
  row[cmd_] = op.vx;
  row[cmd_ + 1] = op.vy;
  row[cmd_ + 2] = op.yaw_rate;
  const estimation::BaseState& base = control.base_state();
  Put3(row, est_p_, base.p_WB);
  Put3(row, est_v_, base.v_WB);
  Put3(row, est_rpy_, EulerZyxFromRotation(base.R_WB));
  Put3(row, est_w_, base.w_W);
  Put3(row, gyro_, sensors.imu.gyro_B);
  Put3(row, accel_, sensors.imu.accel_B);
  row[vio_fresh_] = sensors.vio.fresh ? 1.0 : 0.0;
  if (const control::HectorController* c = control.controller(); c != nullptr) {
    const control::ControllerTelemetry& tm = c->telemetry();
    row[fsm_] = static_cast<double>(tm.state);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      Put3(row, mpc_F_[leg], tm.wrench_W.segment<3>(3 * leg));
      Put3(row, mpc_M_[leg], tm.wrench_W.segment<3>(6 + 3 * leg));
      row[stance_[leg]] = tm.stance[leg] ? 1.0 : 0.0;
    }
    row[mpc_us_] = tm.mpc_solve_s * 1e6;
    row[mpc_status_] = tm.mpc_status;
    row[stale_] = static_cast<double>(c->stale_ticks());
    row[saturated_] = tm.limits.num_saturated;
    Put3(row, f_ext_, tm.f_ext_W);
  }
  for (int j = 0; j < num_joints_; ++j) {
    row[q_ + j] = sensors.joints.q(j);
    row[qd_ + j] = sensors.joints.qd(j);
    row[tau_ff_ + j] = command.tau_ff(j);
    // what the motor-side PD makes of the command at the measured state
    row[tau_cmd_ + j] = command.tau_ff(j) + command.kp(j) * (command.q_des(j) - sensors.joints.q(j)) +
                        command.kd(j) * (command.qd_des(j) - sensors.joints.qd(j));
  }
  if (sink_ != nullptr) sink_->OnRow(sensors.time, row);
}

}  // namespace hector::scenario
