#include "hector/hw/udp_robot.h"

#include <time.h>

#include "hector/hw/fault_injector.h"

namespace hector::hw {

double MonotonicSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

UdpRobot::UdpRobot(const UdpAddress& robot, const UdpRobotOptions& options,
                   FaultInjector* outgoing, FaultInjector* incoming)
    : options_(options),
      socket_(options.bind_host, options.bind_port),
      link_(&socket_, SequenceTrackerConfig{}, outgoing, incoming) {
  socket_.SetPeer(robot.host, robot.port);
}

double UdpRobot::Now() const {
  return options_.lockstep ? state_.header.robot_time + options_.control_period
                           : MonotonicSeconds();
}

bool UdpRobot::Connect() {
  const double start = MonotonicSeconds();
  CommandMessage hello;
  hello.mode = CommandMode::kPassive;
  hello.state_sequence = 0;  // answers no state
  while (MonotonicSeconds() - start < options_.connect_timeout_s) {
    hello.header.sequence = command_sequence_++;
    hello.header.send_time = MonotonicSeconds();
    link_.Send(hello, Now());
    if (link_.Receive(&incoming_, 0.05, Now()) == ReceiveStatus::kData) {
      state_ = incoming_;
      num_joints_ = state_.num_joints;
      fresh_ = true;
      last_state_wall_s_ = MonotonicSeconds();
      return num_joints_ > 0;
    }
  }
  return false;
}

void UdpRobot::ReadSensors(robot::Sensors* sensors) {
  StateToSensors(state_, sensors);
  sensors->num_joints = num_joints_;
}

void UdpRobot::WriteCommand(const robot::JointCommand& command) {
  command_.header.sequence = command_sequence_++;
  command_.header.robot_time = state_.header.robot_time;
  command_.header.send_time = MonotonicSeconds();
  command_.state_sequence = state_.header.sequence;
  command_.num_joints = num_joints_;
  command_.mode = reset_requested_ ? CommandMode::kResetRequest : CommandMode::kNormal;
  reset_requested_ = false;
  command_.command = command;
  link_.Send(command_, Now());
}

bool UdpRobot::Advance() {
  link_.Flush(Now());
  // lockstep: the next state, waiting for it; real time: the newest of what arrived
  fresh_ = false;
  const double wait = options_.lockstep ? options_.state_timeout_s : 0.0;
  ReceiveStatus status = link_.Receive(&incoming_, wait, Now());
  while (status == ReceiveStatus::kData) {
    state_ = incoming_;
    fresh_ = true;
    if (num_joints_ == 0) num_joints_ = state_.num_joints;
    if (options_.lockstep) break;
    status = link_.Receive(&incoming_, 0.0, Now());
  }
  if (status == ReceiveStatus::kError) return false;
  const double now = MonotonicSeconds();
  if (fresh_) {
    stale_ticks_ = 0;
    last_state_wall_s_ = now;
    return true;
  }
  ++stale_ticks_;
  return now - last_state_wall_s_ < options_.lost_after_s;
}

}  // namespace hector::hw
