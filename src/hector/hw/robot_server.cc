#include "hector/hw/robot_server.h"

#include "hector/hw/fault_injector.h"
#include "hector/hw/udp_robot.h"

namespace hector::hw {

void WriteLoopTimingJson(const LoopTimingStats& t, io::JsonWriter* json) {
  json->BeginObject();
  json->Key("ticks").Value(t.ticks);
  json->Key("overruns").Value(t.overruns);
  json->Key("missed_deadlines").Value(t.missed_deadlines);
  json->Key("jitter_median_us").Value(t.jitter_median_us);
  json->Key("jitter_p99_us").Value(t.jitter_p99_us);
  json->Key("jitter_max_us").Value(t.jitter_max_us);
  json->Key("lateness_median_us").Value(t.lateness_median_us);
  json->Key("lateness_max_us").Value(t.lateness_max_us);
  json->Key("sched_fifo").Value(t.sched_fifo);
  json->Key("memory_locked").Value(t.memory_locked);
  json->EndObject();
}

void WriteLinkStatsJson(const LinkStats& s, io::JsonWriter* json) {
  json->BeginObject();
  json->Key("received").Value(s.received);
  json->Key("accepted").Value(s.accepted);
  json->Key("in_order").Value(s.in_order);
  json->Key("after_gap").Value(s.after_gap);
  json->Key("lost").Value(s.lost);
  json->Key("duplicated").Value(s.duplicated);
  json->Key("reordered").Value(s.reordered);
  json->Key("late").Value(s.late);
  json->Key("corrupted").Value(s.corrupted);
  json->Key("malformed").Value(s.malformed);
  json->Key("longest_gap").Value(s.longest_gap);
  json->EndObject();
}

void WriteRobotStatusJson(const RobotStatus& s, io::JsonWriter* json) {
  json->BeginObject();
  json->Key("rejected_commands").Value(s.rejected_commands);
  json->Key("late_commands").Value(s.late_commands);
  json->Key("clamped_commands").Value(s.clamped_commands);
  json->Key("watchdog_trips").Value(s.watchdog_trips);
  json->Key("watchdog_tripped").Value(s.watchdog_tripped);
  json->Key("damping_active").Value(s.damping_active);
  json->EndObject();
}

std::array<JointSafetyLimits, kMaxJoints> SafetyLimitsOf(const model::RobotModel& robot) {
  std::array<JointSafetyLimits, kMaxJoints> limits{};
  for (int j = 0; j < robot.num_joints(); ++j) {
    const model::JointLimits& l = model::JointLimitsOf(robot, j);
    limits[j] = JointSafetyLimits{l.q_min, l.q_max, l.qd_max, l.tau_max};
  }
  return limits;
}

RobotServer::RobotServer(scenario::PlantSide* plant_side, UdpSocket* socket,
                         const RobotServerOptions& options, FaultInjector* outgoing,
                         SensorFaultInjector* sensor_faults)
    : plant_side_(plant_side),
      socket_(socket),
      options_(options),
      link_(socket, SequenceTrackerConfig{}, outgoing, nullptr),
      sensor_faults_(sensor_faults),
      safety_(options.safety, plant_side->plant().num_joints(),
              SafetyLimitsOf(plant_side->plant().robot_model()),
              plant_side->plant().control_period()),
      limits_(SafetyLimitsOf(plant_side->plant().robot_model())) {
  last_command_wall_s_ = MonotonicSeconds();
}

double RobotServer::robot_time() const { return plant_side_->plant().time() + time_offset_; }

bool RobotServer::WaitForController(double timeout_s) {
  const double start = MonotonicSeconds();
  while (MonotonicSeconds() - start < timeout_s) {
    // the first command names the controller; its content (a hello) is not applied
    if (link_.Receive(&command_, 0.05, 0.0) == ReceiveStatus::kData) {
      last_command_wall_s_ = MonotonicSeconds();
      return true;
    }
  }
  return false;
}

bool RobotServer::Step() {
  SendState();
  return ReceiveAndAdvance();
}

void RobotServer::SendState() {
  plant_side_->ReadSensors(&sensors_);
  const double t = robot_time();
  sensors_.time = t;
  sensors_.vio.stamp += time_offset_;
  SensorsToState(sensors_, &state_);
  state_.header.sequence = ++state_sequence_;
  state_.header.robot_time = t;
  state_.header.send_time = options_.lockstep ? t : MonotonicSeconds();
  state_.robot_tick = robot_tick_;
  state_.last_command_sequence = last_command_sequence_;
  state_.applied_mode = safety_.applied_mode();
  state_.status = safety_.status();
  state_.num_joints = plant_side_->plant().num_joints();
  if (sensor_faults_ != nullptr) sensor_faults_->Apply(t, &state_);
  link_.Send(state_, t);
}

bool RobotServer::ReceiveAndAdvance() {
  const double t = robot_time();
  const double start = MonotonicSeconds();
  bool answered = false, any = false;
  // lockstep: until the command answering this state, or the timeout; real time: the queue
  while (true) {
    const double waited = MonotonicSeconds() - start;
    const double wait =
        options_.lockstep && !answered ? std::max(0.0, options_.command_timeout_s - waited) : 0.0;
    const ReceiveStatus status = link_.Receive(&command_, wait, t);
    if (status != ReceiveStatus::kData) break;
    any = true;
    last_command_sequence_ = command_.header.sequence;
    safety_.OnCommand(command_.command, command_.mode);
    if (command_.state_sequence == state_sequence_) answered = true;
    if (options_.lockstep && answered) break;
  }
  link_.Flush(t);
  const double now = MonotonicSeconds();
  if (any) {
    last_command_wall_s_ = now;
  } else {
    ++ticks_without_command_;
  }

  // the safety layer at the robot's own joint readings, then the actuator fault at the joint
  safety_.Apply(sensors_.joints.q, sensors_.joints.qd, &applied_);
  if (sensor_faults_ != nullptr) {
    CommandMessage actuated;
    actuated.command = applied_;
    actuated.num_joints = plant_side_->plant().num_joints();
    sensor_faults_->Apply(t, &actuated);
    applied_ = actuated.command;
  }
  // independent re-check of what reaches the plant
  if (CheckCommand(applied_, plant_side_->plant().num_joints(), limits_, options_.safety) !=
      CommandCheck::kOk) {
    ++unsafe_applied_;
    applied_ = robot::JointCommand{};
  }
  const control::OperatorCommand script =
      scenario::ScriptCommand(plant_side_->config().scenario, plant_side_->plant().time());
  if (!plant_side_->Advance(applied_, script, nullptr)) return false;
  ++robot_tick_;
  return !options_.lockstep || now - last_command_wall_s_ < options_.controller_lost_s;
}

void RobotServer::ResetPlant(const std::string& keyframe) {
  time_offset_ += plant_side_->plant().time() + plant_side_->plant().control_period();
  plant_side_->plant().Reset(keyframe);
}

}  // namespace hector::hw
