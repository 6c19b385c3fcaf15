// The fault-injection soak of the hardware link (issue 17 item 4; docs/hw_link.md): the
// robot side (hw::RobotServer: plant, safety, state link) and the controller side
// (scenario::ControlSide on hw::UdpRobot) in one process and one thread, in lockstep over two
// loopback UDP sockets, walking and standing in turns, with one fault per second drawn from
// every kind: datagram loss, loss bursts, delay, reordering, duplication, corruption, short
// and long link outages (either direction or both), IMU spikes, stuck encoders, joint velocity
// glitches, one joint's torque lost, and bad commands injected on purpose (NaN, beyond the
// peak torque) between the controller and the link. It counts what the issue asks:
//   controller_bad_commands   non-finite / out-of-limit commands the controller produced,
//                             before any robot-side check (must be 0)
//   unsafe_reaching_plant     the same among the commands the plant got (must be 0)
//   long_outages_undamped     outages longer than the watchdog (or, for states, the
//                             controller's state age) not in damping within 2 ticks (must be 0)
//   falls, dampings, recovery times
// After each damping or fall the robot is put back at the stand keyframe and commanded the
// way back (damping -> passive -> stand up -> balance), and the soak goes on.
#pragma once

#include <array>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "hector/hw/fault_injector.h"
#include "hector/hw/link_stats.h"
#include "hector/hw/robot_server.h"
#include "hector/scenario/run_config.h"

namespace hector::hw {

/// What the soak injects, one per fault interval, drawn uniformly.
enum class SoakFault : int {
  kLoss = 0,        // a few single datagrams lost
  kBurst,           // a loss burst
  kDelay,           // datagrams delayed by 1-3 ticks
  kReorder,         // a datagram overtaken by the next ones
  kDuplicate,       // datagrams sent twice
  kCorrupt,         // bytes changed (CRC catches them)
  kShortOutage,     // 2-4 ms: shorter than the controller's state age and the watchdog
  kLongOutage,      // 15-40 ms: longer than the watchdog
  kImuSpike,        // 2-4 ms
  kStuckEncoder,    // 5-20 ms, one joint
  kVelocityGlitch,  // 2-4 ms, one joint
  kTorqueLoss,      // 5-20 ms, one joint
  kNanCommand,      // one command with a NaN, injected after the controller
  kLimitCommand,    // one command beyond a joint's peak torque, injected after the controller
};
inline constexpr int kNumSoakFaults = 14;
/// Name of a soak fault kind (metrics and docs).
const char* SoakFaultName(SoakFault fault);

/// Options of a soak.
struct SoakOptions {
  double duration_s = 60.0;       // s, simulated
  int seed = 1;
  double fault_interval_s = 1.0;  // s, one fault each
  double first_fault_s = 3.0;     // s, after the first stand-up
  double phase_s = 10.0;          // s, walking and standing alternate
  double walk_speed = 0.4;        // m/s, forward, while walking
  double walk_yaw_rate = 0.2;     // rad/s, so the walk turns in a circle
  RobotServerOptions server;      // lockstep; timeouts are short (one thread, loopback)
};

/// One injected fault, as drawn.
struct SoakFaultRecord {
  int kind = -1;            // SoakFault, -1: none yet
  double t_s = 0.0;         // s, robot time of the injection
  int direction = 0;        // link faults: 0 states, 1 commands, 2 both
  int joint = -1;           // joint faults and bad commands: the joint, else -1
  int count = 0;            // datagrams (loss, burst, delay, reorder, duplicate, corrupt)
  double duration_s = 0.0;  // s, outages and sensor / actuator faults
};

/// One damping or fall of the soak, with the last fault before it.
struct SoakEvent {
  double t_s = 0.0;            // s, robot time of the event
  bool fell = false;           // ground truth: trunk on the ground or below half its height
  bool robot_watchdog = false; // the robot's watchdog had tripped
  int controller_cause = 0;    // control::DampingCause of the controller (0: not damping)
  bool walking = false;        // the soak's walking phase
  SoakFaultRecord last_fault;  // the last fault injected before the event
  std::array<SoakFaultRecord, 3> earlier_faults{};  // the three before it, latest first
  double trunk_height_m = 0.0; // ground truth trunk height, roll and pitch at the event
  double roll = 0.0, pitch = 0.0;  // rad
};

/// What a soak counted.
struct SoakCounts {
  std::int64_t ticks = 0;
  double simulated_s = 0.0;
  std::array<std::int64_t, kNumSoakFaults> faults{};  // by SoakFault
  std::int64_t controller_bad_commands = 0;  // must be 0
  std::int64_t injected_bad_commands = 0;    // bad commands injected on purpose
  std::int64_t unsafe_reaching_plant = 0;    // must be 0
  std::int64_t robot_rejected = 0;           // commands the robot's checks rejected
  std::int64_t robot_clamped = 0;            // ticks the robot's limit guard damped a joint
  std::int64_t watchdog_trips = 0;
  std::int64_t long_outages = 0;
  std::int64_t long_outages_undamped = 0;    // must be 0
  std::int64_t falls = 0;
  std::int64_t dampings = 0;                 // damping events without a fall
  std::int64_t resets = 0;
  std::int64_t recoveries = 0;               // resets that reached balance again
  double recovery_median_s = 0.0;            // event -> balance again
  double recovery_max_s = 0.0;
  std::array<std::int64_t, kNumSoakFaults> events_after{};  // damping/fall events by the
                                                            // last fault before them
  std::vector<SoakEvent> events;  // every damping and fall, in time order
  LinkStats state_link;    // received by the controller
  LinkStats command_link;  // received by the robot
  FaultCounts state_faults, command_faults;
  double wall_s = 0.0;
};

/// Runs a soak of the scenario's robot, terrain and configs (its command script and pass
/// criteria are not used). progress: a line every 10 s simulated (nullptr: quiet). Throws
/// ConfigError on bad input.
SoakCounts RunSoak(const scenario::RunConfig& config, const SoakOptions& options,
                   std::FILE* progress);

/// The soak's pass: the three must-be-zero counts are zero.
bool SoakPassed(const SoakCounts& counts);

}  // namespace hector::hw
