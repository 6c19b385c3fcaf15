// The controller side's own log (`hector control`, SPEC section 12): what a controller that
// talks to a robot over a link knows, with no ground truth: the sensors it read, the state
// estimate, the operator command, the state machine, the MPC's wrenches and the joint command
// it sent. Column names follow the run log's (closed_loop.cc) where the quantity is the same
// (est_trunk_x_m, cmd_vx_mps, mpc_left_Fz_N, fsm_state, q_<joint>_rad, ...), so the same tools
// read both. Rows go to a CSV file (io::CsvLog, no heap per row) and to an optional row sink
// (telemetry).
#pragma once

#include <string>

#include "hector/io/csv_log.h"
#include "hector/model/robot_model.h"
#include "hector/robot/robot_interface.h"
#include "hector/scenario/closed_loop.h"

namespace hector::scenario {

/// CSV log of the controller side, a row every `decimation` ticks.
class ControlLog {
 public:
  /// Declares the columns for `robot`, opens path (empty: no file) and begins the sink
  /// (nullptr: none). Throws ConfigError when the file cannot be created.
  ControlLog(const model::RobotModel& robot, const std::string& path, LogRowSink* sink,
             int decimation = 1);

  /// One tick: the sensors read, the controller side after its Compute() and the command
  /// sent. No heap allocation.
  void Append(const robot::Sensors& sensors, const ControlSide& control,
              const robot::JointCommand& command);
  /// Writes the buffered rows (between ticks, on exit). noexcept.
  bool Flush() noexcept { return log_.is_open() ? log_.Flush() : true; }
  const std::vector<std::string>& columns() const { return log_.columns(); }
  long long written_rows() const { return log_.written_rows(); }

 private:
  int num_joints_ = 0;
  int decimation_ = 1;
  long long ticks_ = 0;
  LogRowSink* sink_ = nullptr;
  io::CsvLog log_;
  std::vector<double> row_;  // the row when there is no file (sink only)
  // column indices
  int t_, fsm_, cmd_, est_p_, est_v_, est_rpy_, est_w_, gyro_, accel_, vio_fresh_;
  int mpc_F_[kNumLegs], mpc_M_[kNumLegs], stance_[kNumLegs];
  int mpc_us_, mpc_status_, stale_, saturated_, f_ext_;
  int q_, qd_, tau_ff_, tau_cmd_;
};

}  // namespace hector::scenario
